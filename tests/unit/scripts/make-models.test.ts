// Checks the generated demo models (scripts/make-models.mjs): glTF validity, manifest, materials,
// attributes, triangle counts, orientation (winding vs normals, positive volume of closed meshes)
// and that public/models is up to date with the generator.
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { NodeIO, type Document } from '@gltf-transform/core';
import { PNG } from 'pngjs';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..', '..', '..');
const script = join(root, 'scripts', 'make-models.mjs');
const publicDir = join(root, 'public', 'models');

interface IndexEntry { id: string; label: string; url: string; triangles: number }
interface ValidatorMessage { code: string; message: string; severity: number; pointer?: string }
interface ValidatorReport {
  issues: { numErrors: number; numWarnings: number; numInfos: number; numHints: number; messages: ValidatorMessage[] };
}
interface GltfValidator {
  validateBytes(data: Uint8Array, options?: Record<string, unknown>): Promise<ValidatorReport>;
}
interface TextureInfo { index: number; texCoord?: number }
interface GltfJson {
  accessors: { componentType: number; count: number; type: string; min?: number[]; max?: number[] }[];
  meshes: { primitives: { attributes: Record<string, number>; indices?: number; material?: number; mode?: number }[] }[];
  materials: {
    name?: string;
    pbrMetallicRoughness?: {
      baseColorFactor?: number[]; metallicFactor?: number; roughnessFactor?: number;
      baseColorTexture?: TextureInfo; metallicRoughnessTexture?: TextureInfo;
    };
    normalTexture?: TextureInfo; occlusionTexture?: TextureInfo;
  }[];
  textures?: { source: number }[];
  images?: { bufferView: number; mimeType: string }[];
  bufferViews: { byteOffset?: number; byteLength: number }[];
  nodes: { name?: string; mesh?: number; translation?: number[]; children?: number[] }[];
}

const EXPECTED_IDS = ['teapot', 'vase', 'staircase', 'robot', 'earring', 'sphere', 'grid', 'rounded-cube', 'bowl', 'sphere-grid'];
/** Models whose surface is not closed: no signed-volume check (the teapot has open lid/spout gaps). */
const OPEN = new Set(['teapot', 'grid']);
const METALLIC = new Set(['teapot', 'earring']);
/** Material count where a model has more than one: the robot's paint and steel, one per sphere. */
const MATERIALS: Record<string, number> = { robot: 2, 'sphere-grid': 49 };

/** gltf-validator ships no type declarations: load it through a non-literal specifier. */
async function loadValidator(): Promise<GltfValidator> {
  const name = 'gltf-validator';
  const mod = (await import(name)) as { default?: GltfValidator } & GltfValidator;
  return mod.default ?? mod;
}

/** The JSON chunk of a GLB. */
function glbJson(buf: Uint8Array): GltfJson {
  const view = new DataView(buf.buffer, buf.byteOffset, buf.byteLength);
  expect(view.getUint32(0, true)).toBe(0x46546c67); // 'glTF'
  const len = view.getUint32(12, true);
  expect(view.getUint32(16, true)).toBe(0x4e4f534a); // 'JSON'
  return JSON.parse(new TextDecoder().decode(buf.subarray(20, 20 + len))) as GltfJson;
}

interface GeometryStats { triangles: number; agreeing: number; volume: number; badNormals: number }

/** Walks the default scene in world space: triangle count, winding/normal agreement, signed volume. */
function geometryStats(doc: Document): GeometryStats {
  const stats: GeometryStats = { triangles: 0, agreeing: 0, volume: 0, badNormals: 0 };
  const scene = doc.getRoot().getDefaultScene() ?? doc.getRoot().listScenes()[0];
  scene.traverse((node) => {
    const mesh = node.getMesh();
    if (!mesh) return;
    const m = node.getWorldMatrix();
    const tp = (p: number[]) => [0, 1, 2].map((r) => m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * p[2] + m[12 + r]);
    // Normal matrix = cofactor matrix of the upper 3×3 (inverse transpose up to a positive scale).
    const a = [[m[0], m[4], m[8]], [m[1], m[5], m[9]], [m[2], m[6], m[10]]];
    const cof = [0, 1, 2].map((r) => [0, 1, 2].map((c) => {
      const r1 = (r + 1) % 3, r2 = (r + 2) % 3, c1 = (c + 1) % 3, c2 = (c + 2) % 3;
      return a[r1][c1] * a[r2][c2] - a[r1][c2] * a[r2][c1];
    }));
    const tn = (n: number[]) => [0, 1, 2].map((r) => cof[r][0] * n[0] + cof[r][1] * n[1] + cof[r][2] * n[2]);
    for (const prim of mesh.listPrimitives()) {
      const pos = prim.getAttribute('POSITION')!.getArray()!;
      const nrm = prim.getAttribute('NORMAL')!.getArray()!;
      const idx = prim.getIndices()!.getArray()!;
      for (let i = 0; i < nrm.length; i += 3) {
        if (Math.abs(Math.hypot(nrm[i], nrm[i + 1], nrm[i + 2]) - 1) > 1e-3) stats.badNormals++;
      }
      const P = (i: number) => tp([pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]]);
      const N = (i: number) => tn([nrm[3 * i], nrm[3 * i + 1], nrm[3 * i + 2]]);
      for (let t = 0; t < idx.length; t += 3) {
        const [i, j, k] = [idx[t], idx[t + 1], idx[t + 2]];
        const p0 = P(i), p1 = P(j), p2 = P(k);
        const e1 = [p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]];
        const e2 = [p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2]];
        const face = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]];
        const n0 = N(i), n1 = N(j), n2 = N(k);
        const vn = [n0[0] + n1[0] + n2[0], n0[1] + n1[1] + n2[1], n0[2] + n1[2] + n2[2]];
        if (face[0] * vn[0] + face[1] * vn[1] + face[2] * vn[2] > 0) stats.agreeing++;
        // Signed volume of the tetrahedron (origin, p0, p1, p2).
        stats.volume += (p0[0] * (p1[1] * p2[2] - p1[2] * p2[1])
          - p0[1] * (p1[0] * p2[2] - p1[2] * p2[0])
          + p0[2] * (p1[0] * p2[1] - p1[1] * p2[0])) / 6;
        stats.triangles++;
      }
    }
  });
  return stats;
}

type Prim = ReturnType<ReturnType<Document['getRoot']>['listMeshes']>[number]['listPrimitives'] extends () => (infer P)[] ? P : never;

/** Fraction of triangles whose three vertex normals are not all equal (smooth-shaded). */
function smoothTriangleFraction(prim: Prim): number {
  const n = prim.getAttribute('NORMAL')!.getArray()!, idx = prim.getIndices()!.getArray()!;
  let smooth = 0;
  for (let t = 0; t < idx.length; t += 3) {
    const [a, b, c] = [idx[t], idx[t + 1], idx[t + 2]];
    const same = (i: number, j: number) => Math.abs(n[3 * i] * n[3 * j] + n[3 * i + 1] * n[3 * j + 1] + n[3 * i + 2] * n[3 * j + 2] - 1) < 1e-6;
    if (!same(a, b) || !same(a, c)) smooth++;
  }
  return smooth / (idx.length / 3);
}

const posKey = (p: ArrayLike<number>, i: number) => `${Math.round(p[3 * i] * 1e5)},${Math.round(p[3 * i + 1] * 1e5)},${Math.round(p[3 * i + 2] * 1e5)}`;

/** Edges (by position, so UV seams count as joined) used by other than exactly two triangles: cracks or holes. */
function openEdges(prim: Prim): number {
  const p = prim.getAttribute('POSITION')!.getArray()!, idx = prim.getIndices()!.getArray()!;
  const count = new Map<string, number>();
  for (let t = 0; t < idx.length; t += 3) {
    for (let e = 0; e < 3; e++) {
      const a = posKey(p, idx[t + e]), b = posKey(p, idx[t + ((e + 1) % 3)]);
      if (a === b) continue;
      const k = a < b ? `${a}|${b}` : `${b}|${a}`;
      count.set(k, (count.get(k) ?? 0) + 1);
    }
  }
  let open = 0;
  for (const c of count.values()) if (c !== 2) open++;
  return open;
}

/** Positions where coincident vertices carry different normals (hard edges). */
function creases(prim: Prim): number {
  const p = prim.getAttribute('POSITION')!.getArray()!, n = prim.getAttribute('NORMAL')!.getArray()!;
  const first = new Map<string, number>();
  let hard = 0;
  for (let i = 0; i < p.length / 3; i++) {
    const k = posKey(p, i);
    const j = first.get(k);
    if (j === undefined) { first.set(k, i); continue; }
    if (n[3 * i] * n[3 * j] + n[3 * i + 1] * n[3 * j + 1] + n[3 * i + 2] * n[3 * j + 2] < 0.999) hard++;
  }
  return hard;
}

let outDir = '';
let index: IndexEntry[] = [];
let validator: GltfValidator;

beforeAll(async () => {
  outDir = mkdtempSync(join(tmpdir(), 'patina-models-'));
  execFileSync(process.execPath, [script, '--out', outDir], { cwd: root, stdio: 'pipe' });
  index = JSON.parse(readFileSync(join(outDir, 'index.json'), 'utf8')) as IndexEntry[];
  validator = await loadValidator();
});

afterAll(() => {
  if (outDir) rmSync(outDir, { recursive: true, force: true });
});

describe('make-models', () => {
  it('writes index.json with the models in order', () => {
    expect(index.map((e) => e.id)).toEqual(EXPECTED_IDS);
    expect(index[0].label).toBe('Utah teapot');
    for (const e of index) {
      expect(e.url).toBe(`models/${e.id}.glb`);
      expect(typeof e.label).toBe('string');
      expect(e.label.length).toBeGreaterThan(0);
      expect(Number.isInteger(e.triangles)).toBe(true);
      expect(Object.keys(e).sort()).toEqual(['id', 'label', 'triangles', 'url']);
    }
  });

  it('is deterministic and public/models is up to date (run `npm run models` if this fails)', () => {
    const again = mkdtempSync(join(tmpdir(), 'patina-models-'));
    try {
      execFileSync(process.execPath, [script, '--out', again], { cwd: root, stdio: 'pipe' });
      for (const name of [...EXPECTED_IDS.map((id) => `${id}.glb`), 'index.json']) {
        const fresh = readFileSync(join(outDir, name));
        expect(readFileSync(join(again, name)).equals(fresh), `${name} differs between two runs`).toBe(true);
        const committed = join(publicDir, name);
        expect(existsSync(committed), `public/models/${name} is missing`).toBe(true);
        expect(readFileSync(committed).equals(fresh), `public/models/${name} is stale`).toBe(true);
      }
    } finally {
      rmSync(again, { recursive: true, force: true });
    }
  });

  describe.each(EXPECTED_IDS)('%s', (id) => {
    const bytes = () => new Uint8Array(readFileSync(join(outDir, `${id}.glb`)));

    it('passes the Khronos glTF validator with no errors or warnings', async () => {
      const report = await validator.validateBytes(bytes(), { uri: `${id}.glb`, writeTimestamp: false, maxIssues: 0 });
      const serious = report.issues.messages.filter((m) => m.severity <= 1);
      const text = serious.map((m) => `${m.severity === 0 ? 'error' : 'warning'} ${m.code} at ${m.pointer}: ${m.message}`).join('\n');
      if (serious.length) console.error(`${id}.glb validation issues:\n${text}`);
      expect(report.issues.numErrors, text).toBe(0);
      expect(report.issues.numWarnings, text).toBe(0);
    });

    it('has its metallic-roughness materials and the required attributes', () => {
      const json = glbJson(bytes());
      expect(json.materials).toHaveLength(MATERIALS[id] ?? 1);
      if (!MATERIALS[id]) {
        const pbr = json.materials[0].pbrMetallicRoughness ?? {};
        const metallic = pbr.metallicFactor ?? 1, roughness = pbr.roughnessFactor ?? 1;
        const base = pbr.baseColorFactor ?? [1, 1, 1, 1];
        if (METALLIC.has(id)) {
          expect(metallic).toBe(1);
          expect(roughness).toBeCloseTo(0.35, 6);
          expect(base.slice(0, 3)).toEqual([0.9, 0.9, 0.9]);
        } else {
          expect(metallic).toBe(0);
          expect(roughness).toBeGreaterThan(0);
        }
      }
      for (const mesh of json.meshes) {
        for (const prim of mesh.primitives) {
          expect(prim.mode ?? 4).toBe(4);
          expect(prim.material).toBeGreaterThanOrEqual(0);
          expect(prim.material).toBeLessThan(json.materials.length);
          for (const attr of ['POSITION', 'NORMAL', 'TEXCOORD_0']) expect(prim.attributes[attr], attr).toBeTypeOf('number');
          const position = json.accessors[prim.attributes.POSITION];
          expect(position.min).toHaveLength(3);
          expect(position.max).toHaveLength(3);
          expect(prim.indices).toBeTypeOf('number');
          const indices = json.accessors[prim.indices!];
          // u16 while every index fits below the primitive-restart value, u32 beyond that.
          expect(indices.componentType).toBe(position.count <= 65535 ? 5123 : 5125);
        }
      }
    });

    it('has the triangle count from index.json, consistent winding and outward normals', async () => {
      const doc = await new NodeIO().readBinary(bytes());
      const stats = geometryStats(doc);
      const entry = index.find((e) => e.id === id)!;
      expect(stats.triangles).toBeGreaterThan(0);
      expect(stats.triangles).toBe(entry.triangles);
      expect(stats.badNormals).toBe(0);
      expect(stats.agreeing / stats.triangles, `winding agrees with normals for ${stats.agreeing}/${stats.triangles}`)
        .toBeGreaterThanOrEqual(0.99);
      if (!OPEN.has(id)) expect(stats.volume, 'signed volume of a closed mesh').toBeGreaterThan(0);
    });
  });

  it('orients the open meshes outwards too', async () => {
    // Teapot: not closed (lid gap, spout tip), so instead of the volume check most vertex normals
    // must point away from the middle of the pot (about 79 % do; an inside-out pot gives about 21 %).
    const teapot = (await new NodeIO().readBinary(new Uint8Array(readFileSync(join(outDir, 'teapot.glb'))))).getRoot();
    const prim = teapot.listMeshes()[0].listPrimitives()[0];
    const pos = prim.getAttribute('POSITION')!, nrm = prim.getAttribute('NORMAL')!.getArray()!;
    const p = pos.getArray()!, midY = (pos.getMin([])[1] + pos.getMax([])[1]) / 2;
    let outward = 0;
    for (let i = 0; i < pos.getCount(); i++) {
      if (p[3 * i] * nrm[3 * i] + (p[3 * i + 1] - midY) * nrm[3 * i + 1] + p[3 * i + 2] * nrm[3 * i + 2] > 0) outward++;
    }
    expect(outward / pos.getCount()).toBeGreaterThan(0.7);
    // Teapot is Y-up: the lid knob is the highest point, above the body's axis.
    expect(pos.getMax([])[1]).toBeGreaterThan(0.9);
    // Grid: faces up.
    const grid = (await new NodeIO().readBinary(new Uint8Array(readFileSync(join(outDir, 'grid.glb'))))).getRoot();
    const g = grid.listMeshes()[0].listPrimitives()[0];
    const gn = g.getAttribute('NORMAL')!.getArray()!;
    for (let i = 0; i < gn.length; i += 3) expect(gn[i + 1]).toBe(1);
    expect(g.getAttribute('POSITION')!.getMin([])).toEqual([-0.5, 0, -0.5]);
    expect(g.getAttribute('POSITION')!.getMax([])).toEqual([0.5, 0, 0.5]);
  });

  const readDoc = async (id: string) => new NodeIO().readBinary(new Uint8Array(readFileSync(join(outDir, `${id}.glb`))));
  const primOf = (doc: Document, mesh: string) => doc.getRoot().listMeshes().find((m) => m.getName() === mesh)!.listPrimitives()[0];

  it('builds the staircase from ≥ 20k triangles: flat grating treads, smooth closed bolts, instanced parts', async () => {
    const entry = index.find((e) => e.id === 'staircase')!;
    expect(entry.triangles).toBeGreaterThanOrEqual(20000);
    const doc = await readDoc('staircase');
    const meshes = doc.getRoot().listMeshes().map((m) => m.getName()).sort();
    expect(meshes).toEqual(['bolt', 'frame', 'post', 'tread']);
    const uses = (name: string) => doc.getRoot().listNodes().filter((n) => n.getMesh()?.getName() === name).length;
    expect(uses('tread')).toBe(12);
    expect(uses('bolt')).toBeGreaterThanOrEqual(48);
    expect(uses('post')).toBeGreaterThanOrEqual(8);
    // Treads: hard edges everywhere (every triangle flat-shaded), and a grating: many thin bars.
    const tread = primOf(doc, 'tread');
    expect(smoothTriangleFraction(tread)).toBe(0);
    expect(tread.getIndices()!.getCount() / 3).toBeGreaterThan(600);
    // Bolts: the dome head is smooth-shaded and the whole bolt is closed without cracks.
    const boltPrim = primOf(doc, 'bolt');
    expect(smoothTriangleFraction(boltPrim)).toBeGreaterThan(0.5);
    expect(openEdges(boltPrim)).toBe(0);
    // Rails and posts: round tubes, smooth along their length.
    expect(smoothTriangleFraction(primOf(doc, 'post'))).toBeGreaterThan(0.3); // the base plate is flat
    expect(smoothTriangleFraction(primOf(doc, 'frame'))).toBeGreaterThan(0.5);
  });

  it('gives the robot painted panels with four PNG textures and bare-steel joints', () => {
    const json = glbJson(new Uint8Array(readFileSync(join(outDir, 'robot.glb'))));
    const paint = json.materials.find((m) => m.name === 'robot_paint')!;
    const steel = json.materials.find((m) => m.name === 'robot_steel')!;
    const slots = [paint.pbrMetallicRoughness?.baseColorTexture, paint.pbrMetallicRoughness?.metallicRoughnessTexture,
      paint.occlusionTexture, paint.normalTexture];
    for (const slot of slots) expect(slot, 'texture slot').toBeDefined();
    const images = slots.map((t) => json.textures![t!.index].source);
    expect(new Set(images).size).toBe(4);
    const buf = new Uint8Array(readFileSync(join(outDir, 'robot.glb')));
    const binStart = 20 + new DataView(buf.buffer, buf.byteOffset).getUint32(12, true) + 8;
    for (const i of images) {
      const img = json.images![i];
      expect(img.mimeType).toBe('image/png');
      const view = json.bufferViews[img.bufferView];
      const png = PNG.sync.read(Buffer.from(buf.subarray(binStart + (view.byteOffset ?? 0), binStart + (view.byteOffset ?? 0) + view.byteLength)));
      expect([png.width, png.height]).toEqual([256, 256]);
    }
    expect(steel.pbrMetallicRoughness?.metallicFactor ?? 1).toBe(1);
    expect(steel.pbrMetallicRoughness?.baseColorTexture).toBeUndefined();
    // Both materials are used.
    const used = new Set(json.meshes.flatMap((m) => m.primitives.map((p) => p.material)));
    expect(used.size).toBe(2);
  });

  it('lays out the sphere grid as LearnOpenGL does: 49 materials in order, metallic up the rows, roughness down the columns', () => {
    const json = glbJson(new Uint8Array(readFileSync(join(outDir, 'sphere-grid.glb'))));
    expect(json.materials).toHaveLength(49);
    json.materials.forEach((m, i) => {
      const r = Math.floor(i / 7), c = i % 7;
      expect(m.name).toBe(`sphere_r${r}_c${c}`);
      expect(m.pbrMetallicRoughness!.metallicFactor ?? 1).toBeCloseTo(r / 6, 6);
      expect(m.pbrMetallicRoughness!.roughnessFactor ?? 1).toBeCloseTo(Math.max(0.05, 1 - c / 6), 6);
    });
    const spheres = json.nodes.filter((n) => n.mesh !== undefined);
    expect(spheres).toHaveLength(49);
    spheres.forEach((n) => {
      const i = json.meshes[n.mesh!].primitives[0].material!;
      expect(n.translation ?? [0, 0, 0]).toEqual([((i % 7) - 3) * 2.5, (Math.floor(i / 7) - 3) * 2.5, 0]);
    });
    // One sphere's geometry, stored once.
    expect(new Set(json.meshes.map((m) => m.primitives[0].attributes.POSITION)).size).toBe(1);
  });

  it.each(['rounded-cube', 'bowl'])('builds %s welded and smooth: closed, no creases, UVs in 0..1', async (id) => {
    const prim = (await readDoc(id)).getRoot().listMeshes()[0].listPrimitives()[0];
    expect(openEdges(prim)).toBe(0);
    expect(creases(prim)).toBe(0);
    const uv = prim.getAttribute('TEXCOORD_0')!;
    expect(Math.min(...uv.getMin([]))).toBeGreaterThanOrEqual(0);
    expect(Math.max(...uv.getMax([]))).toBeLessThanOrEqual(1);
    if (id === 'rounded-cube') {
      expect(prim.getAttribute('POSITION')!.getMin([])).toEqual([-0.5, -0.5, -0.5].map((x) => expect.closeTo(x, 6)));
      expect(smoothTriangleFraction(prim)).toBeGreaterThan(0.3); // the fillets
    }
  });

  it('keeps the teapot within its triangle budget', () => {
    const teapot = index.find((e) => e.id === 'teapot')!;
    expect(teapot.triangles).toBeGreaterThan(5000);
    expect(teapot.triangles).toBeLessThanOrEqual(40000);
    expect(index.find((e) => e.id === 'sphere')!.triangles).toBe(64 * 32 * 2 - 2 * 64);
    expect(index.find((e) => e.id === 'grid')!.triangles).toBe(128 * 128 * 2);
  });
});
