// Builds the JSONDocument handed to gltf-transform: a shallow copy of the checked JSON with
// the few things patched that gltf-transform would crash on although the file is legal
// (or harmlessly quirky). The original JSON object is not modified.

import type { JSONDocument } from '@gltf-transform/core';
import { declaredExtensions, READABLE } from './extensions';
import type { GltfJson, MaterialJson, TextureJson } from './gltf-json';
import { withMaterialDefaults } from './material-defaults';

const COLLECTIONS = [
  'accessors',
  'animations',
  'buffers',
  'bufferViews',
  'cameras',
  'images',
  'materials',
  'meshes',
  'nodes',
  'samplers',
  'scenes',
  'skins',
  'textures',
] as const;

/** Image-source extensions gltf-transform is told to read (KHR_texture_basisu is not). */
const IMAGE_EXTENSIONS = ['EXT_texture_webp', 'EXT_texture_avif'];

export function prepareForReader(
  json: GltfJson,
  buffers: Record<string, unknown>[],
  images: Record<string, unknown>[],
  resources: Record<string, Uint8Array>,
  warnings: string[],
): JSONDocument {
  const copy: Record<string, unknown> = { ...json };
  // Some gltf-transform extensions iterate json.nodes etc. without checking they exist.
  for (const key of COLLECTIONS) copy[key] = json[key] ?? [];
  copy.buffers = buffers;
  copy.images = images;
  // gltf-transform only activates extensions listed in extensionsUsed.
  copy.extensionsUsed = [...declaredExtensions(json)];
  // gltf-transform refuses anything but "2.0"; a 2.x file is readable as 2.0 (warned earlier).
  copy.asset = { ...json.asset, version: '2.0' };
  copy.materials = dropImagelessTextures(json.textures ?? [], withMaterialDefaults(json.materials ?? [], warnings), warnings);
  return { json: copy as unknown as JSONDocument['json'], resources: resources as JSONDocument['resources'] };
}

/**
 * A texture without an image is legal JSON-wise (the validator's own samples have them) but
 * crashes gltf-transform's material reader, and has nothing to show anyway: unlink it.
 */
function dropImagelessTextures(textures: TextureJson[], materials: MaterialJson[], warnings: string[]): MaterialJson[] {
  const hasImage = (t: TextureJson | undefined) =>
    !!t &&
    (t.source !== undefined ||
      IMAGE_EXTENSIONS.some((e) => {
        const ext = t.extensions?.[e] as { source?: unknown } | undefined;
        return ext?.source !== undefined;
      }));
  const dropped = new Set<number>();
  const kept = materials.map((m) => {
    const strip = <T extends object>(holder: T): T => {
      const out = { ...holder } as Record<string, unknown>;
      for (const [key, value] of Object.entries(out)) {
        if (!/Texture$/.test(key) || typeof value !== 'object' || value === null) continue;
        const index = (value as { index?: unknown }).index as number;
        if (!hasImage(textures[index])) {
          dropped.add(index);
          delete out[key];
        }
      }
      return out as T;
    };
    const out = strip(m);
    if (m.pbrMetallicRoughness) out.pbrMetallicRoughness = strip(m.pbrMetallicRoughness);
    if (m.extensions) {
      out.extensions = Object.fromEntries(
        // Extensions Patina does not read are ignored by the reader, textures and all.
        Object.entries(m.extensions).map(([name, ext]) => [name, READABLE.has(name) && typeof ext === 'object' && ext !== null ? strip(ext as object) : ext]),
      );
    }
    return out;
  });
  if (dropped.size) {
    warnings.push(
      dropped.size === 1
        ? `Texture ${[...dropped][0]} has no image and was ignored.`
        : `${dropped.size} textures have no image and were ignored.`,
    );
  }
  return kept;
}
