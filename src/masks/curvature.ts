import { EDGE_CONCAVE, EDGE_CONVEX, type EdgeClasses, type FaceGeometry } from './dihedral';
import { isDegenerate, type EdgeGraph } from './edge-graph';

/**
 * Mixed Voronoi area around each welded vertex (Meyer, Desbrun, Schröder & Barr 2003, "Discrete differential-geometry
 * operators for triangulated 2-manifolds", fig. 4): the Voronoi share of each non-obtuse triangle, and A/2 or A/4 of an
 * obtuse one. A third of the area instead put an icosphere's valence-5 vertices 14 % off its curvature.
 */
export function vertexAreas(tri: Uint32Array, positions: Float64Array, vertexCount: number, faces: FaceGeometry): Float64Array {
  const area = new Float64Array(vertexCount);
  const corner = [0, 0, 0];
  const dot = [0, 0, 0];
  const len2 = [0, 0, 0]; // squared length of the edge opposite each corner
  for (let t = 0; t < faces.areas.length; t++) {
    const a = faces.areas[t];
    if (isDegenerate(tri, t) || !(a > 0)) continue;
    for (let i = 0; i < 3; i++) corner[i] = tri[t * 3 + i] * 3;
    for (let i = 0; i < 3; i++) {
      const p = corner[i], q = corner[(i + 1) % 3], r = corner[(i + 2) % 3];
      const ux = positions[q] - positions[p], uy = positions[q + 1] - positions[p + 1], uz = positions[q + 2] - positions[p + 2];
      const vx = positions[r] - positions[p], vy = positions[r + 1] - positions[p + 1], vz = positions[r + 2] - positions[p + 2];
      dot[i] = ux * vx + uy * vy + uz * vz;
      const wx = vx - ux, wy = vy - uy, wz = vz - uz;
      len2[i] = wx * wx + wy * wy + wz * wz;
    }
    const obtuse = dot[0] < 0 ? 0 : dot[1] < 0 ? 1 : dot[2] < 0 ? 2 : -1;
    for (let i = 0; i < 3; i++) {
      const v = tri[t * 3 + i];
      if (obtuse >= 0) {
        area[v] += obtuse === i ? a / 2 : a / 4;
      } else {
        // corner i's Voronoi part: (|e_ij|² cot∠k + |e_ik|² cot∠j) / 8, with cot∠x = dot_x / (2A)
        const j = (i + 1) % 3, k = (i + 2) % 3;
        area[v] += (len2[k] * dot[k] + len2[j] * dot[j]) / (16 * a);
      }
    }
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
