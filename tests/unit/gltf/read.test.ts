// Bytes → gltf-transform Document: resources, decoders, the reader's own errors.

import { EXTMeshoptCompression, KHRDracoMeshCompression } from '@gltf-transform/extensions';
import draco3d from 'draco3d';
import { MeshoptEncoder } from 'meshoptimizer/encoder';
import { describe, expect, it } from 'vitest';
import { loadAsset, enc, failure, worldPositions, triples, triangleGltf, CUBE_POSITIONS, CUBE_INDICES, cubeDocument, io } from '../helpers/gltf';

describe('reading', () => {
  it('reads data: URI buffers (the RawGltf default) and GLB BIN chunks alike', async () => {
    const g = triangleGltf();
    const a = await loadAsset([g.file()]);
    const b = await loadAsset([g.glb()]);
    expect(Array.from(a.primitives[0].positions)).toEqual(Array.from(b.primitives[0].positions));
  });

  it('refuses a malformed data: URI', async () => {
    const file = triangleGltf().file();
    const json = JSON.parse(new TextDecoder().decode(file.bytes));
    json.buffers[0].uri = 'data:application/octet-stream;base64,#not base64#';
    const err = await failure(loadAsset([{ name: 'm.gltf', bytes: enc(JSON.stringify(json)) }]));
    expect(err.code).toBe('INVALID');
    expect(err.message).toContain('malformed data: URI');
  });

  it('wraps errors thrown inside gltf-transform as INVALID', async () => {
    const g = triangleGltf();
    g.json.cameras = [{ type: 'perspective' }]; // no "perspective" object: gltf-transform throws a TypeError
    const err = await failure(loadAsset([g.file()]));
    expect(err.code).toBe('INVALID');
    expect(err.message).toContain('could not be read');
  });
});

describe('compressed meshes', () => {
  it('decodes a KHR_draco_mesh_compression file', async () => {
    const doc = cubeDocument();
    doc.createExtension(KHRDracoMeshCompression).setRequired(true);
    const writer = io().registerDependencies({ 'draco3d.encoder': await draco3d.createEncoderModule() });
    const glb = await writer.writeBinary(doc);
    expect(new TextDecoder().decode(glb)).toContain('KHR_draco_mesh_compression');
    const asset = await loadAsset([{ name: 'draco.glb', bytes: glb }]);
    expect(asset.triangles).toBe(12);
    expect(asset.vertices).toBe(8);
    const pos = worldPositions(asset, asset.primitives[0]).map((p) => p.map((v) => Math.round(v * 1000) / 1000).join(','));
    expect(new Set(pos)).toEqual(new Set(triples(CUBE_POSITIONS).map((p) => p.join(','))));
  });

  it('decodes an EXT_meshopt_compression file', async () => {
    await MeshoptEncoder.ready;
    const doc = cubeDocument();
    doc.createExtension(EXTMeshoptCompression).setRequired(true);
    const glb = await io().registerDependencies({ 'meshopt.encoder': MeshoptEncoder }).writeBinary(doc);
    expect(new TextDecoder().decode(glb)).toContain('EXT_meshopt_compression');
    const asset = await loadAsset([{ name: 'meshopt.glb', bytes: glb }]);
    expect(asset.triangles).toBe(12);
    expect(triples(asset.primitives[0].indices).map((t) => t.sort().join())).toEqual(
      triples(CUBE_INDICES).map((t) => t.sort().join()),
    );
  });
});
