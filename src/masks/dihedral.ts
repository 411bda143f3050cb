import type { EdgeGraph } from './edge-graph';

/** Edge classes (compare with these, not with bare numbers). */
export const EDGE_SMOOTH = 0;
export const EDGE_CONVEX = 1;
export const EDGE_CONCAVE = 2;
/** one face only: an open boundary, not a feature (there is no second face to bend against) */
export const EDGE_BOUNDARY = 3;
/** three or more faces, or two faces wound against each other: the dihedral angle has no meaning, so not a feature */
export const EDGE_NON_MANIFOLD = 4;

export interface FaceGeometry {
  /** unit normal per triangle (zero for a zero-area triangle) */
  normals: Float64Array;
  /** area per triangle, in model units² */
  areas: Float64Array;
}

export function faceGeometry(tri: Uint32Array, positions: Float64Array): FaceGeometry {
  const triangleCount = tri.length / 3;
  const normals = new Float64Array(triangleCount * 3);
  const areas = new Float64Array(triangleCount);
  for (let t = 0; t < triangleCount; t++) {
    const a = tri[t * 3] * 3;
    const b = tri[t * 3 + 1] * 3;
    const c = tri[t * 3 + 2] * 3;
    const ux = positions[b] - positions[a], uy = positions[b + 1] - positions[a + 1], uz = positions[b + 2] - positions[a + 2];
    const vx = positions[c] - positions[a], vy = positions[c + 1] - positions[a + 1], vz = positions[c + 2] - positions[a + 2];
    const nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
    const len = Math.sqrt(nx * nx + ny * ny + nz * nz); // not Math.hypot: several times slower in V8
    areas[t] = len / 2;
    if (len > 0) {
      normals[t * 3] = nx / len;
      normals[t * 3 + 1] = ny / len;
      normals[t * 3 + 2] = nz / len;
    }
  }
  return { normals, areas };
}

export interface EdgeClasses {
  /** EDGE_* per edge */
  edgeClass: Uint8Array;
  /** signed dihedral angle per edge in radians: positive convex, negative concave, 0 for boundary / non-manifold */
  beta: Float64Array;
  convex: number;
  concave: number;
  boundary: number;
  nonManifold: number;
}

/**
 * Signed dihedral angle per interior edge from the two face normals, with atan2(|n1×n2|, n1·n2) (acos drifts at small
 * angles: 1.573 instead of 1.607 at 1M triangles, masks-ibl.md). Concave when the far corner of the second face lies
 * above the first face's plane. Feature edge when |β| > featureAngle (Blender's auto-smooth).
 */
export function classifyEdges(tri: Uint32Array, positions: Float64Array, graph: EdgeGraph, faces: FaceGeometry, featureAngle: number): EdgeClasses {
  const { edgeCount, faceCount, half0, half1, edgeA } = graph;
  const { normals } = faces;
  const edgeClass = new Uint8Array(edgeCount);
  const beta = new Float64Array(edgeCount);
  let convex = 0, concave = 0, boundary = 0, nonManifold = 0;
  for (let e = 0; e < edgeCount; e++) {
    if (faceCount[e] === 1) {
      edgeClass[e] = EDGE_BOUNDARY;
      boundary++;
      continue;
    }
    const h0 = half0[e];
    const h1 = half1[e];
    const t0 = (h0 / 3) | 0, i0 = h0 - t0 * 3;
    const t1 = (h1 / 3) | 0, i1 = h1 - t1 * 3;
    // consistently wound neighbours traverse the shared edge in opposite directions
    const from0 = tri[t0 * 3 + ((i0 + 1) % 3)];
    const from1 = tri[t1 * 3 + ((i1 + 1) % 3)];
    if (faceCount[e] !== 2 || from0 === from1) {
      edgeClass[e] = EDGE_NON_MANIFOLD;
      nonManifold++;
      continue;
    }
    const n0x = normals[t0 * 3], n0y = normals[t0 * 3 + 1], n0z = normals[t0 * 3 + 2];
    const n1x = normals[t1 * 3], n1y = normals[t1 * 3 + 1], n1z = normals[t1 * 3 + 2];
    const cx = n0y * n1z - n0z * n1y, cy = n0z * n1x - n0x * n1z, cz = n0x * n1y - n0y * n1x;
    const angle = Math.atan2(Math.sqrt(cx * cx + cy * cy + cz * cz), n0x * n1x + n0y * n1y + n0z * n1z);
    const far = tri[t1 * 3 + i1] * 3;
    const a = edgeA[e] * 3;
    const above = n0x * (positions[far] - positions[a]) + n0y * (positions[far + 1] - positions[a + 1]) + n0z * (positions[far + 2] - positions[a + 2]);
    const signed = above > 0 ? -angle : angle;
    beta[e] = signed;
    if (angle > featureAngle) {
      if (signed > 0) {
        edgeClass[e] = EDGE_CONVEX;
        convex++;
      } else {
        edgeClass[e] = EDGE_CONCAVE;
        concave++;
      }
    } else {
      edgeClass[e] = EDGE_SMOOTH;
    }
  }
  return { edgeClass, beta, convex, concave, boundary, nonManifold };
}
