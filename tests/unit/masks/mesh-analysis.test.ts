import { describe, expect, it } from 'vitest';
import { analyseMesh, FAR, type MaskGeometry } from '../../../src/masks/mesh-analysis';
import {
  boundingRadius, icosphere, inverted, khronosBox, splitPerFace, tent, torus, torusMeanCurvature, torusVertex, voxelSolid, withRadius, type TestMesh,
} from './meshes';

const MAJOR = 1;
const MINOR = 0.4;
const TORUS_R = MAJOR + MINOR; // bounding-sphere radius
const W = 0.02; // default wear width, units of R

const CONVEX = 0;
const CONCAVE = 1;
const CURVATURE = 2;

/**
 * What the shader will compute at barycentric `bary` of output triangle t: min(interpolated vertex distance,
 * interpolated per-corner distance to each own edge), in units of R.
 */
function distanceAt(g: MaskGeometry, t: number, bary: [number, number, number], which: typeof CONVEX | typeof CONCAVE): number {
  const corners = which === CONVEX ? g.convexEdges : g.concaveEdges;
  let vertex = 0;
  const own = [0, 0, 0];
  for (let k = 0; k < 3; k++) {
    const v = g.indices[t * 3 + k];
    vertex += bary[k] * g.vertexMasks[v * 3 + which];
    for (let i = 0; i < 3; i++) own[i] += bary[k] * corners[v * 3 + i];
  }
  return Math.min(vertex, ...own);
}

function scaled(mesh: TestMesh, s: number): TestMesh {
  return { positions: mesh.positions.map((p) => p * s), indices: mesh.indices };
}

function maxRelativeError(values: number[], expected: number): number {
  return Math.max(...values.map((v) => Math.abs(v / expected - 1)));
}

describe('analyseMesh: torus mean curvature', () => {
  for (const [nu, nv, label] of [[64, 64, '8k'], [512, 256, '262k']] as const) {
    it(`is within 1 % of the analytic H on the outer and inner equator at ${label} triangles (seams welded)`, () => {
      const mesh = torus(MAJOR, MINOR, nu, nv);
      const g = analyseMesh(withRadius(mesh, TORUS_R));
      expect(g.stats.triangles).toBe(2 * nu * nv);
      expect(g.stats.weldedVertices).toBe(nu * nv); // the seam rows and columns weld away
      expect(g.stats.boundaryEdges).toBe(0);
      expect(g.stats.convexEdges + g.stats.concaveEdges).toBe(0);
      const h = (j: number): number[] => Array.from({ length: nu + 1 }, (_, i) => g.vertexMasks[torusVertex(nv, i, j) * 3 + CURVATURE] / TORUS_R);
      expect(maxRelativeError(h(0), torusMeanCurvature(MAJOR, MINOR, 0))).toBeLessThan(0.01);
      expect(maxRelativeError(h(nv / 2), torusMeanCurvature(MAJOR, MINOR, Math.PI))).toBeLessThan(0.01);
    });
  }

  it('gives negative c where the surface is concave: the inner equator of a fat torus, an inside-out sphere', () => {
    const fat = analyseMesh(withRadius(torus(1, 0.8, 128, 64), 1.8));
    const inner = fat.vertexMasks[torusVertex(64, 5, 32) * 3 + CURVATURE] / 1.8;
    expect(inner).toBeLessThan(0);
    expect(inner / torusMeanCurvature(1, 0.8, Math.PI) - 1).toBeLessThan(0.03);
    const inside = analyseMesh(withRadius(inverted(icosphere(1, 4)), 1));
    for (let v = 0; v < inside.stats.inputVertices; v++) expect(inside.vertexMasks[v * 3 + CURVATURE]).toBeCloseTo(-1, 1);
  });

  it('c = R·H does not depend on the mesh density: 20k and 320k triangles agree within 2 %', () => {
    const coarse = analyseMesh(withRadius(torus(MAJOR, MINOR, 128, 80), TORUS_R));
    const fine = analyseMesh(withRadius(torus(MAJOR, MINOR, 512, 320), TORUS_R));
    expect(coarse.stats.triangles).toBe(20480);
    expect(fine.stats.triangles).toBe(327680);
    let worst = 0;
    for (let i = 0; i < 128; i++) {
      for (let j = 0; j < 80; j++) {
        const c = coarse.vertexMasks[torusVertex(80, i, j) * 3 + CURVATURE];
        const f = fine.vertexMasks[torusVertex(320, 4 * i, 4 * j) * 3 + CURVATURE];
        worst = Math.max(worst, Math.abs(c / f - 1));
      }
    }
    expect(worst).toBeLessThan(0.02);
  });
});

describe('analyseMesh: scale and split normals', () => {
  it('gives the same masks for the same sphere at radius 1 and radius 100', () => {
    const unit = icosphere(1, 4);
    const a = analyseMesh(withRadius(unit, 1));
    const b = analyseMesh(withRadius(scaled(unit, 100), 100));
    expect(b.vertexMasks.length).toBe(a.vertexMasks.length);
    for (let k = 0; k < a.vertexMasks.length; k++) expect(Math.abs(a.vertexMasks[k] - b.vertexMasks[k])).toBeLessThan(1e-4);
    expect(a.vertexMasks[CURVATURE]).toBeCloseTo(1, 2);
  });

  it('gives the same masks and per-corner data for a solid with feature edges at scale 1 and 100', () => {
    const solid = voxelSolid([[0, 0, 0], [1, 0, 0], [0, 1, 0]], 4);
    const r = boundingRadius(solid);
    const options = { wearWidth: 0.1 };
    const a = analyseMesh(withRadius(solid, r), options);
    const b = analyseMesh(withRadius(scaled(solid, 100), 100 * r), options);
    expect(Array.from(b.indices)).toEqual(Array.from(a.indices));
    for (const key of ['vertexMasks', 'convexEdges', 'concaveEdges'] as const) {
      for (let k = 0; k < a[key].length; k++) expect(Math.abs(a[key][k] - b[key][k])).toBeLessThan(1e-4);
    }
  });

  it('split normals do not change the result: a per-face-vertex icosphere matches the welded one within 1e-3', () => {
    const welded = icosphere(1, 4);
    const split = splitPerFace(welded);
    const a = analyseMesh(withRadius(welded, 1));
    const b = analyseMesh(withRadius(split, 1));
    expect(b.stats.inputVertices).toBe(welded.indices.length);
    expect(b.stats.weldedVertices).toBe(a.stats.weldedVertices);
    for (let k = 0; k < welded.indices.length; k++) {
      const v = welded.indices[k]; // split vertex k sits where welded vertex v does
      for (let m = 0; m < 3; m++) expect(Math.abs(b.vertexMasks[k * 3 + m] - a.vertexMasks[v * 3 + m])).toBeLessThan(1e-3);
    }
  });
});

describe('analyseMesh: the Khronos Box (24 vertices, 12 triangles)', () => {
  const box = khronosBox();
  const g = analyseMesh(withRadius(box, Math.sqrt(0.75)));

  it('welds 24 vertices to 8 and finds the 12 cube edges convex, no concave ones, no boundary', () => {
    expect(g.stats.inputVertices).toBe(24);
    expect(g.stats.weldedVertices).toBe(8);
    expect(g.stats.convexEdges).toBe(12);
    expect(g.stats.concaveEdges).toBe(0);
    expect(g.stats.boundaryEdges).toBe(0);
    expect(g.concaveEdges.every((d) => d === FAR)).toBe(true);
  });

  it('duplicates every triangle and keeps the first 24 output vertices as the input ones', () => {
    expect(g.stats.duplicatedTriangles).toBe(12);
    expect(g.source.length).toBe(24 + 36);
    for (let i = 0; i < 24; i++) expect(g.source[i]).toBe(i);
    for (let k = 0; k < 36; k++) {
      expect(g.indices[k]).toBe(24 + k);
      expect(g.source[24 + k]).toBe(box.indices[k]);
    }
  });

  it('marks only the cube edges, not the face diagonals, in the per-corner data', () => {
    for (let t = 0; t < 12; t++) {
      for (let i = 0; i < 3; i++) {
        const a = box.positions.subarray(box.indices[t * 3 + ((i + 1) % 3)] * 3).slice(0, 3);
        const b = box.positions.subarray(box.indices[t * 3 + ((i + 2) % 3)] * 3).slice(0, 3);
        const differing = [0, 1, 2].filter((axis) => a[axis] !== b[axis]).length;
        const isCubeEdge = differing === 1;
        const corner0 = g.convexEdges[g.indices[t * 3] * 3 + i];
        if (isCubeEdge) expect(corner0).toBeLessThan(FAR);
        else expect(corner0).toBe(FAR);
      }
    }
  });

  it('reads ≥ w at every face centre and 0 at every edge midpoint', () => {
    for (let t = 0; t < 12; t++) {
      // the face centre is the midpoint of the diagonal, the edge opposite the triangle's right-angle corner
      const diagonal = [0, 1, 2].find((i) => g.convexEdges[g.indices[t * 3] * 3 + i] === FAR)!;
      const centre: [number, number, number] = [0.5, 0.5, 0.5];
      centre[diagonal] = 0;
      expect(distanceAt(g, t, centre, CONVEX)).toBeGreaterThanOrEqual(W);
      // the vertex distances there are the 3w clamp; the own edges alone give the exact half side
      expect(distanceAt(g, t, centre, CONVEX)).toBeCloseTo(3 * W, 6);
      const own = [0, 1, 2].map((i) => [0, 1, 2].reduce((sum, k) => sum + centre[k] * g.convexEdges[g.indices[t * 3 + k] * 3 + i], 0));
      expect(Math.min(...own)).toBeCloseTo(0.5 / Math.sqrt(0.75), 5);
      for (let i = 0; i < 3; i++) {
        if (i === diagonal) continue;
        const midpoint: [number, number, number] = [0.5, 0.5, 0.5];
        midpoint[i] = 0;
        expect(distanceAt(g, t, midpoint, CONVEX)).toBeCloseTo(0, 6);
      }
      expect(distanceAt(g, t, centre, CONCAVE)).toBeCloseTo(3 * W, 6); // no concave edge: the clamp
    }
  });
});

describe('analyseMesh: dense solids', () => {
  it('a 16×16-subdivided cube: face interiors ≥ w, edges 0, distance at triangle centres close to the true one', () => {
    const n = 16;
    const cube = voxelSolid([[0, 0, 0]], n);
    const r = Math.sqrt(0.75);
    const g = analyseMesh(withRadius(cube, r));
    expect(g.stats.weldedVertices).toBe(6 * n * n + 2);
    expect(g.stats.convexEdges).toBe(12 * n);
    expect(g.stats.concaveEdges).toBe(0);
    const cell = 1 / n / r;
    let offByMoreThanAQuarterCell = 0;
    for (let t = 0; t < g.indices.length / 3; t++) {
      const d = distanceAt(g, t, [1 / 3, 1 / 3, 1 / 3], CONVEX);
      let minDistance = Infinity; // true distance of the triangle's centroid to the nearest cube edge, units of R
      const c = [0, 0, 0];
      for (let k = 0; k < 3; k++) for (let a = 0; a < 3; a++) c[a] += cube.positions[g.source[g.indices[t * 3 + k]] * 3 + a] / 3;
      const onFace = c.findIndex((x) => x === 0 || x === 1);
      for (let a = 0; a < 3; a++) if (a !== onFace) minDistance = Math.min(minDistance, c[a], 1 - c[a]);
      minDistance /= r;
      if (minDistance >= 3 * W) expect(d).toBeGreaterThanOrEqual(3 * W - 1e-6);
      else {
        expect(Math.abs(d - minDistance)).toBeLessThan(cell);
        if (Math.abs(d - minDistance) > cell / 4) offByMoreThanAQuarterCell++;
      }
    }
    // only the triangles that cut a cube corner, spanning two feature edges they do not own, read low (by < 1 cell)
    expect(offByMoreThanAQuarterCell).toBeLessThanOrEqual(8 * 3);
    // an edge midpoint: the edge x = 0.5, y = 0, z = 0 belongs to some triangle as a feature edge; exact 0 there
    expect(Math.min(...Array.from({ length: g.indices.length / 3 }, (_, t) => distanceAt(g, t, [0, 0.5, 0.5], CONVEX)))).toBeCloseTo(0, 6);
  });

  it('an L-shaped solid has its concave feature edge where expected and concave distances that grow away from it', () => {
    const n = 8;
    const solid = voxelSolid([[0, 0, 0], [1, 0, 0], [0, 1, 0]], n);
    const r = boundingRadius(solid);
    const wearWidth = 0.2; // 3w·R reaches about 1 unit, across a whole face
    const g = analyseMesh(withRadius(solid, r), { wearWidth });
    expect(g.stats.concaveEdges).toBe(n); // the inner corner x = 1, y = 1, 0 ≤ z ≤ 1
    expect(g.stats.boundaryEdges).toBe(0);
    expect(g.stats.nonManifoldEdges).toBe(0);
    // walk along the top of cell (1,0,0): y = 1, z = 0.5, x from 1 (the concave edge) to 2 (a convex edge)
    const along: number[] = [];
    for (let i = 0; i <= n; i++) {
      const x = 1 + i / n;
      const v = [...Array(g.stats.inputVertices).keys()].find((q) => solid.positions[q * 3] === x && solid.positions[q * 3 + 1] === 1 && solid.positions[q * 3 + 2] === 0.5);
      expect(v).toBeDefined();
      along.push(g.vertexMasks[v! * 3 + CONCAVE]);
      expect(g.vertexMasks[v! * 3 + CONCAVE]).toBeCloseTo(Math.min(3 * wearWidth, (x - 1) / r), 5);
    }
    expect(along[0]).toBe(0);
    for (let i = 1; i < along.length; i++) expect(along[i]).toBeGreaterThan(along[i - 1]);
    // convex distance on that walk falls towards the convex edge at x = 2
    const last = [...Array(g.stats.inputVertices).keys()].find((q) => solid.positions[q * 3] === 2 - 1 / n && solid.positions[q * 3 + 1] === 1 && solid.positions[q * 3 + 2] === 0.5)!;
    expect(g.vertexMasks[last * 3 + CONVEX]).toBeCloseTo(1 / n / r, 5);
    // flat faces: no curvature at all (the bends are all in feature edges)
    for (let v = 0; v < g.stats.inputVertices; v++) expect(Math.abs(g.vertexMasks[v * 3 + CURVATURE])).toBeLessThan(1e-9);
  });

  it('distances from an oblique ridge are the true surface distances, not zig-zag edge paths (within 2 %)', () => {
    const n = 32;
    const mesh = tent(n, 1);
    const r = boundingRadius(mesh);
    const g = analyseMesh(withRadius(mesh, r), { wearWidth: 1 });
    expect(g.stats.convexEdges).toBe(n);
    let worst = 0;
    for (let v = 0; v < g.stats.inputVertices; v++) {
      const [x, y, z] = mesh.positions.subarray(v * 3, v * 3 + 3);
      const along = (x + y) / 2; // foot on the ridge (t, t, 0)
      const truth = Math.hypot(x - along, y - along, z) / r;
      if (truth === 0) expect(g.vertexMasks[v * 3 + CONVEX]).toBe(0);
      else worst = Math.max(worst, Math.abs(g.vertexMasks[v * 3 + CONVEX] / truth - 1));
    }
    expect(worst).toBeLessThan(0.02); // edge paths alone read 15 % long here
  });

  it('an open surface: boundary edges are counted and are not features', () => {
    const sheet = voxelSolid([[0, 0, 0]], 4);
    const top = { positions: sheet.positions, indices: sheet.indices.slice(0, 4 * 4 * 6) }; // one face only
    const g = analyseMesh(withRadius(top, 1));
    expect(g.stats.boundaryEdges).toBe(16);
    expect(g.stats.convexEdges + g.stats.concaveEdges).toBe(0);
    expect(g.stats.duplicatedTriangles).toBe(0);
  });

  it('non-manifold, inconsistently wound and degenerate triangles: counted, never features, no NaN', () => {
    // three fins on the edge (0,1), one of them wound against its neighbour, plus a triangle with two corners welded together
    const positions = new Float32Array([0, 0, 0, 1, 0, 0, 0.5, 1, 0, 0.5, -1, 0.2, 0.5, 0, 1, 1e-9, 0, 0]);
    const indices = new Uint32Array([0, 1, 2, 1, 0, 3, 0, 1, 4, 0, 5, 1]);
    const g = analyseMesh({ positions, indices, radius: 1 });
    expect(g.stats.weldedVertices).toBe(5); // vertex 5 is within the weld quantum (1e-6·R) of vertex 0
    expect(g.stats.nonManifoldEdges).toBe(1);
    expect(g.stats.convexEdges + g.stats.concaveEdges).toBe(0);
    expect(g.stats.duplicatedTriangles).toBe(0);
    expect(Array.from(g.vertexMasks).every(Number.isFinite)).toBe(true);
    // two faces wound against each other across a sharp fold: not a feature either
    const fold = analyseMesh({ positions: new Float32Array([0, 0, 0, 1, 0, 0, 0.5, 1, 0, 0.5, 0, 1]), indices: new Uint32Array([0, 1, 2, 0, 1, 3]), radius: 1 });
    expect(fold.stats.nonManifoldEdges).toBe(1);
    expect(fold.stats.convexEdges + fold.stats.concaveEdges).toBe(0);
  });

  it('rejects indices out of range and a non-positive radius', () => {
    expect(() => analyseMesh({ positions: new Float32Array(9), indices: new Uint32Array([0, 1, 3]), radius: 1 })).toThrow(/out of range/);
    expect(() => analyseMesh({ positions: new Float32Array(9), indices: new Uint32Array([0, 1, 2]), radius: 0 })).toThrow(/radius/);
  });

  it('runs on a 1M-triangle torus (time reported, not asserted)', () => {
    const mesh = torus(MAJOR, MINOR, 1024, 512);
    const start = performance.now();
    const g = analyseMesh(withRadius(mesh, TORUS_R));
    const total = performance.now() - start;
    expect(g.stats.triangles).toBe(1048576);
    console.log(`mask analysis, ${g.stats.triangles} triangles: ${total.toFixed(0)} ms`, JSON.stringify(Object.fromEntries(Object.entries(g.stats.ms).map(([k, v]) => [k, Math.round(v)]))));
  });
});
