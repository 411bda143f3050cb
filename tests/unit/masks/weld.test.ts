import { describe, expect, it } from 'vitest';
import { weldPositions } from '../../../src/masks/weld';

describe('weldPositions', () => {
  it('welds positions that round to the same cell and keeps the others apart, in first-seen order', () => {
    const q = 1e-6;
    const positions = new Float32Array([0, 0, 0, 1, 2, 3, 1e-8, 0, 0, 1, 2, 3, 5e-6, 0, 0]);
    const w = weldPositions(positions, q);
    expect(w.count).toBe(3);
    expect(Array.from(w.weldOf)).toEqual([0, 1, 0, 1, 2]);
    expect(Array.from(w.positions.subarray(3, 6))).toEqual([1, 2, 3]);
  });

  it('handles many vertices on a regular grid (hash collisions) without merging distinct ones', () => {
    const n = 60;
    const positions = new Float32Array(n * n * n * 3 * 2);
    let k = 0;
    for (let copy = 0; copy < 2; copy++) for (let x = 0; x < n; x++) for (let y = 0; y < n; y++) for (let z = 0; z < n; z++) positions.set([x / n, y / n, z / n], 3 * k++);
    const w = weldPositions(positions, 1e-6);
    expect(w.count).toBe(n * n * n);
    for (let i = 0; i < n * n * n; i++) expect(w.weldOf[i + n * n * n]).toBe(w.weldOf[i]);
  });
});
