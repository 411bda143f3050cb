// UV overlap test (issue 12): does a model's texture space hold each surface point once? A bake
// writes one texel per UV point, so where two triangles share UV area the later one overwrites the
// earlier and the exported texture is wrong for one of them, unless the layers happen to be equal
// there (the lead's call). The export then asks for a generated atlas (uv-atlas/).
//
// Method: rasterise every triangle into a coverage grid of cells (cell centres sampled, as a GPU
// rasteriser does) and count cells covered twice or more. Coordinates are snapped to a fixed-point
// grid and the top-left fill rule decides points on an edge, so two triangles that merely share an
// edge never both cover a centre on it (D3D10 rasterization rules; Pineda, "A Parallel Algorithm
// for Polygon Rasterization", SIGGRAPH 1988, for the edge functions).

export interface UvOverlapOptions {
  /** Cells per side of the coverage grid over [0,1]². */
  gridSize?: number;
  /** `overlaps` is true when more than this fraction of the covered area is covered twice or more. */
  threshold?: number;
  /** A triangle whose UV area is below this (in [0,1]² units) is degenerate and not rasterised. */
  degenerateArea?: number;
}

export interface UvOverlap {
  /** Of the UV area that triangles cover, the fraction covered more than once (0..1). */
  overlapFraction: number;
  /** The fraction of triangles with a UV coordinate outside [0,1] (tiling UVs; only their part inside [0,1]² is rasterised). */
  outOfRange: number;
  /** Triangles with near-zero UV area (skipped). */
  degenerate: number;
  /** overlapFraction > threshold. */
  overlaps: boolean;
}

export const UV_OVERLAP_DEFAULTS: Required<UvOverlapOptions> = { gridSize: 512, threshold: 0.001, degenerateArea: 1e-10 };

/** Sub-cell steps of the fixed-point UV grid. */
const SUBCELL = 256;

export function uvOverlap(uvs: ArrayLike<number>, indices: ArrayLike<number>, opts: UvOverlapOptions = {}): UvOverlap {
  const { gridSize, threshold, degenerateArea } = { ...UV_OVERLAP_DEFAULTS, ...opts };
  const coverage = new Uint8Array(gridSize * gridSize);
  const scale = gridSize * SUBCELL;
  const triangles = Math.floor(indices.length / 3);
  let outOfRange = 0;
  let degenerate = 0;
  for (let t = 0; t < triangles; t++) {
    const a = indices[3 * t], b = indices[3 * t + 1], c = indices[3 * t + 2];
    const u0 = uvs[2 * a], v0 = uvs[2 * a + 1], u1 = uvs[2 * b], v1 = uvs[2 * b + 1], u2 = uvs[2 * c], v2 = uvs[2 * c + 1];
    if (outside(u0) || outside(v0) || outside(u1) || outside(v1) || outside(u2) || outside(v2)) outOfRange++;
    const area = ((u1 - u0) * (v2 - v0) - (u2 - u0) * (v1 - v0)) / 2;
    if (!(Math.abs(area) >= degenerateArea)) { degenerate++; continue; }
    rasterise(coverage, gridSize, Math.round(u0 * scale), Math.round(v0 * scale), Math.round(u1 * scale), Math.round(v1 * scale),
      Math.round(u2 * scale), Math.round(v2 * scale));
  }
  let covered = 0;
  let twice = 0;
  for (let i = 0; i < coverage.length; i++) {
    if (coverage[i] > 0) covered++;
    if (coverage[i] > 1) twice++;
  }
  const overlapFraction = covered > 0 ? twice / covered : 0;
  return { overlapFraction, outOfRange: triangles > 0 ? outOfRange / triangles : 0, degenerate, overlaps: overlapFraction > threshold };
}

function outside(x: number): boolean {
  return !(x >= 0 && x <= 1);
}

/** Adds 1 (saturating at 255) to every cell whose centre the fixed-point triangle covers. */
function rasterise(coverage: Uint8Array, n: number, x0: number, y0: number, x1: number, y1: number, x2: number, y2: number): void {
  // Counter-clockwise order, so that the inside is where all three edge functions are positive.
  if ((x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0) < 0) {
    [x1, y1, x2, y2] = [x2, y2, x1, y1];
  }
  const half = SUBCELL / 2;
  const minX = Math.max(0, Math.floor((Math.min(x0, x1, x2) - half) / SUBCELL));
  const maxX = Math.min(n - 1, Math.ceil((Math.max(x0, x1, x2) - half) / SUBCELL));
  const minY = Math.max(0, Math.floor((Math.min(y0, y1, y2) - half) / SUBCELL));
  const maxY = Math.min(n - 1, Math.ceil((Math.max(y0, y1, y2) - half) / SUBCELL));
  // A point on an edge belongs to the triangle only for a "top-left" edge: of the two triangles
  // sharing the edge (which run it in opposite directions), exactly one owns it.
  const bias0 = ownsEdge(x1, y1, x2, y2) ? 0 : 1;
  const bias1 = ownsEdge(x2, y2, x0, y0) ? 0 : 1;
  const bias2 = ownsEdge(x0, y0, x1, y1) ? 0 : 1;
  for (let cy = minY; cy <= maxY; cy++) {
    const py = cy * SUBCELL + half;
    for (let cx = minX; cx <= maxX; cx++) {
      const px = cx * SUBCELL + half;
      if (edge(x1, y1, x2, y2, px, py) < bias0) continue;
      if (edge(x2, y2, x0, y0, px, py) < bias1) continue;
      if (edge(x0, y0, x1, y1, px, py) < bias2) continue;
      const cell = cy * n + cx;
      if (coverage[cell] < 255) coverage[cell]++;
    }
  }
}

/** Twice the signed area of (a, b, p): positive when p is left of a→b. Exact on the integer grid. */
function edge(ax: number, ay: number, bx: number, by: number, px: number, py: number): number {
  return (bx - ax) * (py - ay) - (by - ay) * (px - ax);
}

/** The fill rule's tie-break: antisymmetric in the edge's direction (ownsEdge(a,b) !== ownsEdge(b,a)). */
function ownsEdge(ax: number, ay: number, bx: number, by: number): boolean {
  const dy = by - ay;
  return dy < 0 || (dy === 0 && bx - ax > 0);
}
