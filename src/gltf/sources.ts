// Turns a ModelSource (dropped files or a URL) into the main file's bytes plus a resolver
// for the external .bin and image URIs it references.

import { ModelError } from './asset';
import { checkUrl, fetchBytes } from './fetch';
import type { InputFile, LoadOptions, ModelSource, Progress } from './types';
import { modelRefProblem } from '../model-url';
import { basename, dirname, extension, normalisePath, resolveUrl, safeDecode, uriScheme } from './uri';

export interface OpenedSource {
  /** File name or URL tail, used as Asset.name and ModelError.file. */
  name: string;
  bytes: Uint8Array;
  /** Notes made while choosing the main file (e.g. several models dropped). */
  warnings: string[];
  /** Bytes of an external (non-data:) URI; `what` names the referrer, e.g. "buffer 0". */
  resolve(uri: string, what: string, onBytes?: (received: number, total: number | null) => void): Promise<Uint8Array>;
}

/** Name to use in errors before the source is opened. */
export function sourceName(source: ModelSource): string {
  if (typeof source === 'string') return urlTail(source);
  if (Array.isArray(source) && source.length === 1 && source[0]) return basename(String(source[0].name));
  return 'model';
}

function urlTail(url: string): string {
  const tail = safeDecode(basename(url.trim()));
  return tail || url.trim() || 'model';
}

export async function openSource(source: ModelSource, options: LoadOptions, progress: Progress): Promise<OpenedSource> {
  if (typeof source === 'string') return readOnce(await openUrl(source, options, progress));
  if (!Array.isArray(source)) throw new ModelError('model', 'no model was given', 'NOT_GLTF');
  return readOnce(openFiles(source));
}

/**
 * Each external URI is read once per opened source (a failure too is remembered): the loader
 * asks once per distinct URI, and the validator's report, asking again, gets the same bytes
 * instead of a second download. Keyed on the decoded URI ("a%20b.bin" and "a b.bin" are one file).
 */
function readOnce(src: OpenedSource): OpenedSource {
  const read = new Map<string, Promise<Uint8Array>>();
  return {
    ...src,
    resolve(uri, what, onBytes) {
      const key = safeDecode(uri);
      let bytes = read.get(key);
      if (!bytes) {
        bytes = src.resolve(uri, what, onBytes);
        read.set(key, bytes);
      }
      return bytes;
    },
  };
}

const isModelFile = (path: string) => extension(path) === 'gltf' || extension(path) === 'glb';

/** Picks the model among dropped files: the shallowest .gltf/.glb; GLB wins a tie (self-contained). */
export function chooseMainFile(paths: string[]): number {
  let best = -1;
  paths.forEach((p, i) => {
    if (!isModelFile(p)) return;
    if (best < 0) {
      best = i;
      return;
    }
    const key = (q: string) => [q.split('/').length, extension(q) === 'glb' ? 0 : 1, q] as const;
    const [d1, g1, n1] = key(p);
    const [d2, g2, n2] = key(paths[best]);
    if (d1 < d2 || (d1 === d2 && (g1 < g2 || (g1 === g2 && n1 < n2)))) best = i;
  });
  return best;
}

function openFiles(files: InputFile[]): OpenedSource {
  const entries = files
    .filter((f) => f && f.bytes instanceof Uint8Array)
    .map((f) => ({ path: normalisePath(String(f.name ?? '')), bytes: f.bytes }));
  if (entries.length === 0) throw new ModelError('model', 'no files were given', 'NOT_GLTF');
  let mainIndex = chooseMainFile(entries.map((e) => e.path));
  if (mainIndex < 0) {
    if (entries.length > 1) {
      throw new ModelError(
        basename(entries[0].path),
        `none of the ${entries.length} files given is a .gltf or .glb file`,
        'NOT_GLTF',
      );
    }
    mainIndex = 0; // a single file with an odd name: let the content decide
  }
  const main = entries[mainIndex];
  const name = basename(main.path) || 'model';
  const models = entries.filter((e) => isModelFile(e.path)).length;
  const warnings: string[] = [];
  if (models > 1) warnings.push(`${models} glTF files were given; showing ${main.path}.`);

  const byPath = new Map<string, Uint8Array>();
  const byLower = new Map<string, Uint8Array>();
  const byBase = new Map<string, Uint8Array>();
  for (const e of entries) {
    byPath.set(e.path, e.bytes);
    byLower.set(e.path.toLowerCase(), e.bytes);
    const base = basename(e.path).toLowerCase();
    // Ambiguous basenames are dropped from the fallback rather than guessed.
    byBase.set(base, byBase.has(base) ? new Uint8Array(0) : e.bytes);
  }
  const dir = dirname(main.path);

  return {
    name,
    bytes: main.bytes,
    warnings,
    async resolve(uri, what) {
      const candidates = uriScheme(uri) ? [] : [...new Set([safeDecode(uri), uri])].map((u) => normalisePath(`${dir}/${u}`));
      for (const c of candidates) {
        const hit = byPath.get(c) ?? byLower.get(c.toLowerCase());
        if (hit) return hit;
      }
      // Files dropped without their folder structure: match on the file name alone.
      const hit = byBase.get(basename(safeDecode(uri)).toLowerCase());
      if (hit && hit.length > 0) return hit;
      const hint = uriScheme(uri)
        ? ' (Patina does not download files referenced by a dropped model; drop that file too)'
        : entries.length === 1
          ? ' (drop the model together with its .bin and texture files, or its whole folder)'
          : '';
      throw new ModelError(name, `${what} refers to "${uri}", which was not among the files given${hint}`, 'MISSING_RESOURCE');
    },
  };
}

async function openUrl(url: string, options: LoadOptions, progress: Progress): Promise<OpenedSource> {
  const name = urlTail(url);
  if (!url.trim()) throw new ModelError('model', 'no URL was given', 'FETCH');
  checkUrl(name, url);
  const base = options.baseUrl ?? (typeof location !== 'undefined' ? location.href : undefined);
  const full = base ? resolveUrl(base, url.trim()) : url.trim();
  checkUrl(name, full); // a relative URL on a file: page would become a file: URL
  const doFetch = options.fetch ?? globalThis.fetch.bind(globalThis);
  progress(0, `Downloading ${name}`);
  const bytes = await fetchBytes(full, {
    fetch: doFetch,
    file: name,
    onBytes: (received, total) =>
      progress(total ? 0.5 * (received / total) : 0, `Downloading ${name} (${formatMB(received)}${total ? ` of ${formatMB(total)}` : ''})`),
  });
  return {
    name,
    bytes,
    warnings: [],
    async resolve(uri, what, onBytes) {
      const target = resolveUrl(full, uri);
      const problem = modelRefProblem(target);
      if (problem) throw new ModelError(name, `${what} refers to "${uri}", which cannot be downloaded (${problem})`, 'MISSING_RESOURCE');
      return fetchBytes(target, { fetch: doFetch, file: name, what: `${what} "${uri}"`, httpErrorCode: 'MISSING_RESOURCE', onBytes });
    },
  };
}

function formatMB(n: number): string {
  return `${(n / (1024 * 1024)).toFixed(1)} MB`;
}
