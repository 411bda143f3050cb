// The water study's surface: a flat n × n grid in XZ, built in code so its resolution can be
// chosen (up to 512 × 512 and beyond) without shipping a model per size. It already sits in
// the normalised model space: its corners touch the unit sphere.

import type { Asset } from '../gltf/asset';

export const WATER_HALF_SIZE = Math.SQRT1_2;

export function waterGridAsset(n: number): Asset {
  const verts = (n + 1) * (n + 1);
  const positions = new Float32Array(verts * 3);
  const normals = new Float32Array(verts * 3);
  const uv0 = new Float32Array(verts * 2);
  const size = 2 * WATER_HALF_SIZE;
  for (let j = 0, v = 0; j <= n; j++) {
    for (let i = 0; i <= n; i++, v++) {
      positions[v * 3] = -WATER_HALF_SIZE + (size * i) / n;
      positions[v * 3 + 2] = -WATER_HALF_SIZE + (size * j) / n;
      normals[v * 3 + 1] = 1;
      uv0[v * 2] = i / n;
      uv0[v * 2 + 1] = j / n;
    }
  }
  // One triangle strip per row of quads, rows joined by the primitive-restart index. Each strip
  // zigzags (row j, row j+1): (a, c, b) is counter-clockwise seen from +Y for the first triangle, and the
  // strip's alternating winding rule keeps the rest consistent.
  const RESTART = 0xffffffff;
  const indices = new Uint32Array(n * (2 * (n + 1) + 1));
  let k = 0;
  for (let j = 0; j < n; j++) {
    for (let i = 0; i <= n; i++) {
      indices[k++] = j * (n + 1) + i;
      indices[k++] = (j + 1) * (n + 1) + i;
    }
    indices[k++] = RESTART;
  }
  return {
    name: `water grid ${n}×${n}`,
    primitives: [{ name: 'water', positions, normals, tangents: null, uv0, uv1: null, colors: null, indices, material: -1, strip: { triangles: n * n * 2 } }],
    lines: [],
    rig: null,
    materials: [],
    images: [],
    bounds: { center: [0, 0, 0], radius: 1 },
    triangles: n * n * 2,
    vertices: verts,
    warnings: [],
  };
}

/** Distance between neighbouring vertices, for the thesis' neighbour normals. */
export function waterGridSpacing(n: number): number {
  return (2 * WATER_HALF_SIZE) / n;
}
