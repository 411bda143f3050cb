import { describe, expect, it } from 'vitest';
import { mat4 } from 'gl-matrix';
import { deformVertices } from '../../../src/anim/deform';
import type { DeformDesc } from '../../../src/gltf/asset';

/** One vertex at (1, 0, 0) with normal +X, optionally two morph targets and a two-joint skin. */
function vertex(over: Partial<DeformDesc> = {}): DeformDesc {
  return {
    node: 0,
    positions: new Float32Array([1, 0, 0]),
    normals: new Float32Array([1, 0, 0]),
    tangents: new Float32Array([0, 1, 0, -1]),
    targets: [],
    weights: [],
    skin: null,
    joints: null,
    jointWeights: null,
    ...over,
  };
}

const run = (d: DeformDesc, weights: number[], node: ArrayLike<number>, joints: ArrayLike<number> | null = null) => {
  const out = { positions: new Float32Array(3), normals: new Float32Array(3), tangents: new Float32Array(4) };
  deformVertices(d, weights, node, joints, out);
  return { p: Array.from(out.positions), n: Array.from(out.normals), t: Array.from(out.tangents) };
};

describe('deformVertices (the CPU mirror of geometry/deform.glsl)', () => {
  it('adds each morph target times its weight, in mesh-local space, before the node matrix', () => {
    const d = vertex({
      targets: [
        { positions: new Float32Array([0, 1, 0]), normals: null, tangents: null },
        { positions: new Float32Array([0, 0, 2]), normals: new Float32Array([-1, 1, 0]), tangents: null },
      ],
    });
    const translate = mat4.fromTranslation(mat4.create(), [10, 0, 0]);
    const r = run(d, [0.5, 0.25], translate);
    expect(r.p).toEqual([11, 0.5, 0.5]);
    // Normal (1,0,0) + 0.25·(−1,1,0) = (0.75, 0.25, 0), renormalised.
    expect(r.n[0]).toBeCloseTo(0.75 / Math.hypot(0.75, 0.25), 6);
    expect(r.n[1]).toBeCloseTo(0.25 / Math.hypot(0.75, 0.25), 6);
  });

  it('takes normals through the inverse transpose, so a non-uniform scale keeps them perpendicular', () => {
    // A 45° slope: the surface x + y = 1 has normal (1, 1)/√2; squash y by 2 and the true normal is (1, 2)/√5.
    const d = vertex({ positions: new Float32Array([0.5, 0.5, 0]), normals: new Float32Array([Math.SQRT1_2, Math.SQRT1_2, 0]) });
    const squash = mat4.fromScaling(mat4.create(), [1, 0.5, 1]);
    const r = run(d, [], squash);
    expect(r.n[0]).toBeCloseTo(1 / Math.sqrt(5), 6);
    expect(r.n[1]).toBeCloseTo(2 / Math.sqrt(5), 6);
    // A mirror keeps normals pointing out and flips nothing else.
    const mirror = mat4.fromScaling(mat4.create(), [-1, 1, 1]);
    expect(run(vertex(), [], mirror).n).toEqual([-1, 0, 0]);
  });

  it('a matrix that flattens space keeps the normal that survives, and the one it flattens', () => {
    const flat = mat4.fromScaling(mat4.create(), [1, 0, 1]);
    // A normal along y survives (the cofactor of a y-flattening maps everything onto ±y)…
    const up = run(vertex({ normals: new Float32Array([0, 1, 0]) }), [], flat);
    expect(up.n).toEqual([0, 1, 0]);
    // …and one the cofactor sends to zero is kept as it was, never NaN (as the shader does).
    const side = run(vertex(), [], flat);
    expect(side.n).toEqual([1, 0, 0]);
  });

  it('blends joint matrices by weight and ignores the node matrix for a skinned vertex', () => {
    const up = mat4.fromTranslation(mat4.create(), [0, 2, 0]);
    const turn = mat4.fromZRotation(mat4.create(), Math.PI / 2); // (1,0,0) → (0,1,0)
    const joints = new Float32Array(32);
    joints.set(up, 0);
    joints.set(turn, 16);
    const d = vertex({ skin: 0, joints: new Uint16Array([0, 1, 0, 0]), jointWeights: new Float32Array([0.5, 0.5, 0, 0]) });
    const farAway = mat4.fromTranslation(mat4.create(), [100, 100, 100]);
    const r = run(d, [], farAway, joints);
    // 0.5·(1, 2, 0) + 0.5·(0, 1, 0)
    expect(r.p[0]).toBeCloseTo(0.5, 6);
    expect(r.p[1]).toBeCloseTo(1.5, 6);
    expect(r.p[2]).toBeCloseTo(0, 6);
    // The tangent turns with the blended matrix and keeps its handedness.
    expect(r.t[3]).toBe(-1);
  });

  it('visits every step-th vertex from `first`', () => {
    const d = vertex({ positions: new Float32Array([0, 0, 0, 1, 1, 1, 2, 2, 2, 3, 3, 3]), normals: new Float32Array(12).fill(1), tangents: null });
    const out = { positions: new Float32Array(3) };
    deformVertices(d, [], mat4.create(), null, out, 4, 2);
    expect(Array.from(out.positions)).toEqual([2, 2, 2]);
  });
});
