import { describe, expect, it } from 'vitest';
import { mat4, vec3 } from 'gl-matrix';
import { Pose } from '../../../src/anim/pose';
import type { RigDesc, RigNode } from '../../../src/gltf/asset';

const node = (parent: number, translation: [number, number, number], rotation: [number, number, number, number] = [0, 0, 0, 1]): RigNode => ({
  name: '', parent, translation, rotation, scale: [1, 1, 1],
});

/** A child listed before its parent (glTF allows any order), a skin on both, one clip. */
function rig(): RigDesc {
  const inverseBind = new Float32Array(32);
  inverseBind.set(mat4.fromTranslation(mat4.create(), [0, -1, 0]), 0); // the root sits at y = 1
  inverseBind.set(mat4.fromTranslation(mat4.create(), [0, -2, 0]), 16); // the child at y = 2
  return {
    nodes: [node(1, [0, 1, 0]), node(-1, [0, 1, 0])],
    skins: [{ name: 's', joints: [1, 0], inverseBind }],
    clips: [
      {
        name: 'turn',
        duration: 1,
        channels: [
          { node: 1, path: 'rotation', interpolation: 'LINEAR', input: new Float32Array([0, 1]), output: new Float32Array([0, 0, 0, 1, 0, 0, Math.SQRT1_2, Math.SQRT1_2]), stride: 4 },
          { node: 0, path: 'weights', interpolation: 'STEP', input: new Float32Array([0]), output: new Float32Array([0.25, 0.75]), stride: 2 },
        ],
      },
    ],
    normalisation: { center: [0, 1, 0], scale: 0.5 },
    rest: null,
  };
}

const apply = (m: ArrayLike<number>, p: [number, number, number]) => Array.from(vec3.transformMat4(vec3.create(), p, m as mat4));

describe('Pose', () => {
  it('multiplies parents before children whatever their order in the file', () => {
    const pose = new Pose(rig());
    expect(apply(pose.world(0), [0, 0, 0])).toEqual([0, 2, 0]);
    pose.evaluate(rig().clips[0], 1); // the root turns 90° about z: the child, 1 above it, swings to −x
    const child = apply(pose.world(0), [0, 0, 0]);
    expect(child[0]).toBeCloseTo(-1, 6);
    expect(child[1]).toBeCloseTo(1, 6);
  });

  it('joint matrices are normalise · world · inverseBind: identity-like at the bind pose', () => {
    const pose = new Pose(rig());
    const joints = pose.jointMatrices(0);
    // At the bind pose a vertex stays where it is, then goes into normalised space: (p − c) · s.
    for (let j = 0; j < 2; j++) expect(apply(joints.subarray(j * 16, j * 16 + 16), [2, 3, 4])).toEqual([1, 1, 2]);
    expect(apply(pose.nodeMatrix(1), [0, 0, 0])).toEqual([0, 0, 0]); // the root at y = 1 is the centre
  });

  it('reports the morph weights a clip sets, else the defaults; null clip is the rest pose', () => {
    const pose = new Pose(rig());
    expect(pose.morphWeights(0, [1, 1])).toEqual([1, 1]);
    pose.evaluate(rig().clips[0], 0.5);
    expect(Array.from(pose.morphWeights(0, [1, 1]))).toEqual([0.25, 0.75]);
    pose.evaluate(null, 0.5);
    expect(pose.morphWeights(0, [1, 1])).toEqual([1, 1]);
    expect(apply(pose.world(0), [0, 0, 0])).toEqual([0, 2, 0]);
  });
});
