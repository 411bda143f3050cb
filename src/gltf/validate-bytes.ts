// Cheap checks on the raw bytes of the main file, before anything is handed to gltf-transform:
// is it GLB or JSON at all, is the GLB container intact, does the JSON parse. Each failure
// gets its own error code so the page can say exactly what is wrong with the file.

import { ModelError } from './asset';
import { checkFileSize } from './file-size';
import { findJsonSyntaxError } from './json-error';
import { extension } from './uri';

const GLB_MAGIC = 0x46546c67; // "glTF" little-endian
const CHUNK_JSON = 0x4e4f534a;
const CHUNK_BIN = 0x004e4942;

export interface Container {
  /** Parsed JSON, already checked to be an object with an `asset` object. */
  json: Record<string, unknown>;
  /** The GLB BIN chunk, if any. */
  bin: Uint8Array | null;
  isGlb: boolean;
}

export function isGlb(bytes: Uint8Array): boolean {
  return bytes.length >= 4 && readU32(bytes, 0) === GLB_MAGIC;
}

/** Looks at the first non-blank byte: GLB magic, JSON, or neither. */
export function sniff(bytes: Uint8Array): 'glb' | 'json' | 'empty' | 'unknown' {
  if (isGlb(bytes)) return 'glb';
  let i = bytes[0] === 0xef && bytes[1] === 0xbb && bytes[2] === 0xbf ? 3 : 0; // UTF-8 BOM
  while (i < bytes.length && (bytes[i] === 0x20 || bytes[i] === 0x09 || bytes[i] === 0x0a || bytes[i] === 0x0d)) i++;
  if (i >= bytes.length) return 'empty';
  return bytes[i] === 0x7b || bytes[i] === 0x5b ? 'json' : 'unknown'; // "{" or "["
}

export function parseContainer(file: string, bytes: Uint8Array, warnings: string[]): Container {
  checkFileSize(file, bytes.length);
  const kind = sniff(bytes);
  const named = extension(file);
  if (kind === 'glb') {
    const { jsonBytes, bin } = parseGlb(file, bytes, warnings);
    const json = parseJsonText(file, jsonBytes, warnings, 'its JSON chunk ');
    return { json: checkIsGltf(file, json, true), bin, isGlb: true };
  }
  if (kind === 'unknown' && looksLikeHtml(bytes)) {
    // Typical for a wrong ?model= URL on a server that answers 404s with a page.
    throw new ModelError(
      file,
      'is an HTML page, not a glTF file (wrong URL, or the server sent an error page)',
      named === 'glb' ? 'BAD_GLB' : 'NOT_GLTF',
    );
  }
  if (named === 'glb') {
    if (bytes.length === 0) throw new ModelError(file, 'is empty (0 bytes)', 'BAD_GLB');
    const magic = Array.from(bytes.subarray(0, 4), (b) => b.toString(16).padStart(2, '0')).join(' ');
    throw new ModelError(
      file,
      `is not a GLB file: it should start with the bytes "glTF" but starts with ${magic}`,
      'BAD_GLB',
    );
  }
  if (kind === 'empty') {
    throw new ModelError(file, 'is empty', named === 'gltf' ? 'BAD_JSON' : 'NOT_GLTF');
  }
  if (kind === 'unknown') {
    throw new ModelError(file, 'is not a glTF file (neither GLB binary nor glTF JSON)', 'NOT_GLTF');
  }
  const json = parseJsonText(file, bytes, warnings, '');
  return { json: checkIsGltf(file, json, false), bin: null, isGlb: false };
}

function looksLikeHtml(bytes: Uint8Array): boolean {
  const head = new TextDecoder().decode(bytes.subarray(0, 256)).trimStart().toLowerCase();
  return head.startsWith('<!doctype html') || head.startsWith('<html');
}

function readU32(bytes: Uint8Array, offset: number): number {
  return (bytes[offset] | (bytes[offset + 1] << 8) | (bytes[offset + 2] << 16) | (bytes[offset + 3] << 24)) >>> 0;
}

function chunkName(type: number): string {
  if (type === CHUNK_JSON) return 'JSON';
  if (type === CHUNK_BIN) return 'BIN';
  return `0x${type.toString(16).padStart(8, '0')}`;
}

function parseGlb(file: string, bytes: Uint8Array, warnings: string[]): { jsonBytes: Uint8Array; bin: Uint8Array | null } {
  const bad = (msg: string) => new ModelError(file, msg, 'BAD_GLB');
  if (bytes.length < 12) throw bad(`is truncated: ${bytes.length} bytes, shorter than the 12-byte GLB header`);
  const version = readU32(bytes, 4);
  if (version !== 2) {
    throw bad(
      version === 1
        ? 'is a GLB version 1 (glTF 1.0) file; Patina reads glTF 2.0 only'
        : `has GLB version ${version}; Patina reads GLB version 2 (glTF 2.0)`,
    );
  }
  const declared = readU32(bytes, 8);
  // A header that declares more than the limit is refused as too large, whatever arrived.
  checkFileSize(file, declared, 'declares a size of');
  if (declared > bytes.length) {
    throw bad(`is truncated: its header declares ${declared} bytes but the file has only ${bytes.length}`);
  }
  if (declared < 20) throw bad(`declares a total length of ${declared} bytes, too small to hold a JSON chunk`);
  if (declared < bytes.length) {
    warnings.push(`${bytes.length - declared} bytes after the end of the GLB data were ignored.`);
  }
  let jsonBytes: Uint8Array | null = null;
  let bin: Uint8Array | null = null;
  let offset = 12;
  for (let index = 0; offset < declared; index++) {
    if (offset + 8 > declared) throw bad(`is truncated inside the header of chunk ${index} (byte ${offset})`);
    const length = readU32(bytes, offset);
    const type = readU32(bytes, offset + 4);
    const start = offset + 8;
    if (start + length > declared) {
      throw bad(
        `chunk ${index} (${chunkName(type)}) declares ${length} bytes but only ${declared - start} remain (truncated or corrupt file)`,
      );
    }
    if (index === 0 && type !== CHUNK_JSON) throw bad(`its first chunk must be JSON but is ${chunkName(type)}`);
    if (type === CHUNK_JSON) {
      if (jsonBytes) throw bad('has more than one JSON chunk');
      if (length === 0) throw bad('has an empty JSON chunk');
      jsonBytes = bytes.subarray(start, start + length);
    } else if (type === CHUNK_BIN) {
      // Two BIN chunks would make buffer 0 ambiguous.
      if (bin) throw bad('has more than one BIN chunk');
      bin = bytes.subarray(start, start + length);
    }
    // Unknown chunk types must be ignored (glTF 2.0 §4.4.3.3); unaligned lengths are harmless.
    offset = start + length;
  }
  return { jsonBytes: jsonBytes!, bin };
}

function parseJsonText(file: string, bytes: Uint8Array, warnings: string[], where: string): unknown {
  let text: string;
  try {
    // fatal: a non-UTF-8 file is certainly not glTF JSON; the decoder strips a BOM itself.
    text = new TextDecoder('utf-8', { fatal: true }).decode(bytes);
  } catch {
    throw new ModelError(file, `${where}is not valid UTF-8 text`, 'BAD_JSON');
  }
  if (bytes[0] === 0xef && bytes[1] === 0xbb && bytes[2] === 0xbf) {
    warnings.push('The glTF JSON starts with a byte-order mark, which glTF does not allow; it was ignored.');
  }
  // Some exporters pad the GLB JSON chunk with NULs instead of spaces.
  text = text.replace(/[\0\s]+$/, '');
  try {
    return JSON.parse(text);
  } catch {
    const err = findJsonSyntaxError(text);
    throw new ModelError(
      file,
      `${where}is not valid JSON: ${err.reason} at line ${err.line}, column ${err.column}`,
      'BAD_JSON',
    );
  }
}

function checkIsGltf(file: string, json: unknown, glb: boolean): Record<string, unknown> {
  const isObject = (v: unknown): v is Record<string, unknown> => typeof v === 'object' && v !== null && !Array.isArray(v);
  if (!isObject(json) || !isObject(json.asset)) {
    // A GLB with the right magic is meant to be glTF, so that is a broken file, not a stranger.
    const msg = isObject(json)
      ? 'has no "asset" object, so it is not a glTF document'
      : 'contains JSON that is not a glTF document (the top level must be an object)';
    throw new ModelError(file, msg, glb ? 'INVALID' : 'NOT_GLTF');
  }
  return json;
}
