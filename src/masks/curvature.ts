import { EDGE_CONCAVE, EDGE_CONVEX, type EdgeClasses, type FaceGeometry } from './dihedral';
import type { EdgeGraph } from './edge-graph';

/**
 * Mixed Voronoi area around each welded vertex (Meyer, Desbrun, Schröder & Barr 2003, "Discrete differential-geometry
 * operators for triangulated 2-manifolds", fig. 4): the Voronoi share of each non-obtuse triangle, and A/2 or A/4 of an
 * obtuse one. A third of the area instead put an icosphere's valence-5 vertices 14 % off its curvature.
 */
export function vertexAreas(tri: Uint32Array, positions: Float64Array, vertexCount: number, faces: FaceGeometry): Float64Array {
  const area = new Float64Array(vertexCount);
  for (let t = 0; t < faces.areas.length; t++) {
    const a = faces.areas[t];
    const i0 = tri[t * 3], i1 = tri[t * 3 + 1], i2 = tri[t * 3 + 2];
    if (i0 === i1 || i1 === i2 || i0 === i2 || !(a > 0)) continue;
    const p0 = i0 * 3, p1 = i1 * 3, p2 = i2 * 3;
    // edge vectors e0 = p2 − p1 (opposite corner 0), e1 = p0 − p2, e2 = p1 − p0
    const e0x = positions[p2] - positions[p1], e0y = positions[p2 + 1] - positions[p1 + 1], e0z = positions[p2 + 2] - positions[p1 + 2];
    const e1x = positions[p0] - positions[p2], e1y = positions[p0 + 1] - positions[p2 + 1], e1z = positions[p0 + 2] - positions[p2 + 2];
    const e2x = positions[p1] - positions[p0], e2y = positions[p1 + 1] - positions[p0 + 1], e2z = positions[p1 + 2] - positions[p0 + 2];
    // dot of the two edges leaving each corner (cos of its angle times their lengths)
    const d0 = -(e2x * e1x + e2y * e1y + e2z * e1z);
    const d1 = -(e0x * e2x + e0y * e2y + e0z * e2z);
    const d2 = -(e1x * e0x + e1y * e0y + e1z * e0z);
    if (d0 < 0 || d1 < 0 || d2 < 0) {
      area[i0] += d0 < 0 ? a / 2 : a / 4;
      area[i1] += d1 < 0 ? a / 2 : a / 4;
      area[i2] += d2 < 0 ? a / 2 : a / 4;
      continue;
    }
    // Voronoi part of corner i: (|e_j|² cot∠j + |e_k|² cot∠k) / 8 with cot∠x = d_x / (2A)
    const l0 = e0x * e0x + e0y * e0y + e0z * e0z, l1 = e1x * e1x + e1y * e1y + e1z * e1z, l2 = e2x * e2x + e2y * e2y + e2z * e2z;
    const k = 1 / (16 * a);
    area[i0] += (l1 * d1 + l2 * d2) * k;
    area[i1] += (l2 * d2 + l0 * d0) * k;
    area[i2] += (l0 * d0 + l1 * d1) * k;
  }
  return area;
}

function isFeature(edgeClass: number): boolean {
  return edgeClass === EDGE_CONVEX || edgeClass === EDGE_CONCAVE;
}

/**
 * Discrete mean curvature per vertex from the dihedral angles of its non-feature edges:
 * H_v = Σ_e β_e·|e| / (4·A_v), A_v the mixed area (the integral of H over an edge's hinge is β|e|/2, half of it to each end; Polthier 2002,
 * "Polyhedral surfaces of constant mean curvature"; measured within 0.1 % of a torus' analytic H in masks-ibl.md).
 * Feature edges are left out: their bend is a crease, carried by the feature-edge distances instead.
 */
export function meanCurvature(graph: EdgeGraph, classes: EdgeClasses, lengths: Float64Array, area: Float64Array): Float64Array {
  const h = new Float64Array(area.length);
  for (let e = 0; e < graph.edgeCount; e++) {
    if (isFeature(classes.edgeClass[e])) continue;
    const bend = classes.beta[e] * lengths[e];
    h[graph.edgeA[e]] += bend;
    h[graph.edgeB[e]] += bend;
  }
  for (let v = 0; v < h.length; v++) h[v] = area[v] > 0 ? h[v] / (4 * area[v]) : 0;
  return h;
}

/** most smoothing passes, so a very dense mesh with a large radius stays bounded in time */
export const MAX_SMOOTHING_PASSES = 64;

export interface Smoothing {
  passes: number;
  /** how far each pass moves a value towards its neighbours' mean (1 = all the way) */
  strength: number;
}

/**
 * How much neighbour averaging blurs to about `radius` (model units): each full pass spreads a value by about one mean
 * edge length ℓ like a random walk, so k passes reach ℓ√k, hence k ≈ (radius/ℓ)². On a coarse mesh (ℓ > radius) one
 * partial pass of strength (radius/ℓ)² does the same, instead of blurring a whole edge length (that biased the torus'
 * inner-equator H by 1 % at 16k triangles). Keeps the blur a fixed size in units of R whatever the mesh density.
 */
export function smoothingFor(radius: number, lengths: Float64Array): Smoothing {
  if (!(radius > 0) || lengths.length === 0) return { passes: 0, strength: 0 };
  let sum = 0;
  for (let e = 0; e < lengths.length; e++) sum += lengths[e];
  const mean = sum / lengths.length;
  if (!(mean > 0)) return { passes: 0, strength: 0 };
  const fullPasses = (radius / mean) ** 2;
  const passes = Math.min(MAX_SMOOTHING_PASSES, Math.max(1, Math.ceil(fullPasses - 1e-9)));
  return { passes, strength: Math.min(1, fullPasses / passes) };
}

/** area-weighted averaging of a vertex field over its neighbours along non-feature edges, in Jacobi passes */
export function smoothOverEdges(field: Float64Array, area: Float64Array, graph: EdgeGraph, classes: EdgeClasses, smoothing: Smoothing): Float64Array {
  const { passes, strength } = smoothing;
  if (passes <= 0 || strength <= 0) return field;
  const vertexCount = field.length;
  // the neighbours along non-feature edges, once, and each vertex's total weight (the areas do not change between passes)
  const { adjStart, adjVertex, adjEdge } = graph;
  const { edgeClass } = classes;
  const start = new Uint32Array(vertexCount + 1);
  const neighbour = new Uint32Array(adjVertex.length);
  const weight = new Float64Array(vertexCount);
  let m = 0;
  for (let v = 0; v < vertexCount; v++) {
    start[v] = m;
    let w = area[v];
    for (let j = adjStart[v]; j < adjStart[v + 1]; j++) {
      if (isFeature(edgeClass[adjEdge[j]])) continue;
      const u = adjVertex[j];
      neighbour[m++] = u;
      w += area[u];
    }
    weight[v] = w;
  }
  start[vertexCount] = m;
  // work on area-weighted values so a pass is one sum per vertex; ping-pong between two buffers
  let current = new Float64Array(vertexCount);
  let next = new Float64Array(vertexCount);
  for (let v = 0; v < vertexCount; v++) current[v] = area[v] * field[v];
  for (let pass = 0; pass < passes; pass++) {
    for (let v = 0; v < vertexCount; v++) {
      let sum = current[v];
      for (let j = start[v]; j < start[v + 1]; j++) sum += current[neighbour[j]];
      next[v] = weight[v] > 0 ? current[v] + strength * ((area[v] * sum) / weight[v] - current[v]) : current[v];
    }
    const previous = current;
    current = next;
    next = previous;
  }
  const out = new Float64Array(vertexCount);
  for (let v = 0; v < vertexCount; v++) out[v] = area[v] > 0 ? current[v] / area[v] : field[v];
  return out;
}
