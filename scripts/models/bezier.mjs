// Bicubic Bézier patch evaluation and tessellation.
import { Mesh, v3 } from './mesh.mjs';

function bernstein(t) {
  const s = 1 - t;
  return [s * s * s, 3 * t * s * s, 3 * t * t * s, t * t * t];
}

function bernsteinDeriv(t) {
  const s = 1 - t;
  return [-3 * s * s, 3 * s * s - 6 * t * s, 6 * t * s - 3 * t * t, 3 * t * t];
}

/**
 * Evaluates a bicubic patch (16 control points, row-major: cp[4 * i + j], i along u, j along v).
 * Returns position and the partial derivatives dP/du and dP/dv.
 */
export function evalPatch(cp, u, v) {
  const bu = bernstein(u), bv = bernstein(v), du = bernsteinDeriv(u), dv = bernsteinDeriv(v);
  const p = [0, 0, 0], pu = [0, 0, 0], pv = [0, 0, 0];
  for (let i = 0; i < 4; i++) {
    for (let j = 0; j < 4; j++) {
      const c = cp[4 * i + j];
      const w = bu[i] * bv[j], wu = du[i] * bv[j], wv = bu[i] * dv[j];
      for (let k = 0; k < 3; k++) {
        p[k] += w * c[k];
        pu[k] += wu * c[k];
        pv[k] += wv * c[k];
      }
    }
  }
  return { p, pu, pv };
}

/**
 * Analytic unit normal (dP/du × dP/dv, times `sign`). Where the derivative cross product vanishes
 * (a patch edge collapsed to a point, as at the teapot lid knob and bottom centre), the normal is
 * taken from parameters nudged into the patch interior; vertices there are later averaged by welding.
 */
export function patchNormal(cp, u, v, sign = 1) {
  const tol = 1e-10;
  for (const eps of [0, 1e-4, 1e-3, 1e-2]) {
    const uu = eps === 0 ? u : u < 0.5 ? u + eps : u - eps;
    const vv = eps === 0 ? v : v < 0.5 ? v + eps : v - eps;
    const { pu, pv } = evalPatch(cp, uu, vv);
    const n = v3.cross(pu, pv);
    const scale = Math.max(v3.len(pu) * v3.len(pv), tol);
    if (v3.len(n) > 1e-6 * scale && v3.len(n) > tol) return v3.normalize(v3.scale(n, sign));
  }
  return [0, 0, 0];
}

/**
 * Tessellates a patch into an (n+1)×(n+1) vertex grid. `sign` = −1 flips the orientation
 * (normal and winding). UVs are the patch parameters, mapped to [u0,u0+du]×[v0,v0+dv] if given.
 */
export function tessellatePatch(cp, n, { sign = 1, uvRect = [0, 0, 1, 1] } = {}) {
  const m = new Mesh();
  const idx = [];
  for (let i = 0; i <= n; i++) {
    const row = [];
    for (let j = 0; j <= n; j++) {
      const u = i / n, v = j / n;
      const { p } = evalPatch(cp, u, v);
      const nrm = patchNormal(cp, u, v, sign);
      row.push(m.vertex(p, nrm, [uvRect[0] + v * uvRect[2], uvRect[1] + u * uvRect[3]]));
    }
    idx.push(row);
  }
  for (let i = 0; i < n; i++) {
    for (let j = 0; j < n; j++) {
      // Grid quad (i,j) (i+1,j) (i+1,j+1) (i,j+1) is CCW about dP/du × dP/dv.
      const a = idx[i][j], b = idx[i + 1][j], c = idx[i + 1][j + 1], d = idx[i][j + 1];
      if (sign > 0) { m.tri(a, b, c); m.tri(a, c, d); } else { m.tri(a, c, b); m.tri(a, d, c); }
    }
  }
  return m;
}
