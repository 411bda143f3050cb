import { describe, expect, it } from 'vitest';
import { mat4, vec4 } from 'gl-matrix';
import { directionalOrtho, fibonacciDirections, progressiveOrder } from '../../../../src/render/masks/ao-directions';

const vector = (d: Float32Array, i: number): number[] => [d[i * 3], d[i * 3 + 1], d[i * 3 + 2]];

describe('fibonacciDirections', () => {
  it('gives unit vectors, the same every call', () => {
    const d = fibonacciDirections(32);
    expect(d.length).toBe(96);
    for (let i = 0; i < 32; i++) expect(Math.hypot(...vector(d, i))).toBeCloseTo(1, 6);
    expect(fibonacciDirections(32)).toEqual(d);
  });

  it('covers the sphere evenly: mean ≈ 0, and every hemisphere holds about half', () => {
    const n = 64;
    const d = fibonacciDirections(n);
    const mean = [0, 0, 0];
    for (let i = 0; i < n; i++) vector(d, i).forEach((v, k) => (mean[k] += v / n));
    expect(Math.hypot(...mean)).toBeLessThan(0.02);
    // Hemispheres around a few normals: the count is n/2 within 10 %.
    for (const normal of [[0, 1, 0], [1, 0, 0], [0, 0, 1], [0.6, 0.8, 0], [-0.48, 0.6, 0.64]]) {
      let inside = 0;
      for (let i = 0; i < n; i++) if (vector(d, i).reduce((s, v, k) => s + v * normal[k], 0) > 0) inside++;
      expect(Math.abs(inside - n / 2), `normal ${normal}`).toBeLessThanOrEqual(n * 0.1);
    }
  });

  it('estimates the cosine-weighted hemisphere integral: mean of max(n·d, 0) over the sphere is 1/4', () => {
    const n = 32;
    const d = fibonacciDirections(n);
    for (const normal of [[0, 1, 0], [0.6, 0, 0.8]]) {
      let sum = 0;
      for (let i = 0; i < n; i++) sum += Math.max(0, vector(d, i).reduce((s, v, k) => s + v * normal[k], 0));
      expect(sum / n).toBeCloseTo(0.25, 1);
    }
  });
});

describe('progressiveOrder', () => {
  it('is a permutation of 0 … n−1', () => {
    for (const n of [1, 2, 3, 16, 32, 33, 64]) {
      const order = progressiveOrder(n);
      expect([...order].sort((a, b) => a - b)).toEqual([...Array(n).keys()]);
    }
  });

  it('spreads the first directions over both halves of the sphere (index order would sweep z from 1 down)', () => {
    const n = 32;
    const d = fibonacciDirections(n);
    const firstEight = progressiveOrder(n).slice(0, 8).map((i) => d[i * 3 + 2]);
    expect(firstEight.filter((z) => z > 0).length).toBeGreaterThanOrEqual(3);
    expect(firstEight.filter((z) => z < 0).length).toBeGreaterThanOrEqual(3);
  });
});

describe('directionalOrtho', () => {
  const project = (m: mat4, p: number[]): number[] => {
    const v = vec4.transformMat4(vec4.create(), vec4.fromValues(p[0], p[1], p[2], 1), m);
    return [v[0] / v[3], v[1] / v[3], v[2] / v[3]];
  };

  it('fits the bounding sphere into the clip cube with one scale, depth from the near pole (−1) to the far pole (+1)', () => {
    const center = [1, -2, 0.5];
    const radius = 3;
    for (const dir of [[0, 1, 0], [0, -1, 0], [1, 0, 0], [0.6, 0.8, 0], [-0.48, 0.6, 0.64]]) {
      const m = directionalOrtho(mat4.create(), dir, center, radius);
      const at = (t: number): number[] => center.map((c, k) => c + dir[k] * t);
      expect(project(m, center)).toEqual([expect.closeTo(0, 5), expect.closeTo(0, 5), expect.closeTo(0, 5)]);
      expect(project(m, at(radius))[2]).toBeCloseTo(-1, 5); // the pole facing the direction is nearest
      expect(project(m, at(-radius))[2]).toBeCloseTo(1, 5);
      // Any point on the sphere lands inside the unit square; a point at distance r from the
      // centre, perpendicular to dir, lands at NDC distance exactly r / radius (no distortion).
      const side = Math.abs(dir[1]) < 0.9 ? [0, 1, 0] : [1, 0, 0];
      const cross = [dir[1] * side[2] - dir[2] * side[1], dir[2] * side[0] - dir[0] * side[2], dir[0] * side[1] - dir[1] * side[0]];
      const len = Math.hypot(...cross);
      for (const r of [radius, radius / 2]) {
        const q = project(m, center.map((c, k) => c + (cross[k] / len) * r));
        expect(Math.hypot(q[0], q[1])).toBeCloseTo(r / radius, 5);
        expect(q[2]).toBeCloseTo(0, 5);
      }
    }
  });

  it('maps every point of the sphere into [−1, 1]³', () => {
    const m = directionalOrtho(mat4.create(), [0.3, -0.5, 0.81], [0, 0, 0], 1);
    const d = fibonacciDirections(200);
    for (let i = 0; i < 200; i++) for (const v of project(m, vector(d, i))) expect(Math.abs(v)).toBeLessThanOrEqual(1 + 1e-6);
  });
});
