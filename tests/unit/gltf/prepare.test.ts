// What the reader is handed: a patched copy of the checked JSON.

import { describe, expect, it } from 'vitest';
import type { GltfJson } from '../../../src/gltf/gltf-json';
import { prepareForReader } from '../../../src/gltf/prepare';
import { loadAsset, triangleGltf } from '../helpers/gltf';

describe('prepareForReader', () => {
  it('unlinks textures that have no image, with one warning, and loads the rest', async () => {
    const g = triangleGltf();
    g.json.textures = [{}];
    g.json.materials = [{ name: 'M', pbrMetallicRoughness: { baseColorTexture: { index: 0 } }, emissiveTexture: { index: 0 } }];
    g.json.meshes[0].primitives[0].material = 0;
    const asset = await loadAsset([g.file()]);
    expect(asset.materials[0].baseColorTexture).toBeNull();
    expect(asset.warnings).toContain('Texture 0 has no image and was ignored.');
  });

  it('leaves the JSON it was given untouched, and lists every declared extension as used', () => {
    const json: GltfJson = { asset: { version: '2.1' }, extensionsRequired: ['KHR_mesh_quantization'], materials: [{ alphaMode: 'BAD' } as never] };
    const before = JSON.stringify(json);
    const warnings: string[] = [];
    const { json: out } = prepareForReader(json, [], [], {}, warnings);
    expect(JSON.stringify(json)).toBe(before);
    expect(out.asset.version).toBe('2.0');
    expect(out.extensionsUsed).toEqual(['KHR_mesh_quantization']);
    expect(out.materials).toEqual([{}]);
    expect(out.nodes).toEqual([]);
    expect(warnings).toHaveLength(1);
  });
});
