// The exported primitive's new vertex layout: its triangles (the file's, in the file's corner
// order) with the bake's UV per corner and MikkTSpace tangents, welded back into shared vertices.
// Every other attribute is a function of the file vertex, so an output vertex is identified by
// (file vertex, UV, tangent) and the writer gathers the file's attributes by `fileVertex`.

import type { GenerateTangents } from './mikktspace';

export interface OutputGeometry {
  /** The file vertex each output vertex copies. */
  fileVertex: Uint32Array;
  /** Bake UV (glTF orientation) per output vertex. */
  uv: Float32Array;
  /** MikkTSpace tangent xyzw (glTF handedness) per output vertex. */
  tangents: Float32Array;
  /** Triangle list over the output vertices, in the file's winding. */
  indices: Uint32Array;
}

export interface OutputInput {
  /** The file's triangle list (the asset's, in the file's vertex numbering). */
  triangles: Uint32Array;
  /** The asset swapped corners 1 and 2 of each triangle (its node mirrors): swap them back. */
  flipped: boolean;
  /** Mesh-local positions and normals per file vertex (what the file stores, or computed normals). */
  positions: Float32Array;
  normals: Float32Array;
  /** The bake UV of each corner of `triangles` (2 per corner, in `triangles`' order). */
  cornerUv: Float32Array;
}

export function outputGeometry(input: OutputInput, generateTangents: GenerateTangents): OutputGeometry {
  const { triangles, flipped, positions, normals, cornerUv } = input;
  const corners = triangles.length;
  const order = flipped ? [0, 2, 1] : [0, 1, 2];
  // Unwelded corners in the file's winding: MikkTSpace's input.
  const cornerVertex = new Uint32Array(corners);
  const cp = new Float32Array(corners * 3);
  const cn = new Float32Array(corners * 3);
  const cuv = new Float32Array(corners * 2);
  for (let t = 0; t < corners; t += 3) {
    for (let k = 0; k < 3; k++) {
      const from = t + order[k];
      const c = t + k;
      const v = triangles[from];
      cornerVertex[c] = v;
      cp.set(positions.subarray(v * 3, v * 3 + 3), c * 3);
      cn.set(normals.subarray(v * 3, v * 3 + 3), c * 3);
      cuv[c * 2] = cornerUv[from * 2];
      cuv[c * 2 + 1] = cornerUv[from * 2 + 1];
    }
  }
  const cornerTangents = generateTangents(cp, cn, cuv);
  return weld(cornerVertex, cuv, cornerTangents);
}

/** Merges corners of the same file vertex whose UV and tangent are equal. */
export function weld(cornerVertex: Uint32Array, cornerUv: Float32Array, cornerTangents: Float32Array): OutputGeometry {
  const n = cornerVertex.length;
  const indices = new Uint32Array(n);
  const fileVertex: number[] = [];
  const firstCorner: number[] = [];
  // Output vertices made so far for each file vertex (usually one or two: a seam splits it).
  const byVertex = new Map<number, number[]>();
  const same = (a: number, b: number): boolean =>
    cornerUv[a * 2] === cornerUv[b * 2] &&
    cornerUv[a * 2 + 1] === cornerUv[b * 2 + 1] &&
    cornerTangents[a * 4] === cornerTangents[b * 4] &&
    cornerTangents[a * 4 + 1] === cornerTangents[b * 4 + 1] &&
    cornerTangents[a * 4 + 2] === cornerTangents[b * 4 + 2] &&
    cornerTangents[a * 4 + 3] === cornerTangents[b * 4 + 3];
  for (let c = 0; c < n; c++) {
    const v = cornerVertex[c];
    let list = byVertex.get(v);
    if (!list) byVertex.set(v, (list = []));
    let out = list.find((o) => same(firstCorner[o], c));
    if (out === undefined) {
      out = fileVertex.length;
      fileVertex.push(v);
      firstCorner.push(c);
      list.push(out);
    }
    indices[c] = out;
  }
  const m = fileVertex.length;
  const uv = new Float32Array(m * 2);
  const tangents = new Float32Array(m * 4);
  for (let o = 0; o < m; o++) {
    const c = firstCorner[o];
    uv.set(cornerUv.subarray(c * 2, c * 2 + 2), o * 2);
    tangents.set(cornerTangents.subarray(c * 4, c * 4 + 4), o * 4);
  }
  return { fileVertex: Uint32Array.from(fileVertex), uv, tangents, indices };
}
