// generateAtlas (issue 12): one UV atlas for a set of meshes that share a material's texture set,
// made by xatlas (WebAssembly) in a worker so the page stays responsive. Lazy: import() this module
// only when an export needs an atlas; the worker (19 kB gzip) and the wasm (64 kB gzip) load with each
// call, and the worker ends with it (its memory goes back at once).

import { proxy, wrap, type Remote } from 'comlink';
import wasmUrl from 'xatlasjs/dist/xatlas.wasm?url';
import { atlasProgress, runAtlas, type AtlasResult, type XatlasApi } from './atlas-core';
import type { AtlasInputMesh } from './chunks';

export type { AtlasResult } from './atlas-core';
export type { AtlasInputMesh, AtlasOutputMesh } from './chunks';
export { gatherAttribute, type VertexArray } from './gather';

export interface GenerateAtlasOptions {
  /** Atlas size in texels (the bake's texture size). */
  resolution: number;
  /** Texels kept free between charts at that size. */
  padding: number;
  /** Aborting terminates the worker; the promise rejects with a DOMException named AbortError. */
  signal?: AbortSignal;
  /** 0..1 over the whole job, with the current stage's name. */
  onProgress?: (fraction: number, label: string) => void;
}

type XatlasApiConstructor = new (
  onLoad: () => void,
  locateFile: (path: string, dir: string) => string,
  onAtlasProgress?: (category: number, percent: number) => void,
) => XatlasApi;

export async function generateAtlas(meshes: readonly AtlasInputMesh[], opts: GenerateAtlasOptions): Promise<AtlasResult> {
  const { signal, onProgress } = opts;
  if (signal?.aborted) throw abortError();
  const worker = new Worker(new URL('./atlas-worker.ts', import.meta.url), { type: 'module', name: 'patina-uv-atlas' });
  let aborted = false;
  let onAbort = (): void => undefined;
  const stopped = new Promise<never>((_, reject) => {
    onAbort = () => {
      aborted = true;
      worker.terminate();
      reject(abortError());
    };
    signal?.addEventListener('abort', onAbort, { once: true });
    worker.addEventListener('error', (e) => reject(new Error(`UV atlas worker failed: ${e.message || 'could not start'}`)));
  });
  try {
    const job = (async () => {
      const wasm = new URL(wasmUrl, location.href).href;
      let loaded = (): void => undefined;
      const ready = new Promise<void>((resolve) => (loaded = resolve));
      const RemoteApi = wrap<XatlasApiConstructor>(worker);
      const api: Remote<XatlasApi> = await new RemoteApi(
        proxy(() => loaded()),
        proxy(() => wasm),
        onProgress ? proxy(atlasProgress(onProgress)) : undefined,
      );
      await ready;
      return runAtlas(api as unknown as XatlasApi, meshes, opts, () => aborted);
    })();
    return await Promise.race([job, stopped]);
  } finally {
    signal?.removeEventListener('abort', onAbort);
    worker.terminate();
  }
}

function abortError(): DOMException {
  return new DOMException('UV atlas generation was aborted', 'AbortError');
}
