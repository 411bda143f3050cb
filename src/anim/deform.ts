// The CPU mirror of the vertex stage's deformation (shaders/geometry/deform.glsl): morph targets
// added in mesh-local space, then the skin (Σ wᵢ · jointMatrixᵢ) or the node matrix. The loader
// bakes a skinned mesh's rest pose with it, and the animated extent and the tests use it.
// glTF 2.0 §3.7.2.2 (morph targets) and §3.7.3 (skins).

import type { DeformDesc } from '../gltf/asset';

export interface DeformOutput {
  positions: Float32Array;
  normals?: Float32Array;
  tangents?: Float32Array;
}

const skin = new Float64Array(16);
const normalM = new Float64Array(9);

/**
 * Deforms every `step`-th vertex of `d` from `first` on (out holds one entry per visited vertex): morphed by
 * `weights`, then skinned with `joints` (16 floats per joint) when the primitive has a skin,
 * else multiplied by `node`. Normals go through the inverse transpose, tangents through the matrix.
 */
export function deformVertices(
  d: DeformDesc,
  weights: ArrayLike<number>,
  node: ArrayLike<number>,
  joints: ArrayLike<number> | null,
  out: DeformOutput,
  step = 1,
  first = 0,
): void {
  const n = d.positions.length / 3;
  let o = 0;
  for (let v = first; v < n; v += step, o++) {
    let px = d.positions[v * 3], py = d.positions[v * 3 + 1], pz = d.positions[v * 3 + 2];
    let nx = d.normals[v * 3], ny = d.normals[v * 3 + 1], nz = d.normals[v * 3 + 2];
    let tx = 0, ty = 0, tz = 0;
    if (d.tangents) {
      tx = d.tangents[v * 4];
      ty = d.tangents[v * 4 + 1];
      tz = d.tangents[v * 4 + 2];
    }
    for (let k = 0; k < d.targets.length; k++) {
      const w = weights[k] ?? 0;
      if (!w) continue;
      const t = d.targets[k];
      if (t.positions) {
        px += w * t.positions[v * 3];
        py += w * t.positions[v * 3 + 1];
        pz += w * t.positions[v * 3 + 2];
      }
      if (t.normals) {
        nx += w * t.normals[v * 3];
        ny += w * t.normals[v * 3 + 1];
        nz += w * t.normals[v * 3 + 2];
      }
      if (t.tangents) {
        tx += w * t.tangents[v * 3];
        ty += w * t.tangents[v * 3 + 1];
        tz += w * t.tangents[v * 3 + 2];
      }
    }
    let m: ArrayLike<number> = node;
    if (joints && d.joints && d.jointWeights) {
      skin.fill(0);
      for (let i = 0; i < 4; i++) {
        const w = d.jointWeights[v * 4 + i];
        if (!w) continue;
        const j = d.joints[v * 4 + i] * 16;
        for (let k = 0; k < 16; k++) skin[k] += w * joints[j + k];
      }
      m = skin;
    }
    out.positions[o * 3] = m[0] * px + m[4] * py + m[8] * pz + m[12];
    out.positions[o * 3 + 1] = m[1] * px + m[5] * py + m[9] * pz + m[13];
    out.positions[o * 3 + 2] = m[2] * px + m[6] * py + m[10] * pz + m[14];
    if (out.normals) {
      inverseTranspose3(m, normalM);
      const x = normalM[0] * nx + normalM[3] * ny + normalM[6] * nz;
      const y = normalM[1] * nx + normalM[4] * ny + normalM[7] * nz;
      const z = normalM[2] * nx + normalM[5] * ny + normalM[8] * nz;
      const len = Math.hypot(x, y, z);
      // Flattened onto the normal's own line (a singular matrix): keep it, as the shader does.
      out.normals[o * 3] = len > 0 ? x / len : nx;
      out.normals[o * 3 + 1] = len > 0 ? y / len : ny;
      out.normals[o * 3 + 2] = len > 0 ? z / len : nz;
    }
    if (out.tangents && d.tangents) {
      const x = m[0] * tx + m[4] * ty + m[8] * tz;
      const y = m[1] * tx + m[5] * ty + m[9] * tz;
      const z = m[2] * tx + m[6] * ty + m[10] * tz;
      const len = Math.hypot(x, y, z) || 1;
      out.tangents.set([x / len, y / len, z / len, d.tangents[v * 4 + 3] < 0 ? -1 : 1], o * 4);
    }
  }
}

/** The inverse transpose of the upper 3×3 of a column-major 4×4 (the cofactor matrix; its scale does not matter, normals are renormalised). */
function inverseTranspose3(m: ArrayLike<number>, out: Float64Array): void {
  const a00 = m[0], a01 = m[1], a02 = m[2];
  const a10 = m[4], a11 = m[5], a12 = m[6];
  const a20 = m[8], a21 = m[9], a22 = m[10];
  out[0] = a11 * a22 - a12 * a21;
  out[1] = a12 * a20 - a10 * a22;
  out[2] = a10 * a21 - a11 * a20;
  out[3] = a02 * a21 - a01 * a22;
  out[4] = a00 * a22 - a02 * a20;
  out[5] = a01 * a20 - a00 * a21;
  out[6] = a01 * a12 - a02 * a11;
  out[7] = a02 * a10 - a00 * a12;
  out[8] = a00 * a11 - a01 * a10;
  // Cofactors of a mirrored matrix point inwards: flip so normals keep facing out.
  const det = a00 * out[0] + a01 * out[1] + a02 * out[2];
  if (det < 0) for (let i = 0; i < 9; i++) out[i] = -out[i];
}
