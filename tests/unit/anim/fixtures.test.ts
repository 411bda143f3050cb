// The animation / skinning / morph / point-and-line fixtures of tests/e2e/anim-fixtures.ts: each
// written to GLB passes the Khronos glTF validator cleanly, and the facts the browser tests rely
// on (modes, weights, bind matrices, which vertices a target moves) hold in the written file.

import { NodeIO, type Document, type Primitive } from '@gltf-transform/core';
import { mat4 } from 'gl-matrix';
import { beforeAll, describe, expect, it } from 'vitest';
import {
  CUBE_FACE_VERTICES,
  MANY_TARGETS_QUADS,
  animatedBoxDocument,
  manyJointsDocument,
  manyTargetsDocument,
  morphCubeDocument,
  pointsLinesDocument,
  skinnedTubeDocument,
} from '../../e2e/anim-fixtures';

interface ValidatorIssue { code: string; message: string; severity: number; pointer?: string }
interface GltfValidator {
  validateBytes(data: Uint8Array, options?: { uri?: string; writeTimestamp?: boolean; maxIssues?: number }): Promise<{
    issues: { numErrors: number; numWarnings: number; messages: ValidatorIssue[] };
  }>;
}

/** gltf-validator ships no type declarations: load it through a non-literal specifier. */
async function loadValidator(): Promise<GltfValidator> {
  const name = 'gltf-validator';
  const mod = (await import(name)) as { default?: GltfValidator } & GltfValidator;
  return mod.default ?? mod;
}

interface GltfJson {
  accessors: { count: number; min?: number[]; max?: number[] }[];
  animations?: { name?: string; samplers: { input: number; output: number; interpolation?: string }[]; channels: { target: { node: number; path: string } }[] }[];
  meshes: { primitives: { mode?: number }[] }[];
  nodes: { name?: string; mesh?: number; skin?: number; children?: number[] }[];
  scenes: { nodes: number[] }[];
  scene?: number;
  skins?: { joints: number[]; skeleton?: number; inverseBindMatrices?: number }[];
}

/** The JSON chunk of a GLB. */
function glbJson(buf: Uint8Array): GltfJson {
  const view = new DataView(buf.buffer, buf.byteOffset, buf.byteLength);
  const len = view.getUint32(12, true);
  return JSON.parse(new TextDecoder().decode(buf.subarray(20, 20 + len))) as GltfJson;
}

const io = new NodeIO();

const FIXTURES: [string, () => Document][] = [
  ['points-lines', () => pointsLinesDocument()],
  ['points-lines-tris', () => pointsLinesDocument({ withTriangles: true })],
  ['box-step', () => animatedBoxDocument('STEP')],
  ['box-linear', () => animatedBoxDocument()],
  ['box-cubic', () => animatedBoxDocument('CUBICSPLINE')],
  ['morph-cube', () => morphCubeDocument()],
  ['tube', () => skinnedTubeDocument()],
  ['tube-1-joint', () => skinnedTubeDocument({ joints: 1 })],
  ['many-joints', () => manyJointsDocument()],
  ['many-targets', () => manyTargetsDocument()],
];

/** Every fixture written to GLB once, and read back (the checks below look at the written file). */
const files = new Map<string, { bytes: Uint8Array; doc: Document; json: GltfJson }>();
let validator: GltfValidator;

beforeAll(async () => {
  validator = await loadValidator();
  for (const [id, make] of FIXTURES) {
    const bytes = await io.writeBinary(make());
    files.set(id, { bytes, doc: await io.readBinary(bytes), json: glbJson(bytes) });
  }
});

const file = (id: string) => files.get(id)!;
const prims = (doc: Document): Primitive[] => doc.getRoot().listMeshes().flatMap((m) => m.listPrimitives());
const vec = (p: Primitive, name: string, i: number, out: number[] = []) => p.getAttribute(name)!.getElement(i, out);

describe.each(FIXTURES.map(([id]) => id))('%s', (id) => {
  it('passes the Khronos glTF validator with no errors or warnings', async () => {
    const report = await validator.validateBytes(file(id).bytes, { uri: `${id}.glb`, writeTimestamp: false, maxIssues: 0 });
    const serious = report.issues.messages.filter((m) => m.severity <= 1);
    const text = serious.slice(0, 20).map((m) => `${m.severity === 0 ? 'error' : 'warning'} ${m.code} at ${m.pointer}: ${m.message}`).join('\n');
    if (serious.length) console.error(`${id}.glb validation issues:\n${text}`);
    expect(report.issues.numErrors, text).toBe(0);
    expect(report.issues.numWarnings, text).toBe(0);
  });

  it('is deterministic', async () => {
    const again = await io.writeBinary(FIXTURES.find(([f]) => f === id)![1]());
    expect(Buffer.from(again).equals(Buffer.from(file(id).bytes))).toBe(true);
  });

  it('has metallic-roughness materials (metallic 0, roughness 0.5) on every primitive', () => {
    for (const p of prims(file(id).doc)) {
      const m = p.getMaterial();
      expect(m).not.toBeNull();
      expect(m!.getMetallicFactor()).toBe(0);
      expect(m!.getRoughnessFactor()).toBe(0.5);
      expect(Math.min(...m!.getBaseColorFactor().slice(0, 3))).toBeGreaterThanOrEqual(0.5);
    }
  });

  it('winds its triangles CCW around the outward normals', () => {
    for (const p of prims(file(id).doc)) {
      if (p.getMode() !== 4) continue;
      const idx = p.getIndices()!.getArray()!;
      for (let t = 0; t < idx.length; t += 3) {
        const [a, b, c] = [idx[t], idx[t + 1], idx[t + 2]].map((i) => vec(p, 'POSITION', i));
        const e1 = [0, 1, 2].map((k) => b[k] - a[k]);
        const e2 = [0, 1, 2].map((k) => c[k] - a[k]);
        const face = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]];
        for (const i of [idx[t], idx[t + 1], idx[t + 2]]) {
          const n = vec(p, 'NORMAL', i);
          expect(face[0] * n[0] + face[1] * n[1] + face[2] * n[2], `triangle ${t / 3}`).toBeGreaterThan(0);
        }
      }
    }
  });

  it('has one scene, the default', () => {
    expect(file(id).json.scenes).toHaveLength(1);
    expect(file(id).json.scene).toBe(0);
  });

  it('gives every animation sampler input min/max', () => {
    const { json } = file(id);
    for (const a of json.animations ?? [])
      for (const s of a.samplers) {
        expect(json.accessors[s.input].min).toBeDefined();
        expect(json.accessors[s.input].max).toBeDefined();
      }
  });
});

describe('pointsLinesDocument', () => {
  it('has the modes POINTS, LINES, LINE_STRIP, LINE_LOOP (and TRIANGLES last with withTriangles)', () => {
    expect(file('points-lines').json.meshes).toHaveLength(1);
    expect(file('points-lines').json.meshes[0].primitives.map((p) => p.mode ?? 4)).toEqual([0, 1, 3, 2]);
    expect(file('points-lines-tris').json.meshes[0].primitives.map((p) => p.mode ?? 4)).toEqual([0, 1, 3, 2, 4]);
  });

  it('has a 5 × 5 coloured point grid, 8 line indices, 6 strip and 3 loop vertices, no normals on points/lines', () => {
    const [points, lines, strip, loop, quad] = prims(file('points-lines-tris').doc);
    expect(points.getAttribute('POSITION')!.getCount()).toBe(25);
    expect(points.getAttribute('COLOR_0')!.getType()).toBe('VEC4');
    expect(lines.getIndices()!.getCount()).toBe(8);
    expect(strip.getAttribute('POSITION')!.getCount()).toBe(6);
    expect(loop.getAttribute('POSITION')!.getCount()).toBe(3);
    for (const p of [points, lines, strip, loop]) expect(p.getAttribute('NORMAL')).toBeNull();
    expect(new Set([points, lines, strip, loop, quad].map((p) => p.getMaterial()!.getBaseColorFactor().join())).size).toBe(5);
    for (let i = 0; i < 4; i++) expect(vec(quad, 'POSITION', i)[2]).toBeCloseTo(-0.5, 6);
  });
});

describe('animatedBoxDocument', () => {
  it.each(['box-step', 'box-linear', 'box-cubic'])('%s has the clips "spin-and-slide" and "bounce" on node 0', (id) => {
    const { json } = file(id);
    expect(json.nodes.map((n) => n.name)).toEqual(['cube']);
    expect(json.animations!.map((a) => a.name)).toEqual(['spin-and-slide', 'bounce']);
    const interp = { 'box-step': 'STEP', 'box-linear': 'LINEAR', 'box-cubic': 'CUBICSPLINE' }[id];
    const [spin, bounce] = json.animations!;
    expect(spin.channels.map((c) => [c.target.node, c.target.path])).toEqual([[0, 'rotation'], [0, 'translation']]);
    expect(spin.samplers.map((s) => s.interpolation ?? 'LINEAR')).toEqual([interp, interp]);
    expect(bounce.samplers.map((s) => s.interpolation ?? 'LINEAR')).toEqual(['LINEAR']);
    const per = interp === 'CUBICSPLINE' ? 3 : 1;
    for (const s of spin.samplers) expect(json.accessors[s.output].count).toBe(per * json.accessors[s.input].count);
    expect(json.accessors[spin.samplers[0].input].max).toEqual([2]);
  });

  it('rotates about Y through unit quaternions 0°, 90°, 180°', () => {
    const sampler = file('box-cubic').doc.getRoot().listAnimations()[0].listSamplers()[0];
    const out = sampler.getOutput()!;
    const values = [1, 4, 7].map((i) => out.getElement(i, []));
    for (const q of values) expect(Math.hypot(...q)).toBeCloseTo(1, 6);
    expect(values.map((q) => (2 * Math.atan2(q[1], q[3]) * 180) / Math.PI)).toEqual([0, expect.closeTo(90, 4), expect.closeTo(180, 4)]);
  });
});

describe('morphCubeDocument', () => {
  it('target 0 moves exactly the +Y face up by 1, target 1 the +X face out by 0.5', () => {
    const [p] = prims(file('morph-cube').doc);
    const [raise, push] = p.listTargets();
    const count = p.getAttribute('POSITION')!.getCount();
    const moved = (t: typeof raise) => [...Array(count).keys()].filter((i) => t.getAttribute('POSITION')!.getElement(i, []).some((d) => d !== 0));
    const onFace = (axis: number) => [...Array(count).keys()].filter((i) => vec(p, 'POSITION', i)[axis] === 0.5 && vec(p, 'NORMAL', i)[axis] === 1);
    expect(moved(raise)).toEqual(onFace(1));
    expect(moved(raise)).toEqual(CUBE_FACE_VERTICES.py);
    for (const i of moved(raise)) expect(raise.getAttribute('POSITION')!.getElement(i, [])).toEqual([0, 1, 0]);
    expect(raise.getAttribute('NORMAL')).toBeNull();
    expect(moved(push)).toEqual(onFace(0));
    for (const i of moved(push)) expect(push.getAttribute('POSITION')!.getElement(i, [])).toEqual([0.5, 0, 0]);
    expect(push.getAttribute('NORMAL')!.getCount()).toBe(count);
  });

  it('has default weights [0, 0], target names and the "grow" weights animation', () => {
    const { doc, json } = file('morph-cube');
    const mesh = doc.getRoot().listMeshes()[0];
    expect(mesh.getWeights()).toEqual([0, 0]);
    expect(mesh.getExtras()).toEqual({ targetNames: ['raise-top', 'push-right'] });
    expect(json.animations!.map((a) => a.name)).toEqual(['grow']);
    expect(json.animations![0].channels[0].target).toEqual({ node: 0, path: 'weights' });
    expect(Array.from(doc.getRoot().listAnimations()[0].listSamplers()[0].getOutput()!.getArray()!)).toEqual([0, 0, 1, 0, 1, 1]);
  });
});

describe.each([
  ['tube', 3, 16],
  ['many-joints', 80, 160],
])('skinned %s', (id, joints, rings) => {
  it('has the scene roots [tube, joint0 → joint1 → …] with the mesh outside the joints', () => {
    const { json } = file(id);
    expect(json.nodes.map((n) => n.name)).toEqual(['tube', ...Array.from({ length: joints }, (_, k) => `joint${k}`)]);
    expect(json.scenes[0].nodes).toEqual([0, 1]);
    expect(json.nodes[0]).toEqual({ name: 'tube', mesh: 0, skin: 0 });
    const skin = json.skins![0];
    expect(skin.joints).toEqual(Array.from({ length: joints }, (_, k) => k + 1));
    expect(skin.skeleton).toBe(1);
    for (let k = 0; k < joints - 1; k++) expect(json.nodes[k + 1].children).toEqual([k + 2]);
    expect(json.nodes[joints].children).toBeUndefined();
    expect(json.animations!.map((a) => a.name)).toEqual(['bend']);
    expect(json.animations![0].channels.map((c) => c.target)).toEqual(
      Array.from({ length: joints - 1 }, (_, k) => ({ node: k + 2, path: 'rotation' })),
    );
  });

  it('is a cylinder of radius 0.2 from y = 0 to 2 with (rings + 1) × 25 vertices', () => {
    const [p] = prims(file(id).doc);
    const pos = p.getAttribute('POSITION')!;
    expect(pos.getCount()).toBe((rings + 1) * 25);
    expect(pos.getMin([])).toEqual([expect.closeTo(-0.2, 6), 0, expect.closeTo(-0.2, 6)]);
    expect(pos.getMax([])).toEqual([expect.closeTo(0.2, 6), 2, expect.closeTo(0.2, 6)]);
    expect(p.getAttribute('TEXCOORD_0')).not.toBeNull();
  });

  it('has WEIGHTS_0 rows summing to 1 on valid, distinct joints', () => {
    const [p] = prims(file(id).doc);
    const w = p.getAttribute('WEIGHTS_0')!;
    const j = p.getAttribute('JOINTS_0')!;
    for (let i = 0; i < w.getCount(); i++) {
      const row = w.getElement(i, []);
      expect(Math.abs(row[0] + row[1] + row[2] + row[3] - 1), `vertex ${i}`).toBeLessThan(1e-6);
      const ids = j.getElement(i, []);
      expect(Math.max(...ids)).toBeLessThan(joints);
      for (let c = 0; c < 4; c++) if (row[c] === 0) expect(ids[c], `vertex ${i} slot ${c}`).toBe(0);
      if (row[1] > 0) expect(ids[1]).toBe(ids[0] + 1);
      // The nearest joint below the vertex carries the larger share above it, fading into the next.
      const y = vec(p, 'POSITION', i)[1];
      const h0 = (ids[0] * 2) / joints;
      expect(y).toBeGreaterThanOrEqual(h0 - 1e-6);
      if (ids[0] < joints - 1) expect(row[1]).toBeCloseTo((y - h0) / (2 / joints), 5);
    }
  });

  it('has inverse bind matrices that invert each joint world matrix', () => {
    const { doc } = file(id);
    const skin = doc.getRoot().listSkins()[0];
    const ibm = skin.getInverseBindMatrices()!;
    const identity = mat4.create();
    skin.listJoints().forEach((joint, k) => {
      const product = mat4.multiply(mat4.create(), ibm.getElement(k, []) as unknown as mat4, joint.getWorldMatrix() as unknown as mat4);
      for (let e = 0; e < 16; e++) expect(Math.abs(product[e] - identity[e]), `joint ${k} element ${e}`).toBeLessThan(1e-5);
      expect(joint.getWorldTranslation()[1]).toBeCloseTo((2 * k) / joints, 5);
    });
  });
});

describe('manyTargetsDocument', () => {
  it('has 12 targets, target k raising vertex column k by 0.1 (k + 1), default weights 0.5', () => {
    const { doc, json } = file('many-targets');
    const [p] = prims(doc);
    const cols = MANY_TARGETS_QUADS + 1;
    expect(p.getAttribute('POSITION')!.getCount()).toBe(cols * cols);
    expect(p.getIndices()!.getCount()).toBe(MANY_TARGETS_QUADS * MANY_TARGETS_QUADS * 6);
    expect(doc.getRoot().listMeshes()[0].getWeights()).toEqual(new Array(12).fill(0.5));
    expect(json.animations).toBeUndefined();
    p.listTargets().forEach((t, k) => {
      const d = t.getAttribute('POSITION')!;
      for (let i = 0; i < d.getCount(); i++) {
        const expected = i % cols === k ? [0, Math.fround(0.1 * (k + 1)), 0] : [0, 0, 0];
        expect(d.getElement(i, []), `target ${k} vertex ${i}`).toEqual(expected);
      }
    });
    expect(p.listTargets()).toHaveLength(12);
  });
});
