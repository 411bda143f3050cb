// Reads ../shared/corpus/MANIFEST.tsv (Node side of the conformance suite): every `role=asset`
// row, with what the test needs to judge the outcome — the issue codes the Khronos validator is
// expected to report (errors and warnings of the `.report.json` beside the file) and whether the
// file has anything to draw at all (from its JSON, read here without the app's loader).

import { existsSync, readFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

export type Kind = 'valid' | 'edge' | 'invalid';
export const KINDS: Kind[] = ['valid', 'edge', 'invalid'];

export const corpusDir = resolve(dirname(fileURLToPath(import.meta.url)), '..', '..', '..', 'shared', 'corpus');
export const resultsDir = resolve(dirname(fileURLToPath(import.meta.url)), '..', '..', 'test-results');

/**
 * Where the workers leave their per-kind results for the teardown: a temporary folder made by
 * setup.ts (not test-results/, which a concurrent `playwright test` of the main suite wipes).
 */
export function runDir(): string {
  const dir = process.env.PATINA_CORPUS_RUN;
  if (!dir) throw new Error('PATINA_CORPUS_RUN is not set: run through playwright.corpus.config.ts');
  return dir;
}

export interface CorpusAsset {
  path: string; // local_path, relative to the corpus folder
  kind: Kind;
  note: string;
  /** Error and warning codes of the expected validator report ([] when there is no report). */
  expectedCodes: string[];
  /** Errors and warnings the npm gltf-validator reports, from the manifest's note (null if not noted). */
  validator: { errors: number; warnings: number } | null;
  /** null when the JSON cannot be read (broken files). */
  meshes: number | null;
  /**
   * Whether some mesh primitive is a triangle list/strip/fan whose POSITION accessor has data
   * (an accessor without a bufferView or sparse values is all zeros: nothing to draw).
   */
  hasTriangles: boolean | null;
}

export function corpusAvailable(): boolean {
  return existsSync(join(corpusDir, 'MANIFEST.tsv'));
}

export function readManifest(): CorpusAsset[] {
  const lines = readFileSync(join(corpusDir, 'MANIFEST.tsv'), 'utf8').split('\n').filter((l) => l.trim());
  const header = lines[0].split('\t');
  const col = (name: string) => {
    const i = header.indexOf(name);
    if (i < 0) throw new Error(`MANIFEST.tsv has no column "${name}"`);
    return i;
  };
  const [pathCol, kindCol, roleCol, noteCol] = [col('local_path'), col('kind'), col('role'), col('note')];
  const out: CorpusAsset[] = [];
  for (const line of lines.slice(1)) {
    const cells = line.split('\t');
    if (cells[roleCol] !== 'asset') continue;
    const kind = cells[kindCol] as Kind;
    if (!KINDS.includes(kind)) throw new Error(`MANIFEST.tsv: unknown kind "${kind}" for ${cells[pathCol]}`);
    const path = cells[pathCol];
    const json = readJson(join(corpusDir, path));
    const meshes = json ? (Array.isArray(json.meshes) ? json.meshes.length : 0) : null;
    const note = cells[noteCol] ?? '';
    const counts = /npm gltf-validator [^:]*: (\d+)E\/(\d+)W/.exec(note);
    out.push({
      path,
      kind,
      note,
      expectedCodes: expectedCodes(path),
      validator: counts ? { errors: Number(counts[1]), warnings: Number(counts[2]) } : null,
      meshes,
      hasTriangles: json ? hasTriangles(json) : null,
    });
  }
  return out;
}

function expectedCodes(path: string): string[] {
  const file = join(corpusDir, `${path}.report.json`);
  if (!existsSync(file)) return [];
  const report = JSON.parse(readFileSync(file, 'utf8')) as { issues?: { messages?: { code: string; severity: number }[] } };
  return [...new Set((report.issues?.messages ?? []).filter((m) => m.severity <= 1).map((m) => m.code))];
}

// eslint-disable-next-line @typescript-eslint/no-explicit-any
type Json = Record<string, any>;

/** The glTF JSON of a .gltf or the JSON chunk of a .glb; null when it does not parse. */
function readJson(file: string): Json | null {
  try {
    const bytes = readFileSync(file);
    let text: string;
    if (bytes.length >= 20 && bytes.readUInt32LE(0) === 0x46546c67) {
      const length = bytes.readUInt32LE(12);
      text = bytes.subarray(20, 20 + length).toString('utf8');
    } else text = bytes.toString('utf8');
    const json = JSON.parse(text.replace(/^\uFEFF/, '').replace(/[\0\s]+$/, ''));
    return typeof json === 'object' && json !== null && !Array.isArray(json) ? json : null;
  } catch {
    return null;
  }
}

function hasTriangles(json: Json): boolean {
  const meshes: Json[] = Array.isArray(json.meshes) ? json.meshes : [];
  const accessors: Json[] = Array.isArray(json.accessors) ? json.accessors : [];
  return meshes.some((m) =>
    (Array.isArray(m?.primitives) ? m.primitives : []).some((p: Json) => {
      if (![undefined, 4, 5, 6].includes(p?.mode)) return false;
      const position = accessors[p?.attributes?.POSITION];
      return !!position && (position.bufferView !== undefined || position.sparse !== undefined);
    }),
  );
}
