// Splitting meshes to the size the xatlas WebAssembly build takes (issue 12). The xatlasjs build
// reads input indices as 16-bit and returns its output indices and xref as 16-bit, so one xatlas
// mesh may have at most 65 535 vertices in and out. A piece of at most 21 845 triangles meets both
// (a piece's output has at most 3 vertices per triangle). Larger meshes go in as several pieces of
// consecutive triangles, all packed into the same atlas; a piece boundary is a chart seam.

export const MAX_PIECE_TRIANGLES = Math.floor(0xffff / 3);

export interface AtlasInputMesh {
  positions: Float32Array;
  normals?: Float32Array;
  indices: Uint32Array;
}

/** One xatlas mesh: a run of a source mesh's triangles with its own compact vertex numbering. */
export interface AtlasPiece {
  /** Index of the source mesh. */
  mesh: number;
  positions: Float32Array;
  normals: Float32Array | null;
  indices: Uint16Array;
  /** Source-mesh vertex of each piece vertex. */
  sourceVertex: Uint32Array;
}

/** What xatlas returns for one piece: its new vertices' piece-local origin, new indices and UVs. */
export interface PieceResult {
  xref: ArrayLike<number>;
  indices: ArrayLike<number>;
  uvs: ArrayLike<number>;
}

export interface AtlasOutputMesh {
  /** Original vertex of each new vertex. */
  xref: Uint32Array;
  /** New triangles, in the source triangle order. */
  indices: Uint32Array;
  /** Two per new vertex, in the atlas' [0,1]². */
  uvs: Float32Array;
}

export function splitIntoPieces(meshes: readonly AtlasInputMesh[], maxTriangles = MAX_PIECE_TRIANGLES): AtlasPiece[] {
  const pieces: AtlasPiece[] = [];
  meshes.forEach((mesh, m) => {
    const vertexCount = mesh.positions.length / 3;
    if (mesh.indices.length % 3 !== 0) throw new RangeError(`mesh ${m}: index count ${mesh.indices.length} is not a multiple of 3`);
    if (mesh.normals && mesh.normals.length !== mesh.positions.length) throw new RangeError(`mesh ${m}: normals and positions differ in length`);
    const local = new Int32Array(vertexCount).fill(-1);
    for (let start = 0; start < mesh.indices.length; start += 3 * maxTriangles) {
      const end = Math.min(mesh.indices.length, start + 3 * maxTriangles);
      const sourceVertex: number[] = [];
      const indices = new Uint16Array(end - start);
      for (let i = start; i < end; i++) {
        const v = mesh.indices[i];
        if (v >= vertexCount) throw new RangeError(`mesh ${m}: index ${v} past its ${vertexCount} vertices`);
        if (local[v] < 0) { local[v] = sourceVertex.length; sourceVertex.push(v); }
        indices[i - start] = local[v];
      }
      for (const v of sourceVertex) local[v] = -1;
      const map = Uint32Array.from(sourceVertex);
      pieces.push({
        mesh: m,
        positions: gather3(mesh.positions, map),
        normals: mesh.normals ? gather3(mesh.normals, map) : null,
        indices,
        sourceVertex: map,
      });
    }
  });
  return pieces;
}

/** Joins the pieces' results back into one output mesh per source mesh (pieces in the order splitIntoPieces made them). */
export function joinPieces(meshCount: number, pieces: readonly AtlasPiece[], results: readonly PieceResult[]): AtlasOutputMesh[] {
  const out: AtlasOutputMesh[] = [];
  for (let m = 0; m < meshCount; m++) {
    const mine = pieces.map((p, i) => [p, results[i]] as const).filter(([p]) => p.mesh === m);
    const vertexCount = mine.reduce((n, [, r]) => n + r.xref.length, 0);
    const indexCount = mine.reduce((n, [, r]) => n + r.indices.length, 0);
    const xref = new Uint32Array(vertexCount);
    const indices = new Uint32Array(indexCount);
    const uvs = new Float32Array(vertexCount * 2);
    let vBase = 0;
    let iBase = 0;
    for (const [piece, r] of mine) {
      for (let i = 0; i < r.xref.length; i++) xref[vBase + i] = piece.sourceVertex[r.xref[i]];
      for (let i = 0; i < r.indices.length; i++) indices[iBase + i] = vBase + r.indices[i];
      uvs.set(r.uvs, vBase * 2);
      vBase += r.xref.length;
      iBase += r.indices.length;
    }
    out.push({ xref, indices, uvs });
  }
  return out;
}

function gather3(source: Float32Array, map: Uint32Array): Float32Array {
  const out = new Float32Array(map.length * 3);
  for (let i = 0; i < map.length; i++) {
    const s = map[i] * 3;
    out[3 * i] = source[s];
    out[3 * i + 1] = source[s + 1];
    out[3 * i + 2] = source[s + 2];
  }
  return out;
}
