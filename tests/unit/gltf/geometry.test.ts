// Pure array helpers of geometry.ts: strips, fans, restarts, dequantization, normals.

import { describe, expect, it } from 'vitest';
import { computeNormals, splitAtRestart, toFloat32, unrollFan, unrollStrip } from '../../../src/gltf/geometry';

describe('geometry helpers', () => {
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
});
