/**
 * Per-primitive mesh analysis for the placement masks (issue 10; design and measured costs in
 * shared/research/masks-ibl.md section A). Pure TypeScript on typed arrays, no DOM: it runs in the mask worker, or in-line
 * where there is no Worker. All distances and curvatures are in units of R, the bounding-sphere radius, so the masks do
 * not depend on model size or mesh density.
 *
 * Limits: boundary edges (one face), non-manifold edges (three or more faces) and edges between two faces wound against
 * each other are never features and bend nothing in H; degenerate triangles (two corners welded) are left out of the edge
 * graph; zero-area ones have no normal and bend nothing. Vertex distances are exact from a straight feature edge over flat
 * parts; over curved parts and past a feature edge's ends the wavefront updates are approximate; a triangle that spans two feature edges it does not own (a box corner cut) reads
 * low inside, by less than its own size. Pass the indices with the winding as drawn (after any mirror flip): convex and
 * concave come from it.
 */
import { classifyEdges, EDGE_CONCAVE, EDGE_CONVEX, faceGeometry } from './dihedral';
import { meanCurvature, smoothingFor, smoothOverEdges, vertexAreas } from './curvature';
import { buildEdgeGraph, edgeLengths, vertexTriangles, type EdgeGraph } from './edge-graph';
import { boundedSurfaceDistance } from './surface-distance';
import { weldPositions } from './weld';

export interface MaskInput {
  positions: Float32Array;
  /** triangle list */
  indices: Uint32Array;
  /** R, the bounding-sphere radius, in the same units as the positions */
  radius: number;
}

export interface MaskOptions {
  /** dihedral angle above which an edge is a feature (crease) edge; 30°, Blender's auto-smooth default */
  featureAngleDeg?: number;
  /** wear width w in units of R, default 0.02; vertex distances are computed up to 3w */
  wearWidth?: number;
  /** curvature smoothing radius in units of R, default 0.02 */
  smoothRadius?: number;
}

/** "no feature edge here" distance, in units of R */
export const FAR = 1000;

export const DEFAULT_FEATURE_ANGLE_DEG = 30;
export const DEFAULT_WEAR_WIDTH = 0.02;
export const DEFAULT_SMOOTH_RADIUS = 0.02;
/** weld quantum in units of R */
export const WELD_QUANTUM = 1e-6;

export interface MaskStats {
  inputVertices: number;
  weldedVertices: number;
  triangles: number;
  convexEdges: number;
  concaveEdges: number;
  /** edges with one face (open boundary); never features */
  boundaryEdges: number;
  /** edges with three or more faces, or two faces wound against each other; never features */
  nonManifoldEdges: number;
  /** triangles given three fresh corners because they own a feature edge */
  duplicatedTriangles: number;
  /** milliseconds per stage */
  ms: Record<string, number>;
}

export interface MaskGeometry {
  /** Output vertex i copies input vertex source[i]. The first N output vertices are the input vertices in order
   *  (source[i] = i); copies are appended for the triangles that own a feature edge (each gets three fresh corners). */
  source: Uint32Array;
  /** the triangle list over the output vertices (same triangle order) */
  indices: Uint32Array;
  /** 3 floats per output vertex: surface distance to the nearest convex feature edge, to the nearest concave one (units
   *  of R, clamped to 3w), and the smooth mean curvature c = R·H (positive convex, negative concave).
   *  On the fresh corners of a triangle that owns a feature edge of a class, a corner lying on such an own edge carries 3w
   *  for that class instead of 0: the per-corner exact distance carries that edge, so min(vertex, per-corner) stays exact
   *  across the triangle (a 12-triangle box would otherwise read 0 everywhere, all its corners being on edges). */
  vertexMasks: Float32Array;
  /** 3 floats per output vertex: per-corner exact edge distances (Bærentzen 2006 single-pass wireframe). For a triangle
   *  with corners k = 0,1,2 and edge i opposite corner i with altitude h_i (units of R): component i of corner k is
   *  (k == i ? h_i : 0) if edge i is a convex feature edge, else FAR at all three corners. Linear interpolation gives, at
   *  any point of the triangle, its distance to each of its convex edges (or FAR). Triangles with no feature edge: FAR. */
  convexEdges: Float32Array;
  /** the same for concave feature edges */
  concaveEdges: Float32Array;
  stats: MaskStats;
}

export type StageProgress = (fraction: number, label: string) => void;

/** rough share of the run that ends with each stage (measured at 1M triangles), for the progress bar */
const STAGE_END: Record<string, number> = { weld: 0.15, edges: 0.35, dihedral: 0.5, curvature: 0.7, distance: 0.85, corners: 1 };

function validate(input: MaskInput): void {
  if (!(input.radius > 0) || !Number.isFinite(input.radius)) throw new Error(`mask analysis: radius must be a positive number, got ${input.radius}`);
  if (input.positions.length % 3 !== 0) throw new Error('mask analysis: positions must hold 3 floats per vertex');
  if (input.indices.length % 3 !== 0) throw new Error('mask analysis: indices must be a triangle list');
}

/** the feature edges of one class, and their vertices: where the distance to that class is 0 */
function featureSources(graph: EdgeGraph, edgeClass: Uint8Array, wanted: number, vertexCount: number): { vertices: Uint8Array; edges: Uint8Array } {
  const vertices = new Uint8Array(vertexCount);
  const edges = new Uint8Array(graph.edgeCount);
  for (let e = 0; e < graph.edgeCount; e++) {
    if (edgeClass[e] !== wanted) continue;
    edges[e] = 1;
    vertices[graph.edgeA[e]] = 1;
    vertices[graph.edgeB[e]] = 1;
  }
  return { vertices, edges };
}

export function analyseMesh(input: MaskInput, options: MaskOptions = {}, onProgress?: StageProgress): MaskGeometry {
  validate(input);
  const R = input.radius;
  const featureAngle = ((options.featureAngleDeg ?? DEFAULT_FEATURE_ANGLE_DEG) * Math.PI) / 180;
  const limit = 3 * (options.wearWidth ?? DEFAULT_WEAR_WIDTH);
  const smoothRadius = options.smoothRadius ?? DEFAULT_SMOOTH_RADIUS;
  const ms: Record<string, number> = {};
  let clock = performance.now();
  const stage = (label: string): void => {
    const now = performance.now();
    ms[label] = now - clock;
    clock = now;
    onProgress?.(STAGE_END[label] ?? 1, label);
  };

  const inputVertices = input.positions.length / 3;
  const triangles = input.indices.length / 3;
  const weld = weldPositions(input.positions, WELD_QUANTUM * R);
  const tri = new Uint32Array(input.indices.length);
  for (let k = 0; k < tri.length; k++) {
    const i = input.indices[k];
    if (i >= inputVertices) throw new Error(`mask analysis: index ${i} out of range (${inputVertices} vertices)`);
    tri[k] = weld.weldOf[i];
  }
  stage('weld');

  const graph = buildEdgeGraph(tri, weld.count);
  const lengths = edgeLengths(graph, weld.positions);
  stage('edges');

  const faces = faceGeometry(tri, weld.positions);
  const classes = classifyEdges(tri, weld.positions, graph, faces, featureAngle);
  stage('dihedral');

  const area = vertexAreas(tri, weld.positions, weld.count, faces);
  const rawH = meanCurvature(graph, classes, lengths, area);
  const smoothH = smoothOverEdges(rawH, area, graph, classes, smoothingFor(smoothRadius * R, lengths));
  stage('curvature');

  const around = vertexTriangles(tri, weld.count);
  const distanceTo = (cls: number): Float32Array => {
    const sources = featureSources(graph, classes.edgeClass, cls, weld.count);
    return boundedSurfaceDistance(graph, lengths, tri, weld.positions, around, sources.vertices, sources.edges, limit * R);
  };
  const convexDistance = distanceTo(EDGE_CONVEX);
  const concaveDistance = distanceTo(EDGE_CONCAVE);
  stage('distance');

  // triangles that own a feature edge get three fresh corners each
  const { edgeOfHalf } = graph;
  const { edgeClass } = classes;
  const owner = new Uint8Array(triangles);
  let duplicated = 0;
  for (let h = 0; h < edgeOfHalf.length; h++) {
    const e = edgeOfHalf[h];
    if (e < 0) continue;
    const cls = edgeClass[e];
    if (cls !== EDGE_CONVEX && cls !== EDGE_CONCAVE) continue;
    const t = (h / 3) | 0;
    if (!owner[t]) duplicated++;
    owner[t] = 1;
  }
  const outputVertices = inputVertices + duplicated * 3;
  const source = new Uint32Array(outputVertices);
  const indices = input.indices.slice();
  const vertexMasks = new Float32Array(outputVertices * 3);
  const convexEdges = new Float32Array(outputVertices * 3).fill(FAR);
  const concaveEdges = new Float32Array(outputVertices * 3).fill(FAR);
  for (let i = 0; i < inputVertices; i++) {
    const v = weld.weldOf[i];
    source[i] = i;
    vertexMasks[i * 3] = convexDistance[v] / R;
    vertexMasks[i * 3 + 1] = concaveDistance[v] / R;
    vertexMasks[i * 3 + 2] = R * smoothH[v];
  }
  let next = inputVertices;
  for (let t = 0; t < triangles; t++) {
    if (!owner[t]) continue;
    const base = next;
    next += 3;
    for (let k = 0; k < 3; k++) {
      const from = input.indices[t * 3 + k];
      source[base + k] = from;
      indices[t * 3 + k] = base + k;
      vertexMasks.copyWithin((base + k) * 3, from * 3, from * 3 + 3);
    }
    for (let i = 0; i < 3; i++) {
      const e = edgeOfHalf[t * 3 + i];
      const cls = edgeClass[e];
      if (cls !== EDGE_CONVEX && cls !== EDGE_CONCAVE) continue;
      const corners = cls === EDGE_CONVEX ? convexEdges : concaveEdges;
      const altitude = (2 * faces.areas[t]) / lengths[e] / R;
      const component = cls === EDGE_CONVEX ? 0 : 1;
      for (let k = 0; k < 3; k++) {
        corners[(base + k) * 3 + i] = k === i ? altitude : 0;
        // corners k ≠ i lie on this own edge: its exact distance takes over from the vertex distance (see vertexMasks)
        if (k !== i) vertexMasks[(base + k) * 3 + component] = limit;
      }
    }
  }
  stage('corners');

  return {
    source,
    indices,
    vertexMasks,
    convexEdges,
    concaveEdges,
    stats: {
      inputVertices,
      weldedVertices: weld.count,
      triangles,
      convexEdges: classes.convex,
      concaveEdges: classes.concave,
      boundaryEdges: classes.boundary,
      nonManifoldEdges: classes.nonManifold,
      duplicatedTriangles: duplicated,
      ms,
    },
  };
}
