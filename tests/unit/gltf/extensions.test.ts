// Which extensions are read, ignored or refused, and which decoders a file needs.

import { describe, expect, it } from 'vitest';
import { decodersNeeded, READ_EXTENSIONS } from '../../../src/gltf/extensions';
import { loadAsset, failure, triangleGltf } from '../helpers/gltf';

describe('extensions', () => {
  it('chooses decoders from the declared extensions only', () => {
    expect(decodersNeeded({ extensionsUsed: ['KHR_draco_mesh_compression'] })).toEqual({ draco: true, meshopt: false });
    expect(decodersNeeded({ extensionsRequired: ['EXT_meshopt_compression'] })).toEqual({ draco: false, meshopt: true });
    expect(decodersNeeded({ extensionsUsed: ['KHR_texture_transform'] })).toEqual({ draco: false, meshopt: false });
    expect(decodersNeeded({})).toEqual({ draco: false, meshopt: false });
  });

  it('refuses a required extension nobody supports with UNSUPPORTED_EXTENSION', async () => {
    const g = triangleGltf();
    g.json.extensionsUsed = ['EXT_made_up'];
    g.json.extensionsRequired = ['EXT_made_up'];
    const err = await failure(loadAsset([g.file()]));
    expect(err.code).toBe('UNSUPPORTED_EXTENSION');
    expect(err.message).toContain('EXT_made_up');
  });

  it('loads with a warning when an unknown extension is only used', async () => {
    const g = triangleGltf();
    g.json.extensionsUsed = ['EXT_made_up'];
    const asset = await loadAsset([g.file()]);
    expect(asset.warnings.join(' ')).toContain('EXT_made_up');
  });

  it('refuses KTX2 textures when they are required', async () => {
    const g = triangleGltf();
    g.json.extensionsUsed = ['KHR_texture_basisu'];
    g.json.extensionsRequired = ['KHR_texture_basisu'];
    const err = await failure(loadAsset([g.file()]));
    expect(err.code).toBe('UNSUPPORTED_EXTENSION');
    expect(err.message).toContain('KHR_texture_basisu');
  });
});

describe('the extensions Patina reads', () => {
  it('registers exactly the README list with gltf-transform', () => {
    expect(READ_EXTENSIONS.map((e) => e.EXTENSION_NAME).sort()).toEqual([
      'EXT_mesh_gpu_instancing',
      'EXT_meshopt_compression',
      'EXT_texture_avif',
      'EXT_texture_webp',
      'KHR_accessor_float16',
      'KHR_accessor_float64',
      'KHR_draco_mesh_compression',
      'KHR_materials_emissive_strength',
      'KHR_materials_pbrSpecularGlossiness',
      'KHR_mesh_primitive_restart',
      'KHR_mesh_quantization',
      'KHR_node_visibility',
      'KHR_texture_transform',
    ]);
  });

  it('ignores an optional extension gltf-transform knows but Patina does not read, with a warning', async () => {
    const g = triangleGltf();
    g.json.extensionsUsed = ['KHR_materials_clearcoat', 'KHR_lights_punctual'];
    g.json.materials = [{ extensions: { KHR_materials_clearcoat: { clearcoatFactor: 1, clearcoatTexture: { index: 9 } } } }];
    g.json.meshes[0].primitives[0].material = 0;
    const asset = await loadAsset([g.file()]);
    expect(asset.triangles).toBe(1);
    // A bad texture index inside an ignored extension cannot hurt, so it does not refuse the file.
    expect(asset.warnings).toContain('The optional extensions KHR_materials_clearcoat, KHR_lights_punctual are not supported and were ignored.');
  });

  it('refuses a required extension Patina does not read, even one gltf-transform knows', async () => {
    const g = triangleGltf();
    g.json.extensionsUsed = ['KHR_materials_unlit'];
    g.json.extensionsRequired = ['KHR_materials_unlit'];
    const err = await failure(loadAsset([g.file('unlit.gltf')]));
    expect(err.code).toBe('UNSUPPORTED_EXTENSION');
    expect(err.message).toBe('unlit.gltf: requires the extension KHR_materials_unlit, which Patina does not support');
  });

  it('hides a node KHR_node_visibility marks invisible', async () => {
    const g = triangleGltf();
    g.json.extensionsUsed = ['KHR_node_visibility'];
    g.json.nodes.push({ mesh: 0, translation: [5, 0, 0], extensions: { KHR_node_visibility: { visible: false } } });
    g.json.scenes[0].nodes.push(1);
    expect((await loadAsset([g.file()])).primitives).toHaveLength(1);
  });
});
