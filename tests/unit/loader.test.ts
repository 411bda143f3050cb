// Loader tests: every input is built in code, either with gltf-transform (valid files) or as
// raw JSON + bytes (the broken and unusual ones gltf-transform would never write).

import { Document, NodeIO } from '@gltf-transform/core';
import {
  ALL_EXTENSIONS,
  EXTMeshoptCompression,
  KHRDracoMeshCompression,
  KHRMaterialsEmissiveStrength,
  KHRMaterialsPBRSpecularGlossiness,
  KHRTextureTransform,
} from '@gltf-transform/extensions';
import draco3d from 'draco3d';
import { MeshoptEncoder } from 'meshoptimizer/encoder';
import { describe, expect, it } from 'vitest';
import { ModelError } from '../../src/gltf/asset';
import type { Asset, PrimitiveDesc } from '../../src/gltf/asset';
import { decodersNeeded } from '../../src/gltf/extensions';
import {
  computeNormals,
  splitAtRestart,
  toFloat32,
  unrollFan,
  unrollStrip,
} from '../../src/gltf/geometry';
import { findJsonSyntaxError } from '../../src/gltf/json-error';
import { filesFromFileList, loadModel } from '../../src/gltf/load';
import type { InputFile } from '../../src/gltf/load';
import { chooseMainFile } from '../../src/gltf/sources';
import { decodeDataUri, resolveUrl } from '../../src/gltf/uri';

// ---------------------------------------------------------------------------------------------
// Helpers

const PNG_1x1 = Uint8Array.from(
  atob('iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAADUlEQVR42mNk+M9QDwADhgGAWjR9awAAAABJRU5ErkJggg=='),
  (c) => c.charCodeAt(0),
);

const loadAsset = async (...args: Parameters<typeof loadModel>): Promise<Asset> => (await loadModel(...args)).asset;
const enc = (s: string) => new TextEncoder().encode(s);

/** Expects the promise to reject with a ModelError and returns it. */
async function failure(p: Promise<unknown>): Promise<ModelError> {
  try {
    await p;
  } catch (e) {
    expect(e).toBeInstanceOf(ModelError);
    return e as ModelError;
  }
  throw new Error('expected the load to fail');
}

/** Positions back in model units: p · r + c. */
function worldPositions(asset: Asset, prim: PrimitiveDesc): number[][] {
  const { center, radius } = asset.bounds;
  const out: number[][] = [];
  for (let i = 0; i < prim.positions.length; i += 3) {
    out.push([0, 1, 2].map((k) => prim.positions[i + k] * radius + center[k]));
  }
  return out;
}

function triples(a: ArrayLike<number>, n = 3): number[][] {
  const out: number[][] = [];
  for (let i = 0; i < a.length; i += n) out.push(Array.from({ length: n }, (_, k) => a[i + k]));
  return out;
}

function expectClose(actual: number[][], expected: number[][], digits = 5): void {
  expect(actual.length).toBe(expected.length);
  actual.forEach((row, i) => row.forEach((v, k) => expect(v).toBeCloseTo(expected[i][k], digits)));
}

/**
 * Raw glTF JSON with one embedded (data: URI) buffer. Lets tests write exactly the
 * bytes and JSON they need, including things no exporter would produce.
 */
class RawGltf {
  json: Record<string, any> = { asset: { version: '2.0' }, bufferViews: [], accessors: [], meshes: [], nodes: [], scenes: [] };
  private parts: Uint8Array[] = [];
  private length = 0;

  view(data: ArrayBufferView, extra: Record<string, unknown> = {}): number {
    const bytes = new Uint8Array(data.buffer, data.byteOffset, data.byteLength);
    const byteOffset = this.length;
    this.parts.push(bytes);
    this.length += bytes.length;
    const pad = (4 - (this.length % 4)) % 4;
    if (pad) {
      this.parts.push(new Uint8Array(pad));
      this.length += pad;
    }
    this.json.bufferViews.push({ buffer: 0, byteOffset, byteLength: bytes.length, ...extra });
    return this.json.bufferViews.length - 1;
  }

  accessor(def: Record<string, unknown>): number {
    this.json.accessors.push(def);
    return this.json.accessors.length - 1;
  }

  /** A float VEC3 POSITION accessor (with min/max) over its own bufferView. */
  positions(values: number[]): number {
    const min = [0, 1, 2].map((k) => Math.min(...values.filter((_, i) => i % 3 === k)));
    const max = [0, 1, 2].map((k) => Math.max(...values.filter((_, i) => i % 3 === k)));
    return this.accessor({ bufferView: this.view(new Float32Array(values)), componentType: 5126, count: values.length / 3, type: 'VEC3', min, max });
  }

  indices(values: number[], ctor: typeof Uint8Array | typeof Uint16Array | typeof Uint32Array = Uint16Array): number {
    const componentType = ctor === Uint8Array ? 5121 : ctor === Uint16Array ? 5123 : 5125;
    return this.accessor({ bufferView: this.view(new ctor(values)), componentType, count: values.length, type: 'SCALAR' });
  }

  mesh(primitives: Record<string, unknown>[], name = 'Mesh'): number {
    this.json.meshes.push({ name, primitives });
    return this.json.meshes.length - 1;
  }

  /** One node per mesh (or the given nodes) in one scene. */
  sceneWith(...nodes: Record<string, unknown>[]): this {
    for (const n of nodes) this.json.nodes.push(n);
    this.json.scenes.push({ nodes: nodes.map((_, i) => this.json.nodes.length - nodes.length + i) });
    this.json.scene = 0;
    return this;
  }

  bin(): Uint8Array {
    const out = new Uint8Array(this.length);
    let o = 0;
    for (const p of this.parts) {
      out.set(p, o);
      o += p.length;
    }
    return out;
  }

  /** The .gltf with its buffer as a base64 data: URI. */
  file(name = 'model.gltf'): InputFile {
    const bin = this.bin();
    const json = { ...this.json, buffers: [{ byteLength: bin.length, uri: `data:application/octet-stream;base64,${Buffer.from(bin).toString('base64')}` }] };
    return { name, bytes: enc(JSON.stringify(json)) };
  }

  /** The same content as a GLB. */
  glb(name = 'model.glb'): InputFile {
    return { name, bytes: makeGlb({ ...this.json, buffers: [{ byteLength: this.length }] }, this.bin()) };
  }
}

/** GLB container by hand, so tests can also corrupt it. */
function makeGlb(json: unknown, bin?: Uint8Array): Uint8Array {
  const text = enc(JSON.stringify(json));
  const jsonLen = Math.ceil(text.length / 4) * 4;
  const binLen = bin ? Math.ceil(bin.length / 4) * 4 : 0;
  const total = 12 + 8 + jsonLen + (bin ? 8 + binLen : 0);
  const out = new Uint8Array(total);
  const dv = new DataView(out.buffer);
  dv.setUint32(0, 0x46546c67, true);
  dv.setUint32(4, 2, true);
  dv.setUint32(8, total, true);
  dv.setUint32(12, jsonLen, true);
  dv.setUint32(16, 0x4e4f534a, true);
  out.fill(0x20, 20, 20 + jsonLen);
  out.set(text, 20);
  if (bin) {
    dv.setUint32(20 + jsonLen, binLen, true);
    dv.setUint32(24 + jsonLen, 0x004e4942, true);
    out.set(bin, 28 + jsonLen);
  }
  return out;
}

/** A triangle in the XY plane, counter-clockwise seen from +Z. */
function triangleGltf(name = 'Tri'): RawGltf {
  const g = new RawGltf();
  const pos = g.positions([0, 0, 0, 1, 0, 0, 0, 1, 0]);
  g.mesh([{ attributes: { POSITION: pos }, indices: g.indices([0, 1, 2]) }], name);
  return g.sceneWith({ mesh: 0 });
}

/** Unit cube, 8 shared corners, outward counter-clockwise faces. */
const CUBE_POSITIONS = [0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1];
const CUBE_INDICES = [0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4, 2, 3, 7, 2, 7, 6, 1, 2, 6, 1, 6, 5, 0, 4, 7, 0, 7, 3];

function cubeDocument(indices: Uint16Array | Uint32Array = new Uint16Array(CUBE_INDICES)): Document {
  const doc = new Document();
  const buffer = doc.createBuffer();
  const pos = doc.createAccessor().setType('VEC3').setBuffer(buffer).setArray(new Float32Array(CUBE_POSITIONS));
  const idx = doc.createAccessor().setType('SCALAR').setBuffer(buffer).setArray(indices);
  const mesh = doc.createMesh('Cube').addPrimitive(doc.createPrimitive().setAttribute('POSITION', pos).setIndices(idx));
  doc.createScene().addChild(doc.createNode('cube').setMesh(mesh));
  return doc;
}

const io = () => new NodeIO().registerExtensions(ALL_EXTENSIONS);

// ---------------------------------------------------------------------------------------------

describe('geometry and parsing helpers', () => {
  it('unrolls triangle strips with alternating winding, dropping degenerate stitches', () => {
    expect(unrollStrip([0, 1, 2, 3, 4])).toEqual([0, 1, 2, 1, 3, 2, 2, 3, 4]);
    expect(unrollStrip([0, 1, 2, 2, 3, 4])).toEqual([0, 1, 2, 2, 4, 3]); // triangle 3 is odd: (v3, v5, v4)
  });

  it('unrolls triangle fans around the first vertex', () => {
    expect(unrollFan([0, 1, 2, 3, 4])).toEqual([1, 2, 0, 2, 3, 0, 3, 4, 0]);
    expect(unrollFan([0, 1])).toEqual([]);
  });

  it('splits index runs at primitive-restart values', () => {
    const runs = splitAtRestart(new Uint32Array([0, 1, 2, 255, 3, 4, 5]), 255);
    expect(runs.map((r) => Array.from(r))).toEqual([
      [0, 1, 2],
      [3, 4, 5],
    ]);
    expect(splitAtRestart(new Uint32Array([0, 1, 2]), null)).toHaveLength(1);
  });

  it('dequantizes normalized integers per the glTF formulas', () => {
    expect(Array.from(toFloat32(new Int8Array([127, -127, -128, 0]), 5120, true))).toEqual([1, -1, -1, 0]);
    expect(Array.from(toFloat32(new Uint8Array([255, 0, 51]), 5121, true))).toEqual([1, 0, 0.20000000298023224]);
    expect(Array.from(toFloat32(new Int16Array([32767, -32768]), 5122, true))).toEqual([1, -1]);
    expect(Array.from(toFloat32(new Uint16Array([65535]), 5123, true))).toEqual([1]);
    expect(Array.from(toFloat32(new Int16Array([100, -3]), 5122, false))).toEqual([100, -3]);
  });

  it('computes area-weighted normals that are unit length', () => {
    const n = computeNormals(new Float32Array([0, 0, 0, 2, 0, 0, 0, 2, 0]), new Uint32Array([0, 1, 2]));
    expect(Array.from(n)).toEqual([0, 0, 1, 0, 0, 1, 0, 0, 1]);
  });

  it('decodes base64 and percent-encoded data: URIs and rejects malformed ones', () => {
    expect(Array.from(decodeDataUri('data:application/octet-stream;base64,AAEC/w==')!.bytes)).toEqual([0, 1, 2, 255]);
    expect(Array.from(decodeDataUri('data:application/gltf-buffer,%00%01A')!.bytes)).toEqual([0, 1, 65]);
    expect(decodeDataUri('data:application/octet-stream;base64,@@@@')).toBeNull();
    expect(decodeDataUri('data:nocomma')).toBeNull();
  });

  it('resolves resource URLs like a browser, also against relative bases', () => {
    expect(resolveUrl('https://a.test/m/x/scene.gltf', '../t/img.png')).toBe('https://a.test/m/t/img.png');
    expect(resolveUrl('models/box/scene.gltf', 'scene.bin')).toBe('models/box/scene.bin');
    expect(resolveUrl('models/box/scene.gltf', '../shared/a.png')).toBe('models/shared/a.png');
    expect(resolveUrl('/m/scene.gltf', 'b%20c.bin')).toBe('/m/b%20c.bin');
  });

  it('finds the line and column of a JSON syntax error', () => {
    const err = findJsonSyntaxError('{\n  "asset": {\n    "version": "2.0",\n  }\n}');
    expect(err.line).toBe(4);
    expect(err.column).toBe(3);
    expect(findJsonSyntaxError('{"a": [1, 2').reason).toMatch(/end of file/);
  });

  it('picks the shallowest glTF file among dropped files, GLB first on a tie', () => {
    expect(chooseMainFile(['Box/tex.png', 'Box/Box.gltf', 'Box/Box0.bin'])).toBe(1);
    expect(chooseMainFile(['a/b/deep.gltf', 'a/top.gltf'])).toBe(1);
    expect(chooseMainFile(['m.gltf', 'm.glb'])).toBe(1);
    expect(chooseMainFile(['readme.txt'])).toBe(-1);
  });

  it('chooses decoders from the declared extensions only', () => {
    expect(decodersNeeded({ extensionsUsed: ['KHR_draco_mesh_compression'] })).toEqual({ draco: true, meshopt: false });
    expect(decodersNeeded({ extensionsRequired: ['EXT_meshopt_compression'] })).toEqual({ draco: false, meshopt: true });
    expect(decodersNeeded({ extensionsUsed: ['KHR_texture_transform'] })).toEqual({ draco: false, meshopt: false });
    expect(decodersNeeded({})).toEqual({ draco: false, meshopt: false });
  });
});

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

  it('skips point and line primitives with one warning', async () => {
    const g = new RawGltf();
    const pos = g.positions([0, 0, 0, 1, 0, 0, 0, 1, 0]);
    g.mesh([
      { attributes: { POSITION: pos } },
      { attributes: { POSITION: pos }, mode: 0 },
      { attributes: { POSITION: pos }, mode: 1 },
      { attributes: { POSITION: pos }, mode: 3 },
    ]);
    const asset = await loadAsset([g.sceneWith({ mesh: 0 }).file()]);
    expect(asset.primitives).toHaveLength(1);
    expect(asset.warnings).toContain('3 point/line primitives skipped (Patina draws triangles only).');
  });

  it('refuses a points-only file with NO_TRIANGLES', async () => {
    const g = new RawGltf();
    const pos = g.positions([0, 0, 0, 1, 0, 0, 0, 1, 0]);
    g.mesh([{ attributes: { POSITION: pos }, mode: 0 }]);
    const err = await failure(loadAsset([g.sceneWith({ mesh: 0 }).file('points.gltf')]));
    expect(err.code).toBe('NO_TRIANGLES');
    expect(err.message).toBe('points.gltf: contains no triangles to draw (only points/lines)');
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

  it('refuses a node hierarchy with a loop', async () => {
    const g = triangleGltf();
    g.json.nodes = [{ mesh: 0, children: [1] }, { children: [0] }];
    const err = await failure(loadAsset([g.file()]));
    expect(err.code).toBe('INVALID');
    expect(err.message).toMatch(/loop|lists itself|parent/);
  });
});

describe('normalisation', () => {
  it('centres on the bounding-box centre and scales to a unit bounding sphere', async () => {
    const g = new RawGltf();
    const pos = g.positions([100, 200, 300, 104, 200, 300, 100, 206, 300, 100, 200, 312]);
    g.mesh([{ attributes: { POSITION: pos }, indices: g.indices([0, 1, 2, 0, 2, 3, 0, 3, 1]) }]);
    const asset = await loadAsset([g.sceneWith({ mesh: 0 }).file()]);
    expect(asset.bounds.center).toEqual([102, 203, 306]);
    const pts = triples(asset.primitives[0].positions);
    const radius = Math.max(...pts.map((p) => Math.hypot(...p)));
    expect(radius).toBeCloseTo(1, 6);
    const lo = [0, 1, 2].map((k) => Math.min(...pts.map((p) => p[k])));
    const hi = [0, 1, 2].map((k) => Math.max(...pts.map((p) => p[k])));
    [0, 1, 2].forEach((k) => expect(lo[k] + hi[k]).toBeCloseTo(0, 6));
    expect(asset.bounds.radius).toBeCloseTo(Math.hypot(2, 3, 6), 5);
    expect(asset.triangles).toBe(3);
    expect(asset.vertices).toBe(4);
  });
});

describe('broken containers', () => {
  const validGlb = () => triangleGltf().glb().bytes;

  it('loads the reference GLB', async () => {
    expect((await loadAsset([{ name: 'ok.glb', bytes: validGlb() }])).triangles).toBe(1);
  });

  it('refuses a wrong GLB magic with BAD_GLB', async () => {
    const bytes = validGlb();
    bytes.set(enc('glTX'), 0);
    const err = await failure(loadAsset([{ name: 'bad.glb', bytes }]));
    expect(err.code).toBe('BAD_GLB');
    expect(err.message).toContain('"glTF"');
  });

  it('refuses a truncated GLB with BAD_GLB', async () => {
    const bytes = validGlb();
    const err = await failure(loadAsset([{ name: 'cut.glb', bytes: bytes.slice(0, bytes.length - 10) }]));
    expect(err.code).toBe('BAD_GLB');
    expect(err.message).toContain('truncated');
  });

  it('refuses GLB version 1 and a BIN chunk before the JSON chunk', async () => {
    const v1 = validGlb();
    new DataView(v1.buffer).setUint32(4, 1, true);
    expect((await failure(loadAsset([{ name: 'v1.glb', bytes: v1 }]))).message).toContain('glTF 1.0');
    const swapped = validGlb();
    new DataView(swapped.buffer).setUint32(16, 0x004e4942, true);
    const err = await failure(loadAsset([{ name: 's.glb', bytes: swapped }]));
    expect(err.code).toBe('BAD_GLB');
    expect(err.message).toContain('first chunk must be JSON');
  });

  it('refuses invalid JSON with BAD_JSON and the position', async () => {
    const err = await failure(loadAsset([{ name: 'x.gltf', bytes: enc('{\n  "asset": {"version": "2.0"},\n  "meshes": [,]\n}') }]));
    expect(err.code).toBe('BAD_JSON');
    expect(err.message).toContain('line 3, column 14');
  });

  it('refuses random bytes with NOT_GLTF', async () => {
    const bytes = new Uint8Array(256).map((_, i) => (i * 97 + 13) % 251);
    expect((await failure(loadAsset([{ name: 'noise.bin', bytes }]))).code).toBe('NOT_GLTF');
    expect((await failure(loadAsset([{ name: 'noise.gltf', bytes }]))).code).toBe('NOT_GLTF');
  });

  it('refuses JSON that is not glTF with NOT_GLTF', async () => {
    const err = await failure(loadAsset([{ name: 'package.gltf', bytes: enc('{"name": "patina"}') }]));
    expect(err.code).toBe('NOT_GLTF');
  });

  it('refuses glTF 1.0', async () => {
    const err = await failure(loadAsset([{ name: 'old.gltf', bytes: enc('{"asset":{"version":"1.0"}}') }]));
    expect(err.code).toBe('INVALID');
    expect(err.message).toContain('glTF 2.0 only');
  });
});

describe('bounds and references', () => {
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

  it('refuses index values beyond the vertex count with OUT_OF_BOUNDS', async () => {
    const g = new RawGltf();
    const pos = g.positions([0, 0, 0, 1, 0, 0, 0, 1, 0]);
    g.mesh([{ attributes: { POSITION: pos }, indices: g.indices([0, 1, 5]) }], 'Tri');
    const err = await failure(loadAsset([g.sceneWith({ mesh: 0 }).file()]));
    expect(err.code).toBe('OUT_OF_BOUNDS');
    expect(err.message).toContain('indices of mesh "Tri" contain 5');
  });

  it('refuses a dangling accessor reference with INVALID naming it', async () => {
    const g = triangleGltf();
    g.json.meshes[0].primitives[0].attributes.NORMAL = 42;
    const err = await failure(loadAsset([g.file()]));
    expect(err.code).toBe('INVALID');
    expect(err.message).toContain('NORMAL of mesh 0 "Tri" refers to accessor 42');
  });

  it('wraps errors thrown inside gltf-transform as INVALID', async () => {
    const g = triangleGltf();
    g.json.cameras = [{ type: 'perspective' }]; // no "perspective" object: gltf-transform throws a TypeError
    const err = await failure(loadAsset([g.file()]));
    expect(err.code).toBe('INVALID');
    expect(err.message).toContain('could not be read');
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

  it('refuses a malformed data: URI', async () => {
    const file = triangleGltf().file();
    const json = JSON.parse(new TextDecoder().decode(file.bytes));
    json.buffers[0].uri = 'data:application/octet-stream;base64,#not base64#';
    const err = await failure(loadAsset([{ name: 'm.gltf', bytes: enc(JSON.stringify(json)) }]));
    expect(err.code).toBe('INVALID');
    expect(err.message).toContain('malformed data: URI');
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

describe('files and resources', () => {
  async function multiFileDocument() {
    const doc = new Document();
    const buffer = doc.createBuffer().setURI('data/model.bin');
    const pos = doc.createAccessor().setType('VEC3').setBuffer(buffer).setArray(new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]));
    const uv = doc.createAccessor().setType('VEC2').setBuffer(buffer).setArray(new Float32Array([0, 0, 1, 0, 0, 1]));
    const texture = doc.createTexture('base').setImage(PNG_1x1).setMimeType('image/png').setURI('tex/base%20color.png');
    const material = doc.createMaterial('Painted').setBaseColorTexture(texture);
    const prim = doc.createPrimitive().setAttribute('POSITION', pos).setAttribute('TEXCOORD_0', uv).setMaterial(material);
    doc.createScene().addChild(doc.createNode().setMesh(doc.createMesh('M').addPrimitive(prim)));
    const { json, resources } = await io().writeJSON(doc);
    return { json, resources };
  }

  it('loads a .gltf with a .bin in a subfolder and an image, from a dropped folder', async () => {
    const { json, resources } = await multiFileDocument();
    const files: InputFile[] = [
      { name: 'Model/scene.gltf', bytes: enc(JSON.stringify(json)) },
      { name: 'Model/data/model.bin', bytes: resources['data/model.bin'] },
      { name: 'Model/tex/base color.png', bytes: resources['tex/base%20color.png'] },
    ];
    const asset = await loadAsset(files);
    expect(asset.name).toBe('scene.gltf');
    expect(asset.images).toHaveLength(1);
    expect(asset.images[0].mimeType).toBe('image/png');
    expect(Array.from(asset.images[0].bytes)).toEqual(Array.from(PNG_1x1));
    expect(asset.materials[0].baseColorTexture?.image).toBe(0);
    expect(asset.primitives[0].material).toBe(0);
    expect(asset.primitives[0].uv0).not.toBeNull();
  });

  it('falls back to matching file names when the folder structure was lost', async () => {
    const { json, resources } = await multiFileDocument();
    const asset = await loadAsset([
      { name: 'model.bin', bytes: resources['data/model.bin'] },
      { name: 'scene.gltf', bytes: enc(JSON.stringify(json)) },
      { name: 'base color.png', bytes: resources['tex/base%20color.png'] },
    ]);
    expect(asset.triangles).toBe(1);
  });

  it('refuses a missing external buffer with MISSING_RESOURCE naming it', async () => {
    const g = triangleGltf();
    const json = { ...g.json, buffers: [{ byteLength: g.bin().length, uri: 'missing.bin' }] };
    const err = await failure(loadAsset([{ name: 'scene.gltf', bytes: enc(JSON.stringify(json)) }]));
    expect(err.code).toBe('MISSING_RESOURCE');
    expect(err.message).toContain('"missing.bin"');
    expect(err.file).toBe('scene.gltf');
  });

  it('reads data: URI buffers (the RawGltf default) and GLB BIN chunks alike', async () => {
    const g = triangleGltf();
    const a = await loadAsset([g.file()]);
    const b = await loadAsset([g.glb()]);
    expect(Array.from(a.primitives[0].positions)).toEqual(Array.from(b.primitives[0].positions));
  });

  it('builds InputFiles from File objects, keeping folder paths', async () => {
    const file = new File([triangleGltf().glb().bytes as BlobPart], 'tri.glb');
    Object.defineProperty(file, 'webkitRelativePath', { value: 'Models/tri.glb' });
    const [input] = await filesFromFileList([file]);
    expect(input.name).toBe('Models/tri.glb');
    expect((await loadAsset([input])).triangles).toBe(1);
  });

  it('warns which file it shows when several models are dropped', async () => {
    const asset = await loadAsset([triangleGltf().file('a/deep.gltf'), triangleGltf().glb('top.glb')]);
    expect(asset.name).toBe('top.glb');
    expect(asset.warnings[0]).toContain('showing top.glb');
  });
});

describe('materials', () => {
  it('reads KHR_texture_transform, KHR_materials_emissive_strength and sampler settings', async () => {
    const doc = new Document();
    const buf = doc.createBuffer();
    const pos = doc.createAccessor().setType('VEC3').setBuffer(buf).setArray(new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]));
    const texture = doc.createTexture('t').setImage(PNG_1x1).setMimeType('image/png');
    const transform = doc.createExtension(KHRTextureTransform).createTransform().setOffset([0.5, 0.25]).setRotation(0.3).setScale([2, 3]).setTexCoord(1);
    const strength = doc.createExtension(KHRMaterialsEmissiveStrength).createEmissiveStrength().setEmissiveStrength(4);
    const material = doc
      .createMaterial('Glow')
      .setBaseColorTexture(texture)
      .setEmissiveTexture(texture)
      .setEmissiveFactor([1, 0.5, 0])
      .setAlphaMode('MASK')
      .setAlphaCutoff(0.3)
      .setDoubleSided(true)
      .setExtension('KHR_materials_emissive_strength', strength);
    material.getBaseColorTextureInfo()!.setExtension('KHR_texture_transform', transform);
    material.getEmissiveTextureInfo()!.setMagFilter(9728).setMinFilter(9728).setWrapS(33071).setWrapT(33648);
    const prim = doc.createPrimitive().setAttribute('POSITION', pos).setMaterial(material);
    doc.createScene().addChild(doc.createNode().setMesh(doc.createMesh().addPrimitive(prim)));
    const asset = await loadAsset([{ name: 'm.glb', bytes: await io().writeBinary(doc) }]);

    const m = asset.materials[0];
    expect(m.name).toBe('Glow');
    expect(m.emissiveStrength).toBe(4);
    expect(m.emissiveFactor).toEqual([1, 0.5, 0]);
    expect(m.alphaMode).toBe('MASK');
    expect(m.alphaCutoff).toBeCloseTo(0.3, 6);
    expect(m.doubleSided).toBe(true);
    expect(m.baseColorTexture!.texCoord).toBe(1); // from the transform's texCoord override
    expect(m.baseColorTexture!.transform!.offset).toEqual([0.5, 0.25]);
    expect(m.baseColorTexture!.transform!.rotation).toBeCloseTo(0.3, 6);
    expect(m.baseColorTexture!.transform!.scale).toEqual([2, 3]);
    expect(m.baseColorTexture!.sampler).toEqual({ magFilter: 9729, minFilter: 9987, wrapS: 10497, wrapT: 10497 });
    expect(m.emissiveTexture!.transform).toBeNull();
    expect(m.emissiveTexture!.sampler).toEqual({ magFilter: 9728, minFilter: 9728, wrapS: 33071, wrapT: 33648 });
    // One image for the one Texture, however many slots use it.
    expect(asset.images).toHaveLength(1);
    expect(m.emissiveTexture!.image).toBe(0);
    expect(asset.warnings.join(' ')).toContain('lack the UV set'); // TEXCOORD_1 is used but absent
  });

  it('maps KHR_materials_pbrSpecularGlossiness approximately, with a warning', async () => {
    const doc = cubeDocument();
    const sg = doc.createExtension(KHRMaterialsPBRSpecularGlossiness).createPBRSpecularGlossiness().setDiffuseFactor([0.2, 0.4, 0.6, 1]).setGlossinessFactor(0.25);
    const material = doc.createMaterial('Old').setExtension('KHR_materials_pbrSpecularGlossiness', sg);
    doc.getRoot().listMeshes()[0].listPrimitives()[0].setMaterial(material);
    const asset = await loadAsset([{ name: 'sg.glb', bytes: await io().writeBinary(doc) }]);
    const m = asset.materials[0];
    expectClose([m.baseColorFactor], [[0.2, 0.4, 0.6, 1]]);
    expect(m.metallicFactor).toBe(0);
    expect(m.roughnessFactor).toBeCloseTo(0.75, 6);
    expect(asset.warnings.join(' ')).toContain('specular-glossiness');
  });

  it('uses -1 for primitives without a material', async () => {
    const asset = await loadAsset([triangleGltf().file()]);
    expect(asset.primitives[0].material).toBe(-1);
    expect(asset.materials).toEqual([]);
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

describe('URL sources', () => {
  /** A fetch over an in-memory site that records what was requested. */
  function site(files: Record<string, Uint8Array | string>, opts: { chunk?: number } = {}) {
    const requested: string[] = [];
    const fetch = (async (input: RequestInfo | URL) => {
      const url = String(input);
      requested.push(url);
      const body = files[url];
      if (body === undefined) return new Response('not here', { status: 404, statusText: 'Not Found' });
      const bytes = typeof body === 'string' ? enc(body) : body;
      const size = opts.chunk ?? bytes.length;
      const stream = new ReadableStream<Uint8Array>({
        start(controller) {
          for (let i = 0; i < bytes.length; i += size) controller.enqueue(bytes.slice(i, i + size));
          controller.close();
        },
      });
      return new Response(stream, { headers: { 'content-length': String(bytes.length) } });
    }) as typeof globalThis.fetch;
    return { fetch, requested };
  }

  async function sceneFiles() {
    const doc = new Document();
    const buffer = doc.createBuffer().setURI('scene.bin');
    const pos = doc.createAccessor().setType('VEC3').setBuffer(buffer).setArray(new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]));
    const texture = doc.createTexture('t').setImage(PNG_1x1).setMimeType('image/png').setURI('../shared/tex.png');
    const prim = doc.createPrimitive().setAttribute('POSITION', pos).setMaterial(doc.createMaterial().setBaseColorTexture(texture));
    doc.createScene().addChild(doc.createNode().setMesh(doc.createMesh().addPrimitive(prim)));
    return io().writeJSON(doc);
  }

  it('fetches a .gltf and its resources relative to it, reporting progress', async () => {
    const { json, resources } = await sceneFiles();
    const { fetch, requested } = site(
      {
        'https://example.test/models/box/scene.gltf': JSON.stringify(json),
        'https://example.test/models/box/scene.bin': resources['scene.bin'],
        'https://example.test/models/shared/tex.png': resources['../shared/tex.png'],
      },
      { chunk: 16 },
    );
    const steps: [number, string][] = [];
    const asset = await loadAsset('https://example.test/models/box/scene.gltf', { fetch, onProgress: (f, l) => steps.push([f, l]) });
    expect(asset.name).toBe('scene.gltf');
    expect(asset.images).toHaveLength(1);
    expect(requested.sort()).toEqual([
      'https://example.test/models/box/scene.bin',
      'https://example.test/models/box/scene.gltf',
      'https://example.test/models/shared/tex.png',
    ]);
    const fractions = steps.map(([f]) => f);
    expect(fractions.every((f, i) => f >= 0 && f <= 1 && (i === 0 || f >= fractions[i - 1]))).toBe(true);
    expect(fractions.some((f) => f > 0 && f < 0.5)).toBe(true); // streamed download progress
    expect(steps.at(-1)).toEqual([1, 'Done']);
  });

  it('resolves a relative URL against baseUrl', async () => {
    const { fetch, requested } = site({ 'https://host.test/app/models/tri.glb': triangleGltf().glb().bytes });
    const asset = await loadAsset('models/tri.glb', { fetch, baseUrl: 'https://host.test/app/index.html' });
    expect(asset.name).toBe('tri.glb');
    expect(requested).toEqual(['https://host.test/app/models/tri.glb']);
  });

  it('reports HTTP errors with FETCH', async () => {
    const { fetch } = site({});
    const err = await failure(loadAsset('https://example.test/nope.glb', { fetch }));
    expect(err.code).toBe('FETCH');
    expect(err.message).toContain('HTTP 404 Not Found');
  });

  it('reports a missing resource of a URL model with MISSING_RESOURCE', async () => {
    const { json } = await sceneFiles();
    const { fetch } = site({ 'https://example.test/m/scene.gltf': JSON.stringify(json) });
    const err = await failure(loadAsset('https://example.test/m/scene.gltf', { fetch }));
    expect(err.code).toBe('MISSING_RESOURCE');
    expect(err.message).toMatch(/scene\.bin|tex\.png/);
    expect(err.message).toContain('HTTP 404');
  });

  it('reports network failures with FETCH', async () => {
    const fetch = (async () => {
      throw new TypeError('Failed to fetch');
    }) as unknown as typeof globalThis.fetch;
    const err = await failure(loadAsset('https://example.test/a.glb', { fetch }));
    expect(err.code).toBe('FETCH');
    expect(err.message).toContain('Failed to fetch');
  });

  it('refuses non-http(s) URLs without fetching', async () => {
    const { fetch, requested } = site({});
    for (const url of ['javascript:alert(1)', 'data:model/gltf+json,{}', 'file:///etc/passwd', 'blob:https://x/y']) {
      const err = await failure(loadAsset(url, { fetch }));
      expect(err.code).toBe('FETCH');
      expect(err.message).toContain('only http(s) and relative URLs');
    }
    expect(requested).toEqual([]);
  });

  it('refuses a download over LIMITS.maxFileBytes from its Content-Length', async () => {
    const fetch = (async () => new Response('x', { headers: { 'content-length': String(600 * 1024 * 1024) } })) as unknown as typeof globalThis.fetch;
    const err = await failure(loadAsset('https://example.test/big.glb', { fetch }));
    expect(err.code).toBe('TOO_LARGE');
    expect(err.message).toContain('512.0 MB');
  });

  it('recognises an HTML error page served instead of a model', async () => {
    const { fetch } = site({ 'https://example.test/m.glb': '<!DOCTYPE html><html><body>Not found</body></html>' });
    const err = await failure(loadAsset('https://example.test/m.glb', { fetch }));
    expect(err.code).toBe('BAD_GLB');
    expect(err.message).toContain('HTML page');
  });
});
