import { describe, expect, it } from 'vitest';
import { uvOverlap } from '../../../src/export/uv-overlap';

/** Two triangles over the rectangle [u0,u1]×[v0,v1], sharing its diagonal. */
function quad(u0: number, v0: number, u1: number, v1: number): number[] {
  return [u0, v0, u1, v0, u1, v1, u0, v1];
}

function mesh(...quads: number[][]): { uvs: Float32Array; indices: Uint32Array } {
  const uvs = new Float32Array(quads.flat());
  const indices: number[] = [];
  quads.forEach((_, q) => indices.push(4 * q, 4 * q + 1, 4 * q + 2, 4 * q, 4 * q + 2, 4 * q + 3));
  return { uvs, indices: new Uint32Array(indices) };
}

describe('uvOverlap', () => {
  it('finds no overlap in one quad, although its two triangles share a diagonal through cell centres', () => {
    const { uvs, indices } = mesh(quad(0, 0, 1, 1));
    const r = uvOverlap(uvs, indices);
    expect(r.overlapFraction).toBe(0);
    expect(r.overlaps).toBe(false);
    expect(r.outOfRange).toBe(0);
  });

  it('finds a quad laid twice to be covered twice everywhere', () => {
    const { uvs, indices } = mesh(quad(0.1, 0.1, 0.6, 0.6), quad(0.1, 0.1, 0.6, 0.6));
    const r = uvOverlap(uvs, indices);
    expect(r.overlapFraction).toBeGreaterThan(0.99);
    expect(r.overlaps).toBe(true);
  });

  it('finds two disjoint quads, and two that only share an edge, not to overlap', () => {
    expect(uvOverlap(...Object.values(mesh(quad(0, 0, 0.4, 0.4), quad(0.5, 0.5, 0.9, 0.9))) as [Float32Array, Uint32Array]).overlapFraction).toBe(0);
    const touching = mesh(quad(0, 0, 0.5, 1), quad(0.5, 0, 1, 1));
    expect(uvOverlap(touching.uvs, touching.indices).overlapFraction).toBe(0);
  });

  it('measures a partial overlap as the shared share of the covered area', () => {
    // [0,0.5]² and [0.25,0.75]×[0,0.5]: union 0.375, twice-covered 0.125 → 1/3.
    const { uvs, indices } = mesh(quad(0, 0, 0.5, 0.5), quad(0.25, 0, 0.75, 0.5));
    expect(uvOverlap(uvs, indices).overlapFraction).toBeCloseTo(1 / 3, 2);
  });

  it('finds mirrored geometry on the same UVs (reversed winding) to overlap, and a mirrored UV copy beside it not', () => {
    const uvs = new Float32Array(quad(0.1, 0.1, 0.4, 0.9));
    const same = new Uint32Array([0, 1, 2, 0, 2, 3, 0, 2, 1, 0, 3, 2]);
    expect(uvOverlap(uvs, same).overlapFraction).toBeGreaterThan(0.99);
    const mirrored = new Float32Array([...quad(0.1, 0.1, 0.4, 0.9), ...quad(0.1, 0.1, 0.4, 0.9).map((x, i) => (i % 2 === 0 ? 1 - x : x))]);
    const both = new Uint32Array([0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7]);
    expect(uvOverlap(mirrored, both).overlapFraction).toBe(0);
  });

  it('counts degenerate triangles and UVs outside [0,1]', () => {
    const uvs = new Float32Array([0, 0, 0.5, 0.5, 1, 1, /* tiled */ 0, 0, 2, 0, 2, 2]);
    const r = uvOverlap(uvs, new Uint32Array([0, 1, 2, 3, 4, 5]));
    expect(r.degenerate).toBe(1);
    expect(r.outOfRange).toBe(0.5);
    expect(r.overlapFraction).toBe(0);
  });

  it('takes the overlap threshold from the options', () => {
    const { uvs, indices } = mesh(quad(0, 0, 0.5, 0.5), quad(0.45, 0, 0.95, 0.5));
    const r = uvOverlap(uvs, indices);
    expect(r.overlapFraction).toBeGreaterThan(0.04);
    expect(r.overlaps).toBe(true);
    expect(uvOverlap(uvs, indices, { threshold: 0.2 }).overlaps).toBe(false);
  });
});
