// Whether a material's primitives can keep their UVs for one baked texture set: every one has a
// TEXCOORD_0, none is a mesh placed twice, and together they cover no texel twice (uv-overlap.ts:
// a texel holds one surface point's look). Null when they can; otherwise why not (the export then
// generates an atlas, and reports the reason).

import { uvOverlap } from './uv-overlap';

export interface UvLayoutMember {
  uv: Float32Array | null;
  indices: Uint32Array;
  /** Its mesh is placed by more than one node: each placement needs its own texels. */
  shared: boolean;
}

export function uvLayoutProblem(members: readonly UvLayoutMember[]): string | null {
  if (members.some((m) => !m.uv)) return 'no UVs (TEXCOORD_0)';
  if (members.some((m) => m.shared)) return 'a mesh placed more than once';
  // All members' triangles in one list over one UV array: overlaps between them count too.
  const total = members.reduce((n, m) => n + m.uv!.length, 0);
  const uv = new Float32Array(total);
  const indices = new Uint32Array(members.reduce((n, m) => n + m.indices.length, 0));
  let uo = 0;
  let io = 0;
  for (const m of members) {
    uv.set(m.uv!, uo);
    for (let i = 0; i < m.indices.length; i++) indices[io + i] = m.indices[i] + uo / 2;
    uo += m.uv!.length;
    io += m.indices.length;
  }
  const o = uvOverlap(uv, indices);
  if (o.outOfRange > 0) return 'UVs outside [0, 1] (a tiling texture)';
  if (o.overlaps) return `overlapping UVs (${(o.overlapFraction * 100).toFixed(1)} % of the UV area covered twice)`;
  return null;
}
