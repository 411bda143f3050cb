import { describe, expect, it } from 'vitest';
import { buildEdgeGraph, vertexTriangles } from '../../../src/masks/edge-graph';

describe('buildEdgeGraph', () => {
  // two triangles sharing the edge 1–2, and one degenerate triangle (corner 3 twice)
  const tri = new Uint32Array([0, 1, 2, 2, 1, 3, 3, 3, 0]);
  const g = buildEdgeGraph(tri, 4);

  it('finds each undirected edge once, with its faces, and leaves degenerate triangles out', () => {
    expect(g.edgeCount).toBe(5);
    const key = (e: number): string => `${g.edgeA[e]}-${g.edgeB[e]}`;
    const byKey = new Map([...Array(g.edgeCount).keys()].map((e) => [key(e), e]));
    expect([...byKey.keys()].sort()).toEqual(['0-1', '0-2', '1-2', '1-3', '2-3']);
    const shared = byKey.get('1-2')!;
    expect(g.faceCount[shared]).toBe(2);
    expect([g.half0[shared], g.half1[shared]].sort()).toEqual([0, 5]); // opposite corner 0 of t0, corner 2 (vertex 3) of t1
    expect(g.edgeOfHalf[0]).toBe(shared);
    expect(Array.from(g.edgeOfHalf.subarray(6, 9))).toEqual([-1, -1, -1]);
  });

  it('lists each vertex’s neighbours along the edges', () => {
    const neighbours = (v: number): number[] => Array.from(g.adjVertex.subarray(g.adjStart[v], g.adjStart[v + 1])).sort();
    expect(neighbours(0)).toEqual([1, 2]);
    expect(neighbours(1)).toEqual([0, 2, 3]);
    expect(neighbours(3)).toEqual([1, 2]);
  });

  it('lists the non-degenerate triangles around each vertex', () => {
    const around = vertexTriangles(tri, 4);
    expect(Array.from(around.triangles.subarray(around.start[1], around.start[2]))).toEqual([0, 1]);
    expect(Array.from(around.triangles.subarray(around.start[3], around.start[4]))).toEqual([1]);
  });
});
