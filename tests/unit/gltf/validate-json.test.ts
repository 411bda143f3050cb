// Structural checks on the raw JSON: versions, references, byte ranges, the node tree.

import { describe, expect, it } from 'vitest';
import { loadAsset, enc, failure, triangleGltf } from '../helpers/gltf';

describe('structure and bounds', () => {
  it('refuses glTF 1.0', async () => {
    const err = await failure(loadAsset([{ name: 'old.gltf', bytes: enc('{"asset":{"version":"1.0"}}') }]));
    expect(err.code).toBe('INVALID');
    expect(err.message).toContain('glTF 2.0 only');
  });

  it('refuses an accessor that reads past its bufferView with OUT_OF_BOUNDS', async () => {
    const g = triangleGltf('Box');
    g.json.accessors[0].count = 100;
    const err = await failure(loadAsset([g.file('box.gltf')]));
    expect(err.code).toBe('OUT_OF_BOUNDS');
    expect(err.message).toBe('box.gltf: accessor 0 (POSITION of mesh "Box") reads bytes 0–1200 but bufferView 0 has 36');
  });

  it('refuses a bufferView that reaches past its buffer with OUT_OF_BOUNDS', async () => {
    const g = triangleGltf();
    g.json.bufferViews[0].byteLength = 1000;
    const err = await failure(loadAsset([g.file()]));
    expect(err.code).toBe('OUT_OF_BOUNDS');
    expect(err.message).toContain('bufferView 0 covers bytes 0–1000');
  });

  it('refuses a dangling accessor reference with INVALID naming it', async () => {
    const g = triangleGltf();
    g.json.meshes[0].primitives[0].attributes.NORMAL = 42;
    const err = await failure(loadAsset([g.file()]));
    expect(err.code).toBe('INVALID');
    expect(err.message).toContain('NORMAL of mesh 0 "Tri" refers to accessor 42');
  });

  it('refuses a node hierarchy with a loop', async () => {
    const g = triangleGltf();
    g.json.nodes = [{ mesh: 0, children: [1] }, { children: [0] }];
    const err = await failure(loadAsset([g.file()]));
    expect(err.code).toBe('INVALID');
    expect(err.message).toMatch(/loop|lists itself|parent/);
  });
});

describe('texture references inside extensions', () => {
  it('are checked in the extensions Patina reads', async () => {
    const g = triangleGltf();
    g.json.extensionsUsed = ['KHR_materials_pbrSpecularGlossiness'];
    g.json.materials = [{ name: 'Old', extensions: { KHR_materials_pbrSpecularGlossiness: { diffuseTexture: { index: 9 } } } }];
    const err = await failure(loadAsset([g.file()]));
    expect(err.code).toBe('INVALID');
    expect(err.message).toContain('material 0 "Old" KHR_materials_pbrSpecularGlossiness.diffuseTexture refers to texture 9, which does not exist');
  });
});

describe('byte lengths', () => {
  it('refuses a buffer or bufferView without a whole, positive byteLength, naming it', async () => {
    const g = triangleGltf();
    g.json.bufferViews[0].byteLength = 0;
    expect((await failure(loadAsset([g.file('z.gltf')]))).message).toBe('z.gltf: bufferView 0 has byteLength 0; it must be a whole number ≥ 1');
    const file = triangleGltf().file('b.gltf');
    const json = JSON.parse(new TextDecoder().decode(file.bytes));
    json.buffers[0].byteLength = 2.5;
    expect((await failure(loadAsset([{ name: 'b.gltf', bytes: enc(JSON.stringify(json)) }]))).message).toBe('b.gltf: buffer 0 has byteLength 2.5; it must be a whole number ≥ 1');
  });
});
