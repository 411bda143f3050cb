// Bytes → gltf-transform Document. All checks that need the raw JSON happen here, before
// gltf-transform reads anything; every external resource is resolved by us (gltf-transform's
// own URI loading is never used), so dropped files and URLs go through the same path.

import { GLB_BUFFER, Logger, WebIO } from '@gltf-transform/core';
import type { Document, Extension } from '@gltf-transform/core';
import { LIMITS, ModelError } from './asset';
import { checkExtensions, declaredExtensions, decodersNeeded, loadDecoders, READ_EXTENSIONS } from './extensions';
import type { GltfJson } from './gltf-json';
import { prepareForReader } from './prepare';
import type { OpenedSource } from './sources';
import type { Progress } from './types';
import { checkFileSize } from './file-size';
import { parseContainer } from './validate-bytes';
import { checkBounds, checkStructure } from './validate-json';
import { decodeDataUri, isDataUri, malformedUri } from './uri';

/** `extensions`: what gltf-transform reads (the export passes every one it knows, to write them back). */
export async function readDocument(src: OpenedSource, progress: Progress, warnings: string[], extensions: (typeof Extension)[] = READ_EXTENSIONS): Promise<Document> {
  const file = src.name;
  progress(0.5, `Reading ${file}`);
  const { json: raw, bin, isGlb } = parseContainer(file, src.bytes, warnings);
  const json = raw as GltfJson;
  checkStructure(file, json, warnings);
  checkExtensions(file, json, warnings);

  const { resources, bufferLengths, buffers, images } = await loadResources(json, bin, isGlb, src, progress, warnings);
  checkBounds(file, json, bufferLengths, warnings);

  const needed = decodersNeeded(json);
  const compressed = needed.draco || needed.meshopt;
  progress(0.7, compressed ? 'Loading mesh decompressor' : 'Parsing glTF');
  const deps = await loadDecoders(file, needed);
  const io = new WebIO()
    .setLogger(new Logger(Logger.Verbosity.SILENT)) // our own warnings are sentences for the page
    .registerExtensions(extensions)
    .registerDependencies(deps);

  const jsonDoc = prepareForReader(json, buffers, images, resources, warnings);
  progress(0.75, compressed ? 'Decompressing meshes' : 'Parsing glTF');
  try {
    return await io.readJSON(jsonDoc);
  } catch (e) {
    if (e instanceof ModelError) throw e;
    const msg = (e as Error)?.message ?? String(e);
    if (needed.draco && /draco/i.test(msg)) throw new ModelError(file, `has a Draco-compressed mesh that could not be decoded (${msg})`, 'INVALID');
    if (needed.meshopt && /meshopt|malformed buffer data/i.test(msg)) throw new ModelError(file, `has meshopt-compressed data that could not be decoded (${msg})`, 'INVALID');
    throw new ModelError(file, `could not be read: ${msg}`, 'INVALID');
  }
}

interface Resources {
  resources: Record<string, Uint8Array>;
  bufferLengths: (number | null)[];
  /** Copies of json.buffers / json.images with data: URIs replaced by resource keys. */
  buffers: Record<string, unknown>[];
  images: Record<string, unknown>[];
}

async function loadResources(
  json: GltfJson,
  bin: Uint8Array | null,
  isGlb: boolean,
  src: OpenedSource,
  progress: Progress,
  warnings: string[],
): Promise<Resources> {
  const file = src.name;
  const resources: Record<string, Uint8Array> = {};
  const buffers = (json.buffers ?? []).map((b) => ({ ...b }) as Record<string, unknown>);
  const images = (json.images ?? []).map((img) => ({ ...img }) as Record<string, unknown>);
  const bufferData: (Uint8Array | null)[] = buffers.map(() => null);

  const zeroFilled: number[] = [];
  const external: { uri: string; what: string; done: (bytes: Uint8Array) => void }[] = [];
  const embed = (entry: Record<string, unknown>, what: string, key: string): Uint8Array | null => {
    const uri = entry.uri as string;
    const decoded = decodeDataUri(uri);
    if (!decoded) throw new ModelError(file, `${what} has a malformed data: URI`, 'INVALID');
    // Our own key: gltf-transform would otherwise decode every data: URI a second time.
    entry.uri = key;
    resources[key] = decoded.bytes;
    return decoded.bytes;
  };

  buffers.forEach((b, i) => {
    const meshoptFallback = (b.extensions as Record<string, { fallback?: unknown }> | undefined)?.EXT_meshopt_compression?.fallback === true;
    // A meshopt fallback buffer is only for viewers without meshopt; its file may be left out.
    if (meshoptFallback && declaredExtensions(json).has('EXT_meshopt_compression')) return;
    if (typeof b.uri === 'string') {
      if (isDataUri(b.uri)) bufferData[i] = embed(b, `buffer ${i}`, `__patina_buffer_${i}.bin`);
      else external.push({ uri: b.uri, what: `buffer ${i}`, done: (bytes) => (bufferData[i] = bytes) });
    } else if (isGlb && i === 0 && bin) {
      resources[GLB_BUFFER] = bin;
      bufferData[i] = bin;
    } else if (!isGlb && isReadByAView(json, i) && (b.byteLength as number) <= LIMITS.maxFileBytes) {
      // A .gltf buffer without uri has no data anywhere; the glTF validator's samples do this.
      // Zeros are harmless, and the warning says why the model looks empty.
      const key = `__patina_buffer_${i}.bin`;
      b.uri = key;
      resources[key] = new Uint8Array(b.byteLength as number);
      bufferData[i] = resources[key];
      zeroFilled.push(i);
    }
  });
  if (zeroFilled.length === 1) warnings.push(`Buffer ${zeroFilled[0]} has no uri, so there is no data for it; it was read as zeros.`);
  if (zeroFilled.length > 1) {
    warnings.push(`Buffers ${zeroFilled.slice(0, -1).join(', ')} and ${zeroFilled.at(-1)} have no uri, so there is no data for them; they were read as zeros.`);
  }
  images.forEach((img, i) => {
    if (typeof img.uri !== 'string') return;
    if (isDataUri(img.uri)) embed(img, `image ${i}`, `__patina_image_${i}`);
    else external.push({ uri: img.uri, what: `image ${i}`, done: () => undefined });
  });

  for (const item of external) {
    const why = malformedUri(item.uri);
    if (why) throw new ModelError(file, `${item.what} has an invalid uri ${JSON.stringify(item.uri)} (${why})`, 'INVALID');
  }

  // One request per distinct URI, all in parallel; progress counts finished bytes per file.
  const pending = new Map<string, Promise<Uint8Array>>();
  const fractions = new Map<string, number>();
  const report = (label: string) => {
    const total = [...fractions.values()].reduce((a, b) => a + b, 0);
    progress(0.5 + 0.2 * (total / Math.max(1, fractions.size)), label);
  };
  for (const item of external) {
    if (!pending.has(item.uri)) {
      fractions.set(item.uri, 0);
      pending.set(
        item.uri,
        src
          .resolve(item.uri, item.what, (received, total) => {
            fractions.set(item.uri, total ? received / total : 0);
            report(`Downloading ${item.uri}`);
          })
          .then((bytes) => {
            checkFileSize(file, bytes.length, `${item.what} "${item.uri}" is`);
            fractions.set(item.uri, 1);
            report(`Loaded ${item.uri}`);
            resources[item.uri] = bytes;
            return bytes;
          }),
      );
    }
  }
  await Promise.all(external.map(async (item) => item.done(await pending.get(item.uri)!)));

  return { resources, bufferLengths: bufferData.map((d) => (d ? d.length : null)), buffers, images };
}

/** Whether any bufferView reads buffer i directly (meshopt views read their extension's buffer). */
function isReadByAView(json: GltfJson, i: number): boolean {
  return (json.bufferViews ?? []).some((v) => v.buffer === i && !v.extensions?.EXT_meshopt_compression);
}
