import type { EdgeGraph } from './edge-graph';

/**
 * Multi-source Dijkstra along the welded edge graph: distance from every vertex to the nearest source vertex, stopping at
 * `limit` (vertices farther away get `limit`). Indexed binary heap on typed arrays (decrease-key), no per-vertex objects.
 * Edge-graph paths zig-zag, so distances away from the sources run a few percent long; the per-corner exact distances
 * cover the triangles that own a feature edge.
 */
export function boundedSurfaceDistance(graph: EdgeGraph, lengths: Float64Array, isSource: Uint8Array, limit: number): Float32Array {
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
  const { adjStart, adjVertex, adjEdge } = graph;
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
      if (slot[u] === -2) continue;
      const du = dv + lengths[adjEdge[j]];
      if (du >= dist[u] || du > limit) continue;
      dist[u] = du;
      if (slot[u] < 0) {
        heap[size] = u;
        slot[u] = size++;
      }
      up(slot[u]);
    }
  }
  const out = new Float32Array(n);
  for (let v = 0; v < n; v++) out[v] = dist[v] < limit ? dist[v] : limit;
  return out;
}
