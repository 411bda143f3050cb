/** Test meshes for the mask analysis, generated in code. */
import type { MaskInput } from '../../../src/masks/mesh-analysis';

export interface TestMesh {
  positions: Float32Array;
  indices: Uint32Array;
}

export function withRadius(mesh: TestMesh, radius: number): MaskInput {
  return { positions: mesh.positions, indices: mesh.indices, radius };
}

/** vertex of the torus grid at (i along the tube's ring φ, j around the tube θ), with a seam: (nu+1)×(nv+1) vertices */
export function torusVertex(nv: number, i: number, j: number): number {
  return i * (nv + 1) + j;
}

/**
 * Torus around z with major radius `major`, tube radius `minor`; nu segments around z, nv around the tube; 2·nu·nv
 * triangles. Like a UV-mapped mesh, the seam vertices (i = nu, j = nv) duplicate the first row and column.
 * Wound so that normals point outward.
 */
export function torus(major: number, minor: number, nu: number, nv: number): TestMesh {
  const positions = new Float32Array((nu + 1) * (nv + 1) * 3);
  for (let i = 0; i <= nu; i++) {
    const phi = ((i % nu) / nu) * Math.PI * 2;
    for (let j = 0; j <= nv; j++) {
      const theta = ((j % nv) / nv) * Math.PI * 2;
      const ring = major + minor * Math.cos(theta);
      const at = torusVertex(nv, i, j) * 3;
      positions[at] = ring * Math.cos(phi);
      positions[at + 1] = ring * Math.sin(phi);
      positions[at + 2] = minor * Math.sin(theta);
    }
  }
  const indices = new Uint32Array(nu * nv * 6);
  let k = 0;
  for (let i = 0; i < nu; i++) {
    for (let j = 0; j < nv; j++) {
      const a = torusVertex(nv, i, j), b = torusVertex(nv, i + 1, j), c = torusVertex(nv, i + 1, j + 1), d = torusVertex(nv, i, j + 1);
      indices.set([a, b, c, a, c, d], k);
      k += 6;
    }
  }
  return { positions, indices };
}

/** analytic mean curvature of that torus at tube angle θ (θ = 0 outer equator, π inner) */
export function torusMeanCurvature(major: number, minor: number, theta: number): number {
  return (major + 2 * minor * Math.cos(theta)) / (2 * minor * (major + minor * Math.cos(theta)));
}

/**
 * Icosphere of the given radius: an icosahedron subdivided `levels` times (20·4^levels triangles), shared vertices.
 * Subdivision appends vertices, so vertex v of a coarser level sits at the same place in every finer one.
 */
export function icosphere(radius: number, levels: number): TestMesh {
  const t = (1 + Math.sqrt(5)) / 2;
  const points: number[] = [-1, t, 0, 1, t, 0, -1, -t, 0, 1, -t, 0, 0, -1, t, 0, 1, t, 0, -1, -t, 0, 1, -t, t, 0, -1, t, 0, 1, -t, 0, -1, -t, 0, 1];
  let faces = [0, 11, 5, 0, 5, 1, 0, 1, 7, 0, 7, 10, 0, 10, 11, 1, 5, 9, 5, 11, 4, 11, 10, 2, 10, 7, 6, 7, 1, 8, 3, 9, 4, 3, 4, 2, 3, 2, 6, 3, 6, 8, 3, 8, 9, 4, 9, 5, 2, 4, 11, 6, 2, 10, 8, 6, 7, 9, 8, 1];
  const unit = (at: number): void => {
    const l = Math.hypot(points[at], points[at + 1], points[at + 2]);
    points[at] /= l;
    points[at + 1] /= l;
    points[at + 2] /= l;
  };
  for (let v = 0; v < 12; v++) unit(v * 3);
  for (let level = 0; level < levels; level++) {
    const midpoints = new Map<number, number>();
    const count = points.length / 3;
    const mid = (a: number, b: number): number => {
      const key = a < b ? a * count + b : b * count + a;
      const known = midpoints.get(key);
      if (known !== undefined) return known;
      const v = points.length / 3;
      points.push((points[a * 3] + points[b * 3]) / 2, (points[a * 3 + 1] + points[b * 3 + 1]) / 2, (points[a * 3 + 2] + points[b * 3 + 2]) / 2);
      unit(v * 3);
      midpoints.set(key, v);
      return v;
    };
    const finer: number[] = [];
    for (let f = 0; f < faces.length; f += 3) {
      const a = faces[f], b = faces[f + 1], c = faces[f + 2];
      const ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
      finer.push(a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca);
    }
    faces = finer;
  }
  return { positions: new Float32Array(points.map((p) => p * radius)), indices: new Uint32Array(faces) };
}

/** every triangle gets its own three vertices, as a flat-shaded / split-normal glTF would have */
export function splitPerFace(mesh: TestMesh): TestMesh {
  const positions = new Float32Array(mesh.indices.length * 3);
  for (let k = 0; k < mesh.indices.length; k++) positions.set(mesh.positions.subarray(mesh.indices[k] * 3, mesh.indices[k] * 3 + 3), k * 3);
  return { positions, indices: Uint32Array.from(mesh.indices, (_, k) => k) };
}

/** the same surface with its winding reversed (normals pointing inward) */
export function inverted(mesh: TestMesh): TestMesh {
  const indices = mesh.indices.slice();
  for (let t = 0; t < indices.length; t += 3) [indices[t + 1], indices[t + 2]] = [indices[t + 2], indices[t + 1]];
  return { positions: mesh.positions, indices };
}

/** Khronos glTF-Sample-Models 2.0/Box (Box0.bin): 24 vertices split per face, 12 triangles, a unit cube */
export function khronosBox(): TestMesh {
  return {
    positions: new Float32Array([
      -0.5, -0.5, 0.5, 0.5, -0.5, 0.5, -0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, -0.5, 0.5, -0.5, -0.5, 0.5, 0.5, -0.5, -0.5, -0.5, -0.5, -0.5,
      0.5, 0.5, 0.5, 0.5, -0.5, 0.5, 0.5, 0.5, -0.5, 0.5, -0.5, -0.5, -0.5, 0.5, 0.5, 0.5, 0.5, 0.5, -0.5, 0.5, -0.5, 0.5, 0.5, -0.5,
      -0.5, -0.5, 0.5, -0.5, 0.5, 0.5, -0.5, -0.5, -0.5, -0.5, 0.5, -0.5, -0.5, -0.5, -0.5, -0.5, 0.5, -0.5, 0.5, -0.5, -0.5, 0.5, 0.5, -0.5,
    ]),
    indices: new Uint32Array([0, 1, 2, 3, 2, 1, 4, 5, 6, 7, 6, 5, 8, 9, 10, 11, 10, 9, 12, 13, 14, 15, 14, 13, 16, 17, 18, 19, 18, 17, 20, 21, 22, 23, 22, 21]),
  };
}

/**
 * The outer surface of a union of unit voxels (cells given as [x, y, z] integer triples): every voxel face that borders
 * an empty cell, cut into n×n quads with its own vertices (split per face, like a glTF with flat normals). Shared
 * boundary vertices have bit-identical coordinates (i/n + integer), so the analysis welds them. Outward winding.
 */
export function voxelSolid(cells: Array<[number, number, number]>, n: number): TestMesh {
  const filled = new Set(cells.map((c) => c.join(',')));
  const positions: number[] = [];
  const indices: number[] = [];
  for (const [x, y, z] of cells) {
    for (let axis = 0; axis < 3; axis++) {
      for (const side of [-1, 1]) {
        const neighbour = [x, y, z];
        neighbour[axis] += side;
        if (filled.has(neighbour.join(','))) continue;
        // tangent axes u, v with u × v = side·axis direction, so the face winds outward
        const u = (axis + (side > 0 ? 1 : 2)) % 3;
        const v = (axis + (side > 0 ? 2 : 1)) % 3;
        const base = positions.length / 3;
        for (let i = 0; i <= n; i++) {
          for (let j = 0; j <= n; j++) {
            const p = [x, y, z];
            p[axis] += side > 0 ? 1 : 0;
            p[u] += i / n;
            p[v] += j / n;
            positions.push(p[0], p[1], p[2]);
          }
        }
        for (let i = 0; i < n; i++) {
          for (let j = 0; j < n; j++) {
            const a = base + i * (n + 1) + j, b = base + (i + 1) * (n + 1) + j, c = base + (i + 1) * (n + 1) + j + 1, d = base + i * (n + 1) + j + 1;
            indices.push(a, b, c, a, c, d);
          }
        }
      }
    }
  }
  return { positions: new Float32Array(positions), indices: new Uint32Array(indices) };
}

/** bounding-sphere radius about the centre of the bounding box (what the renderer uses as R) */
export function boundingRadius(mesh: TestMesh): number {
  const min = [Infinity, Infinity, Infinity], max = [-Infinity, -Infinity, -Infinity];
  for (let k = 0; k < mesh.positions.length; k++) {
    min[k % 3] = Math.min(min[k % 3], mesh.positions[k]);
    max[k % 3] = Math.max(max[k % 3], mesh.positions[k]);
  }
  const centre = min.map((m, a) => (m + max[a]) / 2);
  let r = 0;
  for (let k = 0; k < mesh.positions.length; k += 3) {
    r = Math.max(r, Math.hypot(mesh.positions[k] - centre[0], mesh.positions[k + 1] - centre[1], mesh.positions[k + 2] - centre[2]));
  }
  return r;
}

/**
 * A tent over the unit square: z = −slope·|x − y| on an n×n grid whose quads are split along the x = y diagonal, so the
 * ridge is a line of (convex) mesh edges and the perpendicular direction crosses the grid's unconnected diagonals.
 * An open surface, normals up.
 */
export function tent(n: number, slope: number): TestMesh {
  const positions = new Float32Array((n + 1) * (n + 1) * 3);
  for (let i = 0; i <= n; i++) {
    for (let j = 0; j <= n; j++) positions.set([i / n, j / n, -slope * Math.abs(i - j) / n], (i * (n + 1) + j) * 3);
  }
  const indices: number[] = [];
  for (let i = 0; i < n; i++) {
    for (let j = 0; j < n; j++) {
      const a = i * (n + 1) + j, b = (i + 1) * (n + 1) + j, c = (i + 1) * (n + 1) + j + 1, d = i * (n + 1) + j + 1;
      indices.push(a, b, c, a, c, d);
    }
  }
  return { positions, indices: new Uint32Array(indices) };
}
