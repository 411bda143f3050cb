import { describe, expect, it } from 'vitest';
import { outputGeometry, weld } from '../../../src/export/output-geometry';
import type { GenerateTangents } from '../../../src/export/mikktspace';

/** A stand-in for MikkTSpace that makes each corner's tangent a function of its UV, so welding is predictable. */
const byUv: GenerateTangents = (_p, _n, uv) => {
  const t = new Float32Array((uv.length / 2) * 4);
  for (let i = 0; i < uv.length / 2; i++) t.set([1, 0, 0, uv[i * 2] < 0.5 ? 1 : -1], i * 4);
  return t;
};

describe('weld', () => {
  it('merges corners of one vertex with equal UV and tangent, and splits a seam', () => {
    const cornerVertex = new Uint32Array([0, 1, 2, 0, 2, 3]);
    const uv = new Float32Array([0, 0, 1, 0, 1, 1, /* vertex 0 again, another UV: a seam */ 0.2, 0.2, 1, 1, 0, 1]);
    const tangents = new Float32Array(6 * 4).fill(1);
    const g = weld(cornerVertex, uv, tangents);
    expect([...g.fileVertex]).toEqual([0, 1, 2, 0, 3]);
    expect([...g.indices]).toEqual([0, 1, 2, 3, 2, 4]);
    expect([...g.uv.subarray(6, 8)]).toEqual([0.2, 0.2].map((v) => Math.fround(v)));
  });
});

describe('outputGeometry', () => {
  const positions = new Float32Array(12);
  const normals = new Float32Array(12);
  const triangles = new Uint32Array([0, 1, 2, 0, 2, 3]);
  const cornerUv = new Float32Array([0, 0, 1, 0, 1, 1, 0, 0, 1, 1, 0, 1]);

  it("keeps the file's corner order, and restores it where the asset had swapped corners 1 and 2", () => {
    const plain = outputGeometry({ triangles, flipped: false, positions, normals, cornerUv }, byUv);
    const fileOrder = [...plain.indices].map((o) => plain.fileVertex[o]);
    expect(fileOrder).toEqual([0, 1, 2, 0, 2, 3]);
    // The asset of a mirrored node lists (0, 2, 1): the output must be the file's (0, 1, 2) again.
    const swapped = new Uint32Array([0, 2, 1, 0, 3, 2]);
    const swappedUv = new Float32Array([0, 0, 1, 1, 1, 0, 0, 0, 0, 1, 1, 1]);
    const back = outputGeometry({ triangles: swapped, flipped: true, positions, normals, cornerUv: swappedUv }, byUv);
    expect([...back.indices].map((o) => back.fileVertex[o])).toEqual([0, 1, 2, 0, 2, 3]);
    // Each vertex keeps its own UV through the swap.
    const uvOf = (g: typeof back, v: number) => [...g.uv.subarray(g.fileVertex.indexOf(v) * 2, g.fileVertex.indexOf(v) * 2 + 2)];
    for (const v of [0, 1, 2, 3]) expect(uvOf(back, v)).toEqual(uvOf(plain, v));
  });

  it('shares a vertex between triangles when its UV and tangent agree', () => {
    const g = outputGeometry({ triangles, flipped: false, positions, normals, cornerUv }, byUv);
    expect(g.fileVertex.length).toBe(4);
  });
});
