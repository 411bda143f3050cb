// Shared helpers of the glTF loader tests: every input is built in code, either with
// gltf-transform (valid files) or as raw JSON + bytes (the broken and unusual ones
// gltf-transform would never write).

import { Document, NodeIO } from '@gltf-transform/core';
import { ALL_EXTENSIONS } from '@gltf-transform/extensions';
import { expect } from 'vitest';
import { ModelError } from '../../../src/gltf/asset';
import type { Asset, PrimitiveDesc } from '../../../src/gltf/asset';
import { loadModel } from '../../../src/gltf/load';
import type { InputFile } from '../../../src/gltf/load';

export const PNG_1x1 = Uint8Array.from(
  atob('iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAADUlEQVR42mNk+M9QDwADhgGAWjR9awAAAABJRU5ErkJggg=='),
  (c) => c.charCodeAt(0),
);

/** loadModel's asset alone, for the tests that do not look at its files. */
export const loadAsset = async (...args: Parameters<typeof loadModel>): Promise<Asset> => (await loadModel(...args)).asset;
export const enc = (s: string) => new TextEncoder().encode(s);

/** Expects the promise to reject with a ModelError and returns it. */
export async function failure(p: Promise<unknown>): Promise<ModelError> {
  try {
    await p;
  } catch (e) {
    expect(e).toBeInstanceOf(ModelError);
    return e as ModelError;
  }
  throw new Error('expected the load to fail');
}

/** Positions back in model units: p · r + c. */
export function worldPositions(asset: Asset, prim: PrimitiveDesc): number[][] {
  const { center, radius } = asset.bounds;
  const out: number[][] = [];
  for (let i = 0; i < prim.positions.length; i += 3) {
    out.push([0, 1, 2].map((k) => prim.positions[i + k] * radius + center[k]));
  }
  return out;
}

export function triples(a: ArrayLike<number>, n = 3): number[][] {
  const out: number[][] = [];
  for (let i = 0; i < a.length; i += n) out.push(Array.from({ length: n }, (_, k) => a[i + k]));
  return out;
}

export function expectClose(actual: number[][], expected: number[][], digits = 5): void {
  expect(actual.length).toBe(expected.length);
  actual.forEach((row, i) => row.forEach((v, k) => expect(v).toBeCloseTo(expected[i][k], digits)));
}

/**
 * Raw glTF JSON with one embedded (data: URI) buffer. Lets tests write exactly the
 * bytes and JSON they need, including things no exporter would produce.
 */
export class RawGltf {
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
export function makeGlb(json: unknown, bin?: Uint8Array): Uint8Array {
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
export function triangleGltf(name = 'Tri'): RawGltf {
  const g = new RawGltf();
  const pos = g.positions([0, 0, 0, 1, 0, 0, 0, 1, 0]);
  g.mesh([{ attributes: { POSITION: pos }, indices: g.indices([0, 1, 2]) }], name);
  return g.sceneWith({ mesh: 0 });
}

/** Unit cube, 8 shared corners, outward counter-clockwise faces. */
export const CUBE_POSITIONS = [0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1];
export const CUBE_INDICES = [0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4, 2, 3, 7, 2, 7, 6, 1, 2, 6, 1, 6, 5, 0, 4, 7, 0, 7, 3];

export function cubeDocument(indices: Uint16Array | Uint32Array = new Uint16Array(CUBE_INDICES)): Document {
  const doc = new Document();
  const buffer = doc.createBuffer();
  const pos = doc.createAccessor().setType('VEC3').setBuffer(buffer).setArray(new Float32Array(CUBE_POSITIONS));
  const idx = doc.createAccessor().setType('SCALAR').setBuffer(buffer).setArray(indices);
  const mesh = doc.createMesh('Cube').addPrimitive(doc.createPrimitive().setAttribute('POSITION', pos).setIndices(idx));
  doc.createScene().addChild(doc.createNode('cube').setMesh(mesh));
  return doc;
}

/** Writes test files with every extension gltf-transform knows (the loader reads fewer). */
export const io = () => new NodeIO().registerExtensions(ALL_EXTENSIONS);

/** A fetch over an in-memory site that records what was requested. */
export function site(files: Record<string, Uint8Array | string>, opts: { chunk?: number } = {}) {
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

/** A .gltf with scene.bin beside it and a texture in ../shared/, as writeJSON gives it. */
export async function sceneFiles() {
  const doc = new Document();
  const buffer = doc.createBuffer().setURI('scene.bin');
  const pos = doc.createAccessor().setType('VEC3').setBuffer(buffer).setArray(new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]));
  const texture = doc.createTexture('t').setImage(PNG_1x1).setMimeType('image/png').setURI('../shared/tex.png');
  const prim = doc.createPrimitive().setAttribute('POSITION', pos).setMaterial(doc.createMaterial().setBaseColorTexture(texture));
  doc.createScene().addChild(doc.createNode().setMesh(doc.createMesh().addPrimitive(prim)));
  return io().writeJSON(doc);
}
