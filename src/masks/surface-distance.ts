import type { EdgeGraph, VertexTriangles } from './edge-graph';

/**
 * Multi-source Dijkstra on the welded mesh: distance along the surface from every vertex to the nearest source vertex,
 * stopping at `limit` (vertices farther away get `limit`). Indexed binary heap on typed arrays (decrease-key), no
 * per-vertex objects. Besides the edge step d_v + |uv|, each settled vertex updates the third corner of its triangles
 * whose other corner is settled too with a planar wavefront through the two (the fast-marching triangle update, Kimmel &
 * Sethian 1998, "Computing geodesic paths on manifolds"): edge paths alone zig-zag, up to 41 % long across a grid's
 * unconnected diagonal; with the update a straight feature edge's distance is exact on flat parts whatever the
 * triangulation. Two source corners span a front only along a source edge: a triangle cutting a box corner joins two
 * different feature edges, and the update through it would read the corner diagonal as a source (0.71× too short).
 */
export function boundedSurfaceDistance(
  graph: EdgeGraph,
  lengths: Float64Array,
  tri: Uint32Array,
  positions: Float64Array,
  around: VertexTriangles,
  isSource: Uint8Array,
  isSourceEdge: Uint8Array,
  limit: number,
): Float32Array {
  const n = isSource.length;
  const dist = new Float64Array(n).fill(Infinity);
  const heap = new Uint32Array(n);
  const slot = new Int32Array(n).fill(-1); // position in heap, -1 not queued, -2 settled
  let size = 0;

  const up = (at: number): void => {
    const v = heap[at];
    const d = dist[v];
    while (at > 0) {
      const parent = (at - 1) >> 1;
      const p = heap[parent];
      if (dist[p] <= d) break;
      heap[at] = p;
      slot[p] = at;
      at = parent;
    }
    heap[at] = v;
    slot[v] = at;
  };
  const down = (at: number): void => {
    const v = heap[at];
    const d = dist[v];
    for (;;) {
      let child = at * 2 + 1;
      if (child >= size) break;
      if (child + 1 < size && dist[heap[child + 1]] < dist[heap[child]]) child++;
      const c = heap[child];
      if (dist[c] >= d) break;
      heap[at] = c;
      slot[c] = at;
      at = child;
    }
    heap[at] = v;
    slot[v] = at;
  };

  for (let v = 0; v < n; v++) {
    if (!isSource[v]) continue;
    dist[v] = 0;
    heap[size] = v;
    slot[v] = size++;
  }
  const lower = (u: number, du: number): void => {
    if (du >= dist[u] || du > limit) return;
    dist[u] = du;
    if (slot[u] < 0) {
      heap[size] = u;
      slot[u] = size++;
    }
    up(slot[u]);
  };
  /** planar wavefront through settled corners p, q reaching corner c, if its characteristic crosses the segment pq */
  const throughTriangle = (c: number, p: number, q: number): void => {
    const dp = dist[p], dq = dist[q];
    const P = p * 3, Q = q * 3, C = c * 3;
    const ex = positions[Q] - positions[P], ey = positions[Q + 1] - positions[P + 1], ez = positions[Q + 2] - positions[P + 2];
    const cx = positions[C] - positions[P], cy = positions[C + 1] - positions[P + 1], cz = positions[C + 2] - positions[P + 2];
    const length = Math.sqrt(ex * ex + ey * ey + ez * ez);
    const delta = dq - dp;
    if (!(length > Math.abs(delta))) return;
    const along = (cx * ex + cy * ey + cz * ez) / length; // c's coordinate along pq
    const h2 = cx * cx + cy * cy + cz * cz - along * along; // c's squared distance from the line pq
    if (!(h2 > 0)) return;
    const h = Math.sqrt(h2);
    const gAlong = delta / length; // the unit gradient's components along pq and towards c
    const gAcross = Math.sqrt(1 - gAlong * gAlong);
    const foot = along - (gAlong * h) / gAcross; // where the ray back from c meets the line pq
    if (foot < 0 || foot > length) return;
    lower(c, Math.max(dp + gAlong * along + gAcross * h, dp, dq));
  };
  const { adjStart, adjVertex, adjEdge, edgeOfHalf } = graph;
  while (size > 0) {
    const v = heap[0];
    slot[v] = -2;
    size--;
    if (size > 0) {
      heap[0] = heap[size];
      slot[heap[0]] = 0;
      down(0);
    }
    const dv = dist[v];
    for (let j = adjStart[v]; j < adjStart[v + 1]; j++) {
      const u = adjVertex[j];
      if (slot[u] !== -2) lower(u, dv + lengths[adjEdge[j]]);
    }
    for (let j = around.start[v]; j < around.start[v + 1]; j++) {
      const t = around.triangles[j] * 3;
      const k = tri[t] === v ? 0 : tri[t + 1] === v ? 1 : 2;
      const a = tri[t + ((k + 1) % 3)]; // the corners after v, in order; edge t+i is opposite corner i
      const b = tri[t + ((k + 2) % 3)];
      if (slot[a] === -2 && slot[b] !== -2) {
        if (!(isSource[v] && isSource[a]) || isSourceEdge[edgeOfHalf[t + ((k + 2) % 3)]]) throughTriangle(b, v, a);
      } else if (slot[b] === -2 && slot[a] !== -2) {
        if (!(isSource[v] && isSource[b]) || isSourceEdge[edgeOfHalf[t + ((k + 1) % 3)]]) throughTriangle(a, v, b);
      }
    }
  }
  const out = new Float32Array(n);
  for (let v = 0; v < n; v++) out[v] = dist[v] < limit ? dist[v] : limit;
  return out;
}
