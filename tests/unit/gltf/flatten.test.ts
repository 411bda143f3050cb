// Document → world-space triangle lists: vertex data, primitive modes, the scene graph, limits.

import { Document } from '@gltf-transform/core';
import { describe, expect, it } from 'vitest';
import { loadAsset, enc, failure, worldPositions, triples, expectClose, RawGltf, triangleGltf, CUBE_POSITIONS, CUBE_INDICES, cubeDocument, io } from '../helpers/gltf';

describe('vertex data', () => {
  it('reads interleaved attributes from a strided bufferView', async () => {
    const g = new RawGltf();
    // x y z nx ny nz per vertex, 24-byte stride; normals deliberately not the face normal.
    const data = new Float32Array([0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0]);
    const view = g.view(data, { byteStride: 24, target: 34962 });
    const pos = g.accessor({ bufferView: view, byteOffset: 0, componentType: 5126, count: 3, type: 'VEC3', min: [0, 0, 0], max: [1, 1, 0] });
    const nrm = g.accessor({ bufferView: view, byteOffset: 12, componentType: 5126, count: 3, type: 'VEC3' });
    g.mesh([{ attributes: { POSITION: pos, NORMAL: nrm } }]);
    const asset = await loadAsset([g.sceneWith({ mesh: 0 }).file()]);
    const prim = asset.primitives[0];
    expectClose(worldPositions(asset, prim), [
      [0, 0, 0],
      [1, 0, 0],
      [0, 1, 0],
    ]);
    expect(triples(prim.normals)).toEqual([
      [0, 1, 0],
      [0, 1, 0],
      [0, 1, 0],
    ]);
    expect(Array.from(prim.indices)).toEqual([0, 1, 2]); // generated for a non-indexed primitive
  });

  it('applies sparse accessor substitutions', async () => {
    const g = new RawGltf();
    const base = g.view(new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]));
    const sparseIdx = g.view(new Uint16Array([1]));
    const sparseVal = g.view(new Float32Array([5, 0, 0]));
    const pos = g.accessor({
      bufferView: base,
      componentType: 5126,
      count: 3,
      type: 'VEC3',
      min: [0, 0, 0],
      max: [5, 1, 0],
      sparse: { count: 1, indices: { bufferView: sparseIdx, componentType: 5123 }, values: { bufferView: sparseVal } },
    });
    g.mesh([{ attributes: { POSITION: pos } }]);
    const asset = await loadAsset([g.sceneWith({ mesh: 0 }).file()]);
    expectClose(worldPositions(asset, asset.primitives[0]), [
      [0, 0, 0],
      [5, 0, 0],
      [0, 1, 0],
    ]);
  });

  it('dequantizes KHR_mesh_quantization int16 positions and int8 normals', async () => {
    const g = new RawGltf();
    g.json.extensionsUsed = ['KHR_mesh_quantization'];
    g.json.extensionsRequired = ['KHR_mesh_quantization'];
    // int16 VEC3 positions padded to an 8-byte stride, int8 VEC3 normals to a 4-byte stride.
    const pv = g.view(new Int16Array([32767, 0, 0, 0, 0, 32767, 0, 0, 0, 0, -32767, 0]), { byteStride: 8 });
    const nv = g.view(new Int8Array([127, 0, 0, 0, 0, -127, 0, 0, 0, 0, -128, 0]), { byteStride: 4 });
    const pos = g.accessor({ bufferView: pv, componentType: 5122, normalized: true, count: 3, type: 'VEC3', min: [0, 0, -32767], max: [32767, 32767, 0] });
    const nrm = g.accessor({ bufferView: nv, componentType: 5120, normalized: true, count: 3, type: 'VEC3' });
    g.mesh([{ attributes: { POSITION: pos, NORMAL: nrm } }]);
    const asset = await loadAsset([g.sceneWith({ mesh: 0 }).file()]);
    const prim = asset.primitives[0];
    expectClose(worldPositions(asset, prim), [
      [1, 0, 0],
      [0, 1, 0],
      [0, 0, -1],
    ]);
    expect(triples(prim.normals)).toEqual([
      [1, 0, 0],
      [0, -1, 0],
      [0, 0, -1],
    ]);
  });

  it('converts non-normalized quantized positions as integers, scaled by the node', async () => {
    const g = new RawGltf();
    g.json.extensionsUsed = ['KHR_mesh_quantization'];
    g.json.extensionsRequired = ['KHR_mesh_quantization'];
    const pv = g.view(new Int16Array([0, 0, 0, 0, 100, 0, 0, 0, 0, 100, 0, 0]), { byteStride: 8 });
    const pos = g.accessor({ bufferView: pv, componentType: 5122, count: 3, type: 'VEC3', min: [0, 0, 0], max: [100, 100, 0] });
    g.mesh([{ attributes: { POSITION: pos } }]);
    const asset = await loadAsset([g.sceneWith({ mesh: 0, scale: [0.01, 0.01, 0.01] }).file()]);
    expectClose(worldPositions(asset, asset.primitives[0]), [
      [0, 0, 0],
      [1, 0, 0],
      [0, 1, 0],
    ]);
  });

  it('computes flat unit normals for a triangle without NORMAL', async () => {
    const asset = await loadAsset([triangleGltf().file()]);
    expect(triples(asset.primitives[0].normals)).toEqual([
      [0, 0, 1],
      [0, 0, 1],
      [0, 0, 1],
    ]);
  });

  it('computes smooth normals pointing outward for an indexed cube without NORMAL', async () => {
    const asset = await loadAsset([{ name: 'cube.glb', bytes: await io().writeBinary(cubeDocument()) }]);
    const prim = asset.primitives[0];
    const pos = triples(prim.positions);
    triples(prim.normals).forEach((n, i) => {
      expect(Math.hypot(...n)).toBeCloseTo(1, 5);
      // Normalised space is centred on the cube, so outward means along the position.
      expect(n[0] * pos[i][0] + n[1] * pos[i][1] + n[2] * pos[i][2]).toBeGreaterThan(0.5);
    });
  });

  it('pads vec3 COLOR_0 to rgba and decodes normalized u8 colours', async () => {
    const g = triangleGltf();
    const col = g.accessor({ bufferView: g.view(new Uint8Array([255, 0, 0, 0, 0, 255, 0, 0, 0, 0, 51, 0]), { byteStride: 4 }), componentType: 5121, normalized: true, count: 3, type: 'VEC3' });
    g.json.meshes[0].primitives[0].attributes.COLOR_0 = col;
    const asset = await loadAsset([g.file()]);
    expectClose(triples(asset.primitives[0].colors!, 4), [
      [1, 0, 0, 1],
      [0, 1, 0, 1],
      [0, 0, 0.2, 1],
    ]);
  });

  it('keeps u32 indices and widens u8 indices to Uint32Array', async () => {
    const a32 = await loadAsset([{ name: 'c.glb', bytes: await io().writeBinary(cubeDocument(new Uint32Array(CUBE_INDICES))) }]);
    expect(a32.primitives[0].indices).toBeInstanceOf(Uint32Array);
    expect(Array.from(a32.primitives[0].indices)).toEqual(CUBE_INDICES);

    const g = new RawGltf();
    const pos = g.positions([0, 0, 0, 1, 0, 0, 0, 1, 0]);
    g.mesh([{ attributes: { POSITION: pos }, indices: g.indices([2, 0, 1], Uint8Array) }]);
    const a8 = await loadAsset([g.sceneWith({ mesh: 0 }).file()]);
    expect(a8.primitives[0].indices).toBeInstanceOf(Uint32Array);
    expect(Array.from(a8.primitives[0].indices)).toEqual([2, 0, 1]);
  });

  it('refuses non-finite positions', async () => {
    const g = new RawGltf();
    const pos = g.accessor({ bufferView: g.view(new Float32Array([0, 0, 0, NaN, 0, 0, 0, 1, 0])), componentType: 5126, count: 3, type: 'VEC3', min: [0, 0, 0], max: [1, 1, 0] });
    g.mesh([{ attributes: { POSITION: pos } }], 'Broken');
    const err = await failure(loadAsset([g.sceneWith({ mesh: 0 }).file()]));
    expect(err.code).toBe('INVALID');
    expect(err.message).toContain('non-finite POSITION values');
    expect(err.message).toContain('"Broken"');
  });

  it('refuses index values beyond the vertex count with OUT_OF_BOUNDS', async () => {
    const g = new RawGltf();
    const pos = g.positions([0, 0, 0, 1, 0, 0, 0, 1, 0]);
    g.mesh([{ attributes: { POSITION: pos }, indices: g.indices([0, 1, 5]) }], 'Tri');
    const err = await failure(loadAsset([g.sceneWith({ mesh: 0 }).file()]));
    expect(err.code).toBe('OUT_OF_BOUNDS');
    expect(err.message).toContain('indices of mesh "Tri" contain 5');
  });
});

describe('primitive modes', () => {
  it('unrolls a non-indexed TRIANGLE_STRIP', async () => {
    const g = new RawGltf();
    const pos = g.positions([0, 0, 0, 0, 1, 0, 1, 0, 0, 1, 1, 0, 2, 0, 0]);
    g.mesh([{ attributes: { POSITION: pos }, mode: 5 }]);
    const asset = await loadAsset([g.sceneWith({ mesh: 0 }).file()]);
    expect(Array.from(asset.primitives[0].indices)).toEqual([0, 1, 2, 1, 3, 2, 2, 3, 4]);
    expect(asset.triangles).toBe(3);
  });

  it('unrolls an indexed TRIANGLE_FAN', async () => {
    const g = new RawGltf();
    const pos = g.positions([0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, -1, 1, 0]);
    g.mesh([{ attributes: { POSITION: pos }, indices: g.indices([0, 1, 2, 3, 4]), mode: 6 }]);
    const asset = await loadAsset([g.sceneWith({ mesh: 0 }).file()]);
    expect(Array.from(asset.primitives[0].indices)).toEqual([1, 2, 0, 2, 3, 0, 3, 4, 0]);
    // Fans keep counter-clockwise winding: computed normals face +Z.
    expect(triples(asset.primitives[0].normals)[0]).toEqual([0, 0, 1]);
  });

  it('keeps point and line primitives beside the triangles, loops and strips as segment pairs', async () => {
    const g = new RawGltf();
    const pos = g.positions([0, 0, 0, 1, 0, 0, 0, 1, 0]);
    g.mesh([
      { attributes: { POSITION: pos } },
      { attributes: { POSITION: pos }, mode: 0 },
      { attributes: { POSITION: pos }, mode: 1 },
      { attributes: { POSITION: pos }, mode: 2 },
      { attributes: { POSITION: pos }, mode: 3 },
    ]);
    const asset = await loadAsset([g.sceneWith({ mesh: 0 }).file()]);
    expect(asset.primitives).toHaveLength(1);
    expect(asset.lines.map((l) => [l.topology, Array.from(l.indices)])).toEqual([
      ['points', [0, 1, 2]],
      ['lines', [0, 1]], // LINES: 3 indices, the odd one dropped
      ['lines', [0, 1, 1, 2, 2, 0]], // LINE_LOOP closes
      ['lines', [0, 1, 1, 2]], // LINE_STRIP
    ]);
    expect(asset.warnings.join(' ')).not.toMatch(/skipped/);
    // Lines share the triangles' normalised space: the same vertices land at the same place.
    expect(Array.from(asset.lines[0].positions)).toEqual(Array.from(asset.primitives[0].positions));
  });

  it('draws a points-only file and says the procedural layers need triangles', async () => {
    const g = new RawGltf();
    const pos = g.positions([0, 0, 0, 1, 0, 0, 0, 1, 0]);
    g.mesh([{ attributes: { POSITION: pos }, mode: 0 }]);
    const asset = await loadAsset([g.sceneWith({ mesh: 0 }).file('points.gltf')]);
    expect(asset.primitives).toHaveLength(0);
    expect(asset.lines).toHaveLength(1);
    expect(asset.vertices).toBe(3);
    expect(asset.warnings.some((w) => /only points and lines.*procedural layers apply to triangles/.test(w))).toBe(true);
  });

  it('refuses a file without meshes with NO_TRIANGLES', async () => {
    const err = await failure(loadAsset([{ name: 'empty.gltf', bytes: enc('{"asset":{"version":"2.0"}}') }]));
    expect(err.code).toBe('NO_TRIANGLES');
    expect(err.message).toContain('has no meshes');
  });
});

describe('scene graph', () => {
  it('bakes parent and child node transforms into the vertices', async () => {
    const g = new RawGltf();
    const pos = g.positions([0, 0, 0, 1, 0, 0, 0, 1, 0]);
    g.mesh([{ attributes: { POSITION: pos } }]);
    g.json.nodes.push({ translation: [10, 0, 0], children: [1] }, { mesh: 0, translation: [0, 5, 0], scale: [2, 2, 2] });
    g.json.scenes.push({ nodes: [0] });
    const asset = await loadAsset([g.file()]);
    expectClose(worldPositions(asset, asset.primitives[0]), [
      [10, 5, 0],
      [12, 5, 0],
      [10, 7, 0],
    ]);
    expect(asset.bounds.center).toEqual([11, 6, 0]);
    expect(asset.bounds.radius).toBeCloseTo(Math.SQRT2, 6);
  });

  it('flips the winding under a mirroring transform and keeps normals outward', async () => {
    const g = triangleGltf();
    g.json.nodes[0].scale = [-1, 1, 1];
    const asset = await loadAsset([g.file()]);
    const prim = asset.primitives[0];
    expect(Array.from(prim.indices)).toEqual([0, 2, 1]);
    expectClose(worldPositions(asset, prim), [
      [0, 0, 0],
      [-1, 0, 0],
      [0, 1, 0],
    ]);
    expect(triples(prim.normals)[0]).toEqual([0, 0, 1]);
  });

  it('transforms file normals with the inverse transpose and flips tangent handedness', async () => {
    const doc = new Document();
    const buf = doc.createBuffer();
    const acc = (type: 'VEC3' | 'VEC4', a: number[]) => doc.createAccessor().setType(type).setBuffer(buf).setArray(new Float32Array(a));
    const prim = doc
      .createPrimitive()
      .setAttribute('POSITION', acc('VEC3', [0, 0, 0, 1, 0, 0, 0, 1, 0]))
      .setAttribute('NORMAL', acc('VEC3', [0.6, 0, 0.8, 0.6, 0, 0.8, 0.6, 0, 0.8]))
      .setAttribute('TANGENT', acc('VEC4', [1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1]));
    // Non-uniform mirror: x scaled by −2.
    doc.createScene().addChild(doc.createNode().setScale([-2, 1, 1]).setMesh(doc.createMesh().addPrimitive(prim)));
    const asset = await loadAsset([{ name: 'n.glb', bytes: await io().writeBinary(doc) }]);
    const p = asset.primitives[0];
    // (0.6, 0, 0.8) · diag(−1/2, 1, 1) = (−0.3, 0, 0.8), normalised.
    const len = Math.hypot(0.3, 0.8);
    expectClose(triples(p.normals).slice(0, 1), [[-0.3 / len, 0, 0.8 / len]]);
    expectClose(triples(p.tangents!, 4).slice(0, 1), [[-1, 0, 0, -1]]);
  });

  it('draws every scene when there is no default scene, only the default one otherwise', async () => {
    const g = new RawGltf();
    const pos = g.positions([0, 0, 0, 1, 0, 0, 0, 1, 0]);
    g.mesh([{ attributes: { POSITION: pos } }]);
    g.json.nodes.push({ mesh: 0 }, { mesh: 0, translation: [5, 0, 0] });
    g.json.scenes.push({ nodes: [0] }, { nodes: [1] });
    expect((await loadAsset([g.file()])).primitives).toHaveLength(2);
    g.json.scene = 1;
    const one = await loadAsset([g.file()]);
    expect(one.primitives).toHaveLength(1);
    expect(one.bounds.center[0]).toBeCloseTo(5.5, 6);
  });

  it('bakes EXT_mesh_gpu_instancing instances into one merged primitive', async () => {
    const g = triangleGltf();
    g.json.extensionsUsed = ['EXT_mesh_gpu_instancing'];
    const t = g.accessor({ bufferView: g.view(new Float32Array([0, 0, 0, 10, 0, 0, 20, 0, 0])), componentType: 5126, count: 3, type: 'VEC3' });
    g.json.nodes[0].extensions = { EXT_mesh_gpu_instancing: { attributes: { TRANSLATION: t } } };
    const asset = await loadAsset([g.file()]);
    expect(asset.primitives).toHaveLength(1);
    expect(asset.triangles).toBe(3);
    expect(Array.from(asset.primitives[0].indices)).toEqual([0, 1, 2, 3, 4, 5, 6, 7, 8]);
    expectClose(worldPositions(asset, asset.primitives[0]).slice(6), [
      [20, 0, 0],
      [21, 0, 0],
      [20, 1, 0],
    ]);
  });

  it('refuses more triangles than LIMITS.maxTriangles with TOO_LARGE', async () => {
    const g = new RawGltf();
    const pos = g.positions(CUBE_POSITIONS);
    g.mesh([{ attributes: { POSITION: pos }, indices: g.indices(CUBE_INDICES) }]);
    g.json.extensionsUsed = ['EXT_mesh_gpu_instancing'];
    // A million instances of 12 triangles; the accessor has no bufferView (all zeros, cheap).
    const t = g.accessor({ componentType: 5126, count: 1_000_000, type: 'VEC3' });
    g.sceneWith({ mesh: 0, extensions: { EXT_mesh_gpu_instancing: { attributes: { TRANSLATION: t } } } });
    const err = await failure(loadAsset([g.file('huge.gltf')]));
    expect(err.code).toBe('TOO_LARGE');
    expect(err.message).toBe('huge.gltf: has 12,000,000 triangles; Patina draws at most 10,000,000');
  });
});
