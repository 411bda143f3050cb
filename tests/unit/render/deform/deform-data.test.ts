import { describe, expect, it } from 'vitest';
import { deformAttributes, deformDefines, morphTexels, DEFORM_ATTRIBUTES } from '../../../../src/render/deform/deform-data';
import { remapDeform } from '../../../../src/masks/remap';
import type { DeformDesc } from '../../../../src/gltf/asset';

function desc(targets: DeformDesc['targets'], skinned = false): DeformDesc {
  return {
    node: 0,
    positions: new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]),
    normals: new Float32Array([0, 0, 1, 0, 0, 1, 0, 0, 1]),
    tangents: null,
    targets,
    weights: targets.map(() => 0),
    skin: skinned ? 0 : null,
    joints: skinned ? new Uint16Array([0, 1, 0, 0, 1, 0, 0, 0, 2, 0, 0, 0]) : null,
    jointWeights: skinned ? new Float32Array([0.5, 0.5, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0]) : null,
  };
}

describe('morph texture layout (geometry/deform.glsl morphDelta)', () => {
  it('puts target k, slot s, vertex v at texel (k·slots + s)·N + v', () => {
    const d = desc([
      { positions: new Float32Array([1, 2, 3, 4, 5, 6, 7, 8, 9]), normals: null, tangents: null },
      { positions: null, normals: new Float32Array([0, 0, 0, 0, 0, 0, -1, -2, -3]), tangents: null },
    ]);
    const m = morphTexels(d)!;
    expect(m.layout).toMatchObject({ targets: 2, slots: 2, normalSlot: 1, tangentSlot: -1, vertices: 3 });
    const texel = (k: number, s: number, v: number) => Array.from(m.data.subarray(((k * 2 + s) * 3 + v) * 4, ((k * 2 + s) * 3 + v) * 4 + 3));
    expect(texel(0, 0, 1)).toEqual([4, 5, 6]);
    expect(texel(1, 1, 2)).toEqual([-1, -2, -3]);
    expect(texel(1, 0, 2)).toEqual([0, 0, 0]); // target 1 moves no position
    expect(deformDefines(d, m.layout)).toEqual({ HAS_DEFORM: true, MORPH_TARGETS: 2, MORPH_SLOTS: 2, MORPH_NORMAL_SLOT: 1, MORPH_TANGENT_SLOT: -1 });
  });

  it('has no texture without targets, and joint attributes only with a skin', () => {
    expect(morphTexels(desc([]))).toBeNull();
    expect(deformAttributes(desc([])).map((a) => a.location)).toEqual([DEFORM_ATTRIBUTES.localPosition, DEFORM_ATTRIBUTES.localNormal]);
    const skinned = deformAttributes(desc([], true));
    expect(skinned.map((a) => a.location)).toContain(DEFORM_ATTRIBUTES.joints);
    expect(deformDefines(desc([], true), null)).toEqual({ HAS_DEFORM: true, HAS_SKIN: true });
  });

  it('follows the mask geometry: every array, targets and joints gathered by the same vertex map', () => {
    const d = desc([{ positions: new Float32Array([1, 1, 1, 2, 2, 2, 3, 3, 3]), normals: null, tangents: null }], true);
    const r = remapDeform(d, new Uint32Array([0, 1, 2, 2, 0]));
    expect(Array.from(r.positions.subarray(9))).toEqual([0, 1, 0, 0, 0, 0]);
    expect(Array.from(r.targets[0].positions!.subarray(9))).toEqual([3, 3, 3, 1, 1, 1]);
    expect(Array.from(r.joints!.subarray(12))).toEqual([2, 0, 0, 0, 0, 1, 0, 0]);
    expect(Array.from(r.jointWeights!.subarray(16))).toEqual([0.5, 0.5, 0, 0]);
  });
});
