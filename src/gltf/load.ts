// Public entry point of the loader: a URL or dropped files in, a CPU-side Asset out, or a
// ModelError with a code and a sentence the page can show. Nothing else escapes.
// The reader itself (gltf-transform, the checks, the mesh builder: build-asset.ts) is a lazy
// chunk, downloaded while the model file is: it is not part of the page's first paint.

import { ModelError } from './asset';
import type { Asset } from './asset';
import { openSource, sourceName } from './sources';
import type { OpenedSource } from './sources';
import { makeProgress } from './types';
import type { InputFile, LoadOptions, ModelSource } from './types';

export type { InputFile, LoadOptions, ModelSource } from './types';

/**
 * The files exactly as the loader read them: the main file's bytes and a resolver that answers
 * from what the loader already downloaded (validator-report.ts checks these, never re-fetching).
 */
export type ModelFiles = Pick<OpenedSource, 'name' | 'bytes' | 'resolve'>;

export interface LoadedModel {
  asset: Asset;
  files: ModelFiles;
}

export async function loadModel(source: ModelSource, options: LoadOptions = {}): Promise<LoadedModel> {
  const progress = makeProgress(options.onProgress);
  let name = sourceName(source);
  try {
    const [opened, { buildAsset }] = await Promise.all([openSource(source, options, progress), importReader(name)]);
    name = opened.name;
    const asset = await buildAsset(opened, progress);
    return { asset, files: opened };
  } catch (e) {
    throw asModelError(name, e);
  }
}

function importReader(name: string): Promise<typeof import('./build-asset')> {
  return import('./build-asset').catch((e: unknown) => {
    // E.g. offline after the page loaded, or a deploy replaced the hashed chunk.
    throw new ModelError(name, `could not be read: the glTF reader failed to download (${e instanceof Error ? e.message : String(e)})`, 'FETCH');
  });
}

/** Anything that is not already a ModelError (a bug, an out-of-memory) still reaches the page as one. */
function asModelError(file: string, e: unknown): ModelError {
  if (e instanceof ModelError) return e;
  // Only genuine allocation failures; other RangeErrors come from bad data.
  if (e instanceof RangeError && /allocation failed|out of memory/i.test(e.message)) {
    return new ModelError(file, `is too large to load in this browser tab (${e.message})`, 'TOO_LARGE');
  }
  const msg = e instanceof Error ? e.message : String(e);
  return new ModelError(file, `could not be read: ${msg}`, 'INVALID');
}

/** Files from an <input type=file> or a drop; keeps folder paths so relative URIs resolve. */
export async function filesFromFileList(files: File[]): Promise<InputFile[]> {
  return Promise.all(
    Array.from(files, async (file) => {
      const name = file.webkitRelativePath || file.name;
      try {
        return { name, bytes: new Uint8Array(await file.arrayBuffer()) };
      } catch (e) {
        // E.g. the file was moved or deleted between the drop and the read.
        throw new ModelError(name, `could not be read (${e instanceof Error ? e.message : String(e)})`, 'MISSING_RESOURCE');
      }
    }),
  );
}
