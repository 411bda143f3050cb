import { describe, expect, it } from 'vitest';
import { joinPieces, MAX_PIECE_TRIANGLES, splitIntoPieces } from '../../../../src/export/uv-atlas/chunks';
import { cube, sphere } from '../../helpers/meshes';

describe('splitIntoPieces', () => {
  it('keeps a small mesh whole, renumbered compactly', () => {
    const m = cube();
    const [piece, ...rest] = splitIntoPieces([m]);
    expect(rest).toHaveLength(0);
    expect(piece.indices).toBeInstanceOf(Uint16Array);
    expect(piece.sourceVertex.length).toBe(24);
    for (let i = 0; i < m.indices.length; i++) expect(piece.sourceVertex[piece.indices[i]]).toBe(m.indices[i]);
    expect(Array.from(piece.normals!.subarray(0, 3))).toEqual(Array.from(m.normals.subarray(3 * piece.sourceVertex[0], 3 * piece.sourceVertex[0] + 3)));
  });

  it('cuts a large mesh into runs of whole triangles, each piece with only the vertices it uses', () => {
    const m = sphere(20, 10); // 400 triangles
    const pieces = splitIntoPieces([m], 150);
    expect(pieces.map((p) => p.indices.length / 3)).toEqual([150, 150, 100]);
    let k = 0;
    for (const p of pieces) {
      expect(new Set(p.sourceVertex).size).toBe(p.sourceVertex.length);
      expect(Math.max(...p.indices)).toBe(p.sourceVertex.length - 1);
      for (const i of p.indices) {
        expect(p.sourceVertex[i]).toBe(m.indices[k++]);
        expect(Array.from(p.positions.subarray(3 * i, 3 * i + 3))).toEqual(Array.from(m.positions.subarray(3 * p.sourceVertex[i], 3 * p.sourceVertex[i] + 3)));
      }
    }
  });

  it('sizes pieces so 16-bit indices hold their input and output', () => {
    expect(MAX_PIECE_TRIANGLES * 3).toBeLessThanOrEqual(0xffff);
  });

  it('rejects an index past the vertices', () => {
    expect(() => splitIntoPieces([{ positions: new Float32Array(9), indices: new Uint32Array([0, 1, 3]) }])).toThrow(RangeError);
  });
});

describe('joinPieces', () => {
  it('joins piece results per source mesh, mapping xref to source vertices and offsetting indices', () => {
    const a = sphere(8, 4); // 64 triangles
    const b = cube();
    const pieces = splitIntoPieces([a, b], 40);
    expect(pieces.map((p) => p.mesh)).toEqual([0, 0, 1]);
    // An identity "atlas": every piece vertex kept once, with a UV naming it.
    const results = pieces.map((p) => ({
      xref: Array.from(p.sourceVertex, (_, i) => i),
      indices: p.indices,
      uvs: Array.from(p.sourceVertex, (v) => [v, p.mesh]).flat(),
    }));
    const [ja, jb] = joinPieces(2, pieces, results);
    expect(ja.indices.length).toBe(a.indices.length);
    for (let k = 0; k < a.indices.length; k++) expect(ja.xref[ja.indices[k]]).toBe(a.indices[k]);
    for (let v = 0; v < ja.xref.length; v++) expect(ja.uvs[2 * v]).toBe(ja.xref[v]);
    expect(jb.xref.length).toBe(24);
    for (let k = 0; k < b.indices.length; k++) expect(jb.xref[jb.indices[k]]).toBe(b.indices[k]);
  });
});
