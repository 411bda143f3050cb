// glTF files built in code for the browser tests: a good multi-file .gltf and one broken file
// per class of failure the app must explain.

import { Document, NodeIO } from '@gltf-transform/core';
import { PNG } from 'pngjs';
import type { Page } from '@playwright/test';

export interface FixtureFile {
  name: string;
  bytes: Buffer;
}

/** 8 × 8 checker cells of 8 × 8 texels each (sharp enough to survive linear filtering). */
function checkerPng(cells = 8, cell = 8): Buffer {
  const size = cells * cell;
  const png = new PNG({ width: size, height: size });
  for (let y = 0; y < size; y++)
    for (let x = 0; x < size; x++) {
      const i = (y * size + x) * 4;
      const on = (Math.floor(x / cell) + Math.floor(y / cell)) % 2 === 0;
      png.data.set(on ? [230, 120, 40, 255] : [40, 120, 230, 255], i);
    }
  return PNG.sync.write(png);
}

/** A textured quad facing +Z, with indices, normals and UVs. */
export function quadDocument(withTexture = true): Document {
  const doc = new Document();
  const buffer = doc.createBuffer('data').setURI('quad.bin');
  const pos = doc.createAccessor().setType('VEC3').setBuffer(buffer).setArray(new Float32Array([-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0]));
  const nor = doc.createAccessor().setType('VEC3').setBuffer(buffer).setArray(new Float32Array([0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1]));
  const uv = doc.createAccessor().setType('VEC2').setBuffer(buffer).setArray(new Float32Array([0, 1, 1, 1, 1, 0, 0, 0]));
  const idx = doc.createAccessor().setType('SCALAR').setBuffer(buffer).setArray(new Uint16Array([0, 1, 2, 0, 2, 3]));
  const material = doc.createMaterial('checker').setMetallicFactor(0).setRoughnessFactor(0.6);
  if (withTexture) {
    const tex = doc.createTexture('checker').setImage(new Uint8Array(checkerPng())).setMimeType('image/png').setURI('textures/checker.png');
    material.setBaseColorTexture(tex);
  }
  const prim = doc.createPrimitive().setAttribute('POSITION', pos).setAttribute('NORMAL', nor).setAttribute('TEXCOORD_0', uv).setIndices(idx).setMaterial(material);
  const mesh = doc.createMesh('quad').addPrimitive(prim);
  const node = doc.createNode('quad').setMesh(mesh);
  doc.createScene('scene').addChild(node);
  return doc;
}

export async function multiFileGltf(name = 'quad'): Promise<FixtureFile[]> {
  const io = new NodeIO();
  const { json, resources } = await io.writeJSON(quadDocument());
  return [
    { name: `${name}.gltf`, bytes: Buffer.from(JSON.stringify(json)) },
    ...Object.entries(resources).map(([uri, data]) => ({ name: uri, bytes: Buffer.from(data) })),
  ];
}

export async function glb(doc: Document = quadDocument(false)): Promise<Buffer> {
  return Buffer.from(await new NodeIO().writeBinary(doc));
}

/** A .gltf whose JSON is patched after writing, with its buffer embedded as a data: URI. */
async function patchedGltf(patch: (json: any) => void): Promise<Buffer> {
  const { json, resources } = await new NodeIO().writeJSON(quadDocument(false));
  for (const b of json.buffers ?? []) {
    const data = b.uri ? resources[b.uri] : undefined;
    if (data) b.uri = `data:application/octet-stream;base64,${Buffer.from(data).toString('base64')}`;
  }
  patch(json);
  return Buffer.from(JSON.stringify(json));
}

/** One broken file per failure class, with a pattern its error message must match. */
export async function badFiles(): Promise<{ label: string; files: FixtureFile[]; message: RegExp }[]> {
  const good = await glb();
  const wrongMagic = Buffer.from(good);
  wrongMagic.write('glTX', 0, 'ascii');
  const huge = Buffer.from(good);
  huge.writeUInt32LE(0xfff00000, 8); // declares a ~4 GiB file
  return [
    { label: 'not glTF', files: [{ name: 'notes.glb', bytes: Buffer.from('hello, this is not a model at all') }], message: /notes\.glb.*(not a glTF|glTF)/i },
    { label: 'wrong GLB magic', files: [{ name: 'magic.glb', bytes: wrongMagic }], message: /magic\.glb.*(magic|glTF)/i },
    { label: 'truncated GLB', files: [{ name: 'cut.glb', bytes: good.subarray(0, Math.floor(good.length / 2)) }], message: /cut\.glb.*(truncated|length|short)/i },
    { label: 'invalid JSON', files: [{ name: 'broken.gltf', bytes: Buffer.from('{"asset": {"version": "2.0"}, "meshes": [') }], message: /broken\.gltf.*JSON/i },
    {
      label: 'accessor out of bounds',
      files: [{ name: 'oob.gltf', bytes: await patchedGltf((j) => (j.accessors[0].count = 100000)) }],
      message: /oob\.gltf.*accessor/i,
    },
    {
      label: 'missing referenced file',
      files: [{ name: 'lonely.gltf', bytes: (await multiFileGltf('lonely'))[0].bytes }],
      message: /quad\.bin/,
    },
    {
      label: 'unsupported required extension',
      files: [{ name: 'ext.gltf', bytes: await patchedGltf((j) => { j.extensionsUsed = ['EXT_made_up_thing']; j.extensionsRequired = ['EXT_made_up_thing']; }) }],
      message: /ext\.gltf.*EXT_made_up_thing/,
    },
    {
      label: 'nothing to draw',
      files: [{ name: 'empty.gltf', bytes: Buffer.from('{"asset":{"version":"2.0"},"scenes":[{"nodes":[]}]}') }],
      message: /empty\.gltf.*has no meshes/i,
    },
    { label: 'over the size limit', files: [{ name: 'huge.glb', bytes: huge }], message: /huge\.glb.*(limit|large|MiB|MB)/i },
  ];
}

/** Drops files on the page through a synthetic DataTransfer, as a user's drag and drop would. */
export async function dropFiles(page: Page, files: FixtureFile[]): Promise<void> {
  const payload = files.map((f) => ({ name: f.name, b64: f.bytes.toString('base64') }));
  await page.evaluate((items) => {
    const dt = new DataTransfer();
    for (const it of items) {
      const bin = atob(it.b64);
      const bytes = new Uint8Array(bin.length);
      for (let i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
      dt.items.add(new File([bytes], it.name.split('/').pop()!));
    }
    for (const type of ['dragenter', 'dragover', 'drop']) {
      document.body.dispatchEvent(new DragEvent(type, { dataTransfer: dt, bubbles: true, cancelable: true }));
    }
  }, payload);
}

/**
 * A unit cube with split per-face vertices and normals, `n` × `n` quads per face: n = 1 is the
 * Khronos Box's layout (24 vertices, 12 triangles), n = 16 the subdivided cube of the mask tests.
 */
export function cubeDocument(n = 1): Document {
  const doc = new Document();
  const buffer = doc.createBuffer('data');
  const positions: number[] = [];
  const normals: number[] = [];
  const indices: number[] = [];
  const faces: [number[], number[], number[]][] = [
    [[1, 0, 0], [0, 0, -1], [0, 1, 0]], [[-1, 0, 0], [0, 0, 1], [0, 1, 0]],
    [[0, 1, 0], [1, 0, 0], [0, 0, -1]], [[0, -1, 0], [1, 0, 0], [0, 0, 1]],
    [[0, 0, 1], [1, 0, 0], [0, 1, 0]], [[0, 0, -1], [-1, 0, 0], [0, 1, 0]],
  ];
  for (const [nrm, u, v] of faces) {
    const base = positions.length / 3;
    for (let j = 0; j <= n; j++)
      for (let i = 0; i <= n; i++) {
        const a = i / n - 0.5;
        const b = j / n - 0.5;
        for (let k = 0; k < 3; k++) positions.push(nrm[k] * 0.5 + a * u[k] + b * v[k]);
        normals.push(...nrm);
      }
    for (let j = 0; j < n; j++)
      for (let i = 0; i < n; i++) {
        const q = base + j * (n + 1) + i;
        indices.push(q, q + 1, q + n + 2, q, q + n + 2, q + n + 1);
      }
  }
  const pos = doc.createAccessor().setType('VEC3').setBuffer(buffer).setArray(new Float32Array(positions));
  const nor = doc.createAccessor().setType('VEC3').setBuffer(buffer).setArray(new Float32Array(normals));
  const idx = doc.createAccessor().setType('SCALAR').setBuffer(buffer).setArray(new Uint32Array(indices));
  const prim = doc.createPrimitive().setAttribute('POSITION', pos).setAttribute('NORMAL', nor).setIndices(idx);
  const node = doc.createNode('cube').setMesh(doc.createMesh('cube').addPrimitive(prim));
  doc.createScene('scene').addChild(node);
  return doc;
}
