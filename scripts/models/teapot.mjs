// Utah teapot: tessellates Newell's 32 Bézier patches, converts to Y-up and welds the seams.
import { Mesh, xf } from './mesh.mjs';
import { tessellatePatch } from './bezier.mjs';
import { TEAPOT_PATCHES, TEAPOT_VERTICES } from './teapot-data.mjs';

// UV layout: the patches that ring the axis (4 per band) share u ∈ [0,1] around the axis and get
// a v band from top (knob) to bottom; handle and spout are tubes of 2 patches per band.
// [first patch, patch count, patches around, v0, v height] (negative height: profile runs upwards).
const UV_GROUPS = [
  [20, 4, 4, 0.0, 0.08], // lid knob (pole at the top)
  [24, 4, 4, 0.08, 0.12], // lid
  [0, 4, 4, 0.2, 0.1], // rim
  [4, 4, 4, 0.3, 0.25], // body, upper
  [8, 4, 4, 0.55, 0.3], // body, lower
  [28, 4, 4, 1.0, -0.15], // bottom (profile runs from the centre outwards)
  [12, 2, 2, 0.0, 0.5], // handle, upper
  [14, 2, 2, 0.5, 0.5], // handle, lower
  [16, 2, 2, 0.0, 0.5], // spout, lower
  [18, 2, 2, 0.5, 0.5], // spout, tip
];

/**
 * @param {{ divisions?: number, scale?: number }} [opts]
 * @returns {Mesh}
 */
export function teapotMesh({ divisions = 12, scale = 0.3 } = {}) {
  const all = new Mesh();
  // The classic data wind their parameters so that dP/du × dP/dv points inwards: flip.
  const sign = -1;
  for (const [first, count, around, v0, vh] of UV_GROUPS) {
    for (let k = 0; k < count; k++) {
      const patch = TEAPOT_PATCHES[first + k];
      const cp = patch.map((i) => TEAPOT_VERTICES[i - 1]);
      const uvRect = [(k % around) / around, v0, 1 / around, vh];
      all.append(tessellatePatch(cp, divisions, { sign, uvRect }));
    }
  }
  // Z-up → Y-up (rotate −90° about X: (x, y, z) → (x, z, −y)), then scale; base stays at y = 0.
  const toYUp = xf.chain(xf.scale([scale, scale, scale]), xf.rotX(-Math.PI / 2));
  const m = all.transformed(toYUp);
  // Smooth normals across patch seams and at the collapsed poles, merge coincident vertices with
  // matching UVs and drop the zero-area triangles of the collapsed pole rows.
  m.averageCoincidentNormals({ epsilon: 1e-6, minCos: 0.5 });
  return m.weld({ epsilon: 1e-6, minCos: 0.5 }).dropDegenerate(1e-12);
}
