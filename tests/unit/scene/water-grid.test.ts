import { describe, expect, it } from 'vitest';
import { WATER_HALF_SIZE, waterGridAsset, waterGridSpacing } from '../../../src/scene/water-grid';

/** Triangles of a strip with primitive restart, with WebGL's alternating winding. */
function stripTriangles(indices: Uint32Array): [number, number, number][] {
  const out: [number, number, number][] = [];
  let run: number[] = [];
  const flush = () => {
    for (let i = 2; i < run.length; i++) out.push(i % 2 === 0 ? [run[i - 2], run[i - 1], run[i]] : [run[i - 1], run[i - 2], run[i]]);
    run = [];
  };
  for (const v of indices) {
    if (v === 0xffffffff) flush();
    else run.push(v);
  }
  flush();
  return out;
}

describe('water grid', () => {
  for (const n of [1, 4, 64]) {
    it(`${n}×${n}: ${2 * n * n} triangles, all facing +Y (counter-clockwise from above)`, () => {
      const asset = waterGridAsset(n);
      const prim = asset.primitives[0];
      const tris = stripTriangles(prim.indices);
      expect(tris).toHaveLength(2 * n * n);
      expect(prim.strip?.triangles).toBe(2 * n * n);
      const p = prim.positions;
      for (const [a, b, c] of tris) {
        const ux = p[b * 3] - p[a * 3], uz = p[b * 3 + 2] - p[a * 3 + 2];
        const vx = p[c * 3] - p[a * 3], vz = p[c * 3 + 2] - p[a * 3 + 2];
        const normalY = uz * vx - ux * vz; // y of (u × v)
        expect(normalY).toBeGreaterThan(0);
      }
    });
  }

  it('spans the unit sphere: corners at distance 1, spacing = size / n', () => {
    const asset = waterGridAsset(8);
    const p = asset.primitives[0].positions;
    expect(Math.hypot(p[0], p[1], p[2])).toBeCloseTo(1, 6);
    expect(p[3] - p[0]).toBeCloseTo(waterGridSpacing(8), 6);
    expect(waterGridSpacing(8) * 8).toBeCloseTo(2 * WATER_HALF_SIZE, 6);
  });
});
