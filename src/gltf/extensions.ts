// Which glTF extensions Patina reads, and lazy loading of the mesh decompressors.
// The Draco and meshopt decoders are large (wasm), so they are imported only for files
// that declare the matching extension.

import type { Extension } from '@gltf-transform/core';
import {
  EXTMeshGPUInstancing,
  EXTMeshoptCompression,
  EXTTextureAVIF,
  EXTTextureWebP,
  KHRAccessorFloat16,
  KHRAccessorFloat64,
  KHRDracoMeshCompression,
  KHRMaterialsEmissiveStrength,
  KHRMaterialsPBRSpecularGlossiness,
  KHRMeshPrimitiveRestart,
  KHRMeshQuantization,
  KHRNodeVisibility,
  KHRTextureTransform,
} from '@gltf-transform/extensions';
import { ModelError } from './asset';
import type { GltfJson } from './gltf-json';

export const DRACO = 'KHR_draco_mesh_compression';
export const MESHOPT = 'EXT_meshopt_compression';

/**
 * The extensions Patina reads, and only those: each one registered costs bundle size, and an
 * extension that is read but not honoured would hide the "was ignored" warning. Any other
 * optional extension is ignored with a warning; a required one refuses the file.
 */
export const READ_EXTENSIONS: (typeof Extension)[] = [
  KHRDracoMeshCompression, // geometry: decoded by the lazily loaded Draco decoder
  EXTMeshoptCompression, // geometry: decoded by the lazily loaded meshopt decoder
  KHRMeshQuantization, // integer attributes, dequantized in geometry.ts
  KHRAccessorFloat16, // half-float accessors (where the browser has Float16Array)
  KHRAccessorFloat64, // double accessors
  KHRMeshPrimitiveRestart, // restart indices in strips and fans (flatten.ts)
  EXTMeshGPUInstancing, // instances merged into one primitive (flatten.ts)
  KHRNodeVisibility, // hidden nodes are not drawn (flatten.ts)
  KHRTextureTransform, // UV offset, rotation, scale (materials.ts)
  EXTTextureWebP, // WebP image sources
  EXTTextureAVIF, // AVIF image sources
  KHRMaterialsEmissiveStrength, // emissive multiplier (materials.ts)
  KHRMaterialsPBRSpecularGlossiness, // shown approximately as metal-roughness (materials.ts)
];

/**
 * Extensions Patina knows it cannot honour, with the reason a required one is refused. Not
 * registering them makes gltf-transform fall back to the core data (e.g. the PNG next to a KTX2 texture).
 */
const CANNOT_HONOUR: Record<string, string> = {
  KHR_texture_basisu: 'KTX2 / Basis Universal textures, which Patina cannot decode',
};

/** Names of READ_EXTENSIONS. */
export const READABLE: ReadonlySet<string> = new Set(READ_EXTENSIONS.map((e) => e.EXTENSION_NAME));

function listOf(v: unknown): string[] {
  return Array.isArray(v) ? v.filter((x): x is string => typeof x === 'string') : [];
}

/** extensionsUsed ∪ extensionsRequired (some files list a required extension only once). */
export function declaredExtensions(json: GltfJson): Set<string> {
  return new Set([...listOf(json.extensionsUsed), ...listOf(json.extensionsRequired)]);
}

/** Throws UNSUPPORTED_EXTENSION for the first required extension we cannot read; warns about optional ones. */
export function checkExtensions(file: string, json: GltfJson, warnings: string[]): void {
  const required = new Set(listOf(json.extensionsRequired));
  for (const name of required) {
    if (name in CANNOT_HONOUR) {
      throw new ModelError(file, `requires the extension ${name} (${CANNOT_HONOUR[name]})`, 'UNSUPPORTED_EXTENSION');
    }
    if (!READABLE.has(name)) {
      throw new ModelError(file, `requires the extension ${name}, which Patina does not support`, 'UNSUPPORTED_EXTENSION');
    }
    if (name === 'KHR_accessor_float16' && typeof (globalThis as { Float16Array?: unknown }).Float16Array === 'undefined') {
      throw new ModelError(file, `requires the extension ${name} (half-float data), which this browser cannot read`, 'UNSUPPORTED_EXTENSION');
    }
  }
  const ignored = [...declaredExtensions(json)].filter((n) => !required.has(n) && !READABLE.has(n));
  if (ignored.length) {
    warnings.push(
      `${ignored.length === 1 ? 'The optional extension' : 'The optional extensions'} ${ignored.join(', ')} ${ignored.length === 1 ? 'is' : 'are'} not supported and ${ignored.length === 1 ? 'was' : 'were'} ignored.`,
    );
  }
}

/** Pure: which decoders a file needs, from its declared extensions only (cheap, before reading). */
export function decodersNeeded(json: GltfJson): { draco: boolean; meshopt: boolean } {
  const declared = declaredExtensions(json);
  return { draco: declared.has(DRACO), meshopt: declared.has(MESHOPT) };
}

const isNode = () =>
  typeof process === 'object' && process !== null && typeof process.versions === 'object' && !!process.versions?.node;

let dracoModule: Promise<unknown> | null = null;
let meshoptModule: Promise<unknown> | null = null;

async function createDraco(): Promise<unknown> {
  // The emscripten build in draco3d runs in browsers and Node. Importing the decoder file
  // directly avoids pulling in the encoder that draco3d's index also requires.
  const mod = (await import('draco3d/draco_decoder_nodejs.js')) as unknown as { default: DracoFactory | { default: DracoFactory } };
  const create = typeof mod.default === 'function' ? mod.default : mod.default.default;
  const options: { wasmBinary?: ArrayBuffer } = {};
  if (!isNode()) {
    // In a browser the module would look for draco_decoder.wasm next to the page; Vite emits
    // the file as a hashed asset, so fetch it ourselves and hand over the bytes.
    const { default: wasmUrl } = await import('draco3d/draco_decoder.wasm?url');
    const response = await fetch(wasmUrl);
    if (!response.ok) throw new Error(`draco_decoder.wasm: HTTP ${response.status}`);
    options.wasmBinary = await response.arrayBuffer();
  }
  return create(options);
}

async function createMeshopt(): Promise<unknown> {
  const { MeshoptDecoder } = await import('meshoptimizer/decoder');
  await MeshoptDecoder.ready;
  return MeshoptDecoder;
}

type DracoFactory = (options: { wasmBinary?: ArrayBuffer }) => Promise<unknown>;

/** Loads (once per page) the decoders a file needs, keyed as gltf-transform's registerDependencies expects. */
export async function loadDecoders(file: string, needed: { draco: boolean; meshopt: boolean }): Promise<Record<string, unknown>> {
  const deps: Record<string, unknown> = {};
  const load = async (name: string, slot: 'draco' | 'meshopt') => {
    const cached = slot === 'draco' ? dracoModule : meshoptModule;
    const promise = cached ?? (slot === 'draco' ? createDraco() : createMeshopt());
    if (slot === 'draco') dracoModule = promise;
    else meshoptModule = promise;
    try {
      return await promise;
    } catch (e) {
      // Forget the failure so a later load (e.g. after the network returns) can retry.
      if (slot === 'draco') dracoModule = null;
      else meshoptModule = null;
      throw new ModelError(file, `needs the ${name} decoder, which failed to load (${(e as Error)?.message ?? e})`, 'UNSUPPORTED_EXTENSION');
    }
  };
  if (needed.draco) deps['draco3d.decoder'] = await load('Draco', 'draco');
  if (needed.meshopt) deps['meshopt.decoder'] = await load('meshopt', 'meshopt');
  return deps;
}
