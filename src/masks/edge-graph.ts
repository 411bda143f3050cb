/**
 * The undirected edges of a welded triangle list, built with CSR buckets keyed on each edge's lower vertex (a sort-based
 * build measured 1.7 s per million triangles against about 0.2 s for this; masks-ibl.md section A).
 * Edge i of a triangle is the one opposite its corner i, from corner (i+1)%3 to corner (i+2)%3 ("half-edge" 3t+i).
 */
export interface EdgeGraph {
  edgeCount: number;
  /** the two welded vertices of each edge (a < b) */
  edgeA: Uint32Array;
  edgeB: Uint32Array;
  /** how many non-degenerate triangles share each edge (1 boundary, 2 manifold, more non-manifold) */
  faceCount: Uint32Array;
  /** the first two half-edges (3t+i) on each edge, -1 if absent */
  half0: Int32Array;
  half1: Int32Array;
  /** edge of every half-edge 3t+i, or -1 for degenerate triangles (two corners welded together) */
  edgeOfHalf: Int32Array;
  /** vertex adjacency over the edges: neighbours of v are adjVertex[adjStart[v] .. adjStart[v+1]) along adjEdge[...] */
  adjStart: Uint32Array;
  adjVertex: Uint32Array;
  adjEdge: Uint32Array;
}

export function buildEdgeGraph(tri: Uint32Array, vertexCount: number): EdgeGraph {
  const triangleCount = tri.length / 3;
  const halfCount = triangleCount * 3;
  const bucketStart = new Uint32Array(vertexCount + 1);
  for (let t = 0; t < triangleCount; t++) {
    const v0 = tri[t * 3], v1 = tri[t * 3 + 1], v2 = tri[t * 3 + 2];
    if (v0 === v1 || v1 === v2 || v0 === v2) continue;
    bucketStart[(v1 < v2 ? v1 : v2) + 1]++;
    bucketStart[(v2 < v0 ? v2 : v0) + 1]++;
    bucketStart[(v0 < v1 ? v0 : v1) + 1]++;
  }
  for (let v = 0; v < vertexCount; v++) bucketStart[v + 1] += bucketStart[v];
  const fill = bucketStart.slice(0, vertexCount);
  const bucketHigh = new Uint32Array(bucketStart[vertexCount]);
  const bucketHalf = new Uint32Array(bucketStart[vertexCount]);
  const put = (a: number, b: number, half: number): void => {
    const at = fill[a < b ? a : b]++;
    bucketHigh[at] = a < b ? b : a;
    bucketHalf[at] = half;
  };
  for (let t = 0; t < triangleCount; t++) {
    const v0 = tri[t * 3], v1 = tri[t * 3 + 1], v2 = tri[t * 3 + 2];
    if (v0 === v1 || v1 === v2 || v0 === v2) continue;
    put(v1, v2, t * 3);
    put(v2, v0, t * 3 + 1);
    put(v0, v1, t * 3 + 2);
  }

  // Within a bucket, the half-edges with the same upper vertex are one edge; `seenIn[hi] === lo + 1` marks "already has
  // an edge in this bucket", so each bucket is one linear pass even around a high-valence fan. A first pass only counts
  // the edges, so the per-edge arrays are allocated at their size (fresh pages are what this build spends most on).
  const seenIn = new Uint32Array(vertexCount);
  let edgeCount = 0;
  for (let lo = 0; lo < vertexCount; lo++) {
    for (let j = bucketStart[lo]; j < bucketStart[lo + 1]; j++) {
      const hi = bucketHigh[j];
      if (seenIn[hi] === lo + 1) continue;
      seenIn[hi] = lo + 1;
      edgeCount++;
    }
  }
  const edgeA = new Uint32Array(edgeCount);
  const edgeB = new Uint32Array(edgeCount);
  const faceCount = new Uint32Array(edgeCount);
  const half0 = new Int32Array(edgeCount).fill(-1);
  const half1 = new Int32Array(edgeCount).fill(-1);
  const edgeOfHalf = new Int32Array(halfCount).fill(-1);
  const edgeOfHigh = new Uint32Array(vertexCount);
  seenIn.fill(0);
  let e = 0;
  for (let lo = 0; lo < vertexCount; lo++) {
    for (let j = bucketStart[lo]; j < bucketStart[lo + 1]; j++) {
      const hi = bucketHigh[j];
      const half = bucketHalf[j];
      let edge: number;
      if (seenIn[hi] === lo + 1) {
        edge = edgeOfHigh[hi];
      } else {
        edge = e++;
        seenIn[hi] = lo + 1;
        edgeOfHigh[hi] = edge;
        edgeA[edge] = lo;
        edgeB[edge] = hi;
      }
      const k = faceCount[edge]++;
      if (k === 0) half0[edge] = half;
      else if (k === 1) half1[edge] = half;
      edgeOfHalf[half] = edge;
    }
  }

  const adjStart = new Uint32Array(vertexCount + 1);
  for (let e = 0; e < edgeCount; e++) {
    adjStart[edgeA[e] + 1]++;
    adjStart[edgeB[e] + 1]++;
  }
  for (let v = 0; v < vertexCount; v++) adjStart[v + 1] += adjStart[v];
  const adjFill = adjStart.slice(0, vertexCount);
  const adjVertex = new Uint32Array(edgeCount * 2);
  const adjEdge = new Uint32Array(edgeCount * 2);
  for (let e = 0; e < edgeCount; e++) {
    const a = edgeA[e];
    const b = edgeB[e];
    adjVertex[adjFill[a]] = b;
    adjEdge[adjFill[a]++] = e;
    adjVertex[adjFill[b]] = a;
    adjEdge[adjFill[b]++] = e;
  }
  return {
    edgeCount,
    edgeA,
    edgeB,
    faceCount,
    half0,
    half1,
    edgeOfHalf,
    adjStart,
    adjVertex,
    adjEdge,
  };
}

/** length of every edge, in model units */
export function edgeLengths(graph: EdgeGraph, positions: Float64Array): Float64Array {
  const lengths = new Float64Array(graph.edgeCount);
  for (let e = 0; e < graph.edgeCount; e++) {
    const a = graph.edgeA[e] * 3;
    const b = graph.edgeB[e] * 3;
    const dx = positions[b] - positions[a], dy = positions[b + 1] - positions[a + 1], dz = positions[b + 2] - positions[a + 2];
    lengths[e] = Math.sqrt(dx * dx + dy * dy + dz * dz);
  }
  return lengths;
}

/** the non-degenerate triangles around each welded vertex: triangles[start[v] .. start[v+1]) */
export interface VertexTriangles {
  start: Uint32Array;
  triangles: Uint32Array;
}

export function vertexTriangles(tri: Uint32Array, vertexCount: number): VertexTriangles {
  const triangleCount = tri.length / 3;
  const start = new Uint32Array(vertexCount + 1);
  const degenerate = (t: number): boolean => tri[t * 3] === tri[t * 3 + 1] || tri[t * 3 + 1] === tri[t * 3 + 2] || tri[t * 3] === tri[t * 3 + 2];
  for (let t = 0; t < triangleCount; t++) {
    if (degenerate(t)) continue;
    start[tri[t * 3] + 1]++;
    start[tri[t * 3 + 1] + 1]++;
    start[tri[t * 3 + 2] + 1]++;
  }
  for (let v = 0; v < vertexCount; v++) start[v + 1] += start[v];
  const fill = start.slice(0, vertexCount);
  const triangles = new Uint32Array(start[vertexCount]);
  for (let t = 0; t < triangleCount; t++) {
    if (degenerate(t)) continue;
    triangles[fill[tri[t * 3]]++] = t;
    triangles[fill[tri[t * 3 + 1]]++] = t;
    triangles[fill[tri[t * 3 + 2]]++] = t;
  }
  return { start, triangles };
}
