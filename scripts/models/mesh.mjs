// Minimal indexed triangle-mesh builder used by the model generators.
// Conventions: right-handed, Y up, counter-clockwise front faces, outward normals.

/** 3-vector helpers on plain arrays. */
export const v3 = {
  add: (a, b) => [a[0] + b[0], a[1] + b[1], a[2] + b[2]],
  sub: (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]],
  scale: (a, s) => [a[0] * s, a[1] * s, a[2] * s],
  dot: (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2],
  cross: (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]],
  len: (a) => Math.hypot(a[0], a[1], a[2]),
  normalize(a) {
    const l = Math.hypot(a[0], a[1], a[2]);
    return l > 0 ? [a[0] / l, a[1] / l, a[2] / l] : [0, 0, 0];
  },
  lerp: (a, b, t) => [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t],
};

/**
 * Affine transform as a 3x3 matrix `m` (row-major, m[r][c]) plus translation `t`.
 * Points map as p' = m·p + t; normals use the inverse transpose of m.
 */
export const xf = {
  identity: () => ({ m: [[1, 0, 0], [0, 1, 0], [0, 0, 1]], t: [0, 0, 0] }),
  translate: (t) => ({ m: [[1, 0, 0], [0, 1, 0], [0, 0, 1]], t: [...t] }),
  scale: (s) => ({ m: [[s[0], 0, 0], [0, s[1], 0], [0, 0, s[2]]], t: [0, 0, 0] }),
  rotX(a) {
    const c = Math.cos(a), s = Math.sin(a);
    return { m: [[1, 0, 0], [0, c, -s], [0, s, c]], t: [0, 0, 0] };
  },
  rotY(a) {
    const c = Math.cos(a), s = Math.sin(a);
    return { m: [[c, 0, s], [0, 1, 0], [-s, 0, c]], t: [0, 0, 0] };
  },
  rotZ(a) {
    const c = Math.cos(a), s = Math.sin(a);
    return { m: [[c, -s, 0], [s, c, 0], [0, 0, 1]], t: [0, 0, 0] };
  },
  /** Rotation whose columns are the given orthonormal basis vectors (local x,y,z → world). */
  basis(x, y, z) {
    return { m: [[x[0], y[0], z[0]], [x[1], y[1], z[1]], [x[2], y[2], z[2]]], t: [0, 0, 0] };
  },
  /** Composition: apply `b` first, then `a`. */
  mul(a, b) {
    const m = [[0, 0, 0], [0, 0, 0], [0, 0, 0]];
    for (let r = 0; r < 3; r++) for (let c = 0; c < 3; c++) {
      m[r][c] = a.m[r][0] * b.m[0][c] + a.m[r][1] * b.m[1][c] + a.m[r][2] * b.m[2][c];
    }
    return { m, t: xf.apply(a, b.t) };
  },
  /** Compose a list of transforms, first element applied last (like matrix products). */
  chain(...list) {
    return list.reduce((acc, x) => xf.mul(acc, x), xf.identity());
  },
  apply: (x, p) => [
    x.m[0][0] * p[0] + x.m[0][1] * p[1] + x.m[0][2] * p[2] + x.t[0],
    x.m[1][0] * p[0] + x.m[1][1] * p[1] + x.m[1][2] * p[2] + x.t[1],
    x.m[2][0] * p[0] + x.m[2][1] * p[1] + x.m[2][2] * p[2] + x.t[2],
  ],
  applyDir: (x, d) => [
    x.m[0][0] * d[0] + x.m[0][1] * d[1] + x.m[0][2] * d[2],
    x.m[1][0] * d[0] + x.m[1][1] * d[1] + x.m[1][2] * d[2],
    x.m[2][0] * d[0] + x.m[2][1] * d[1] + x.m[2][2] * d[2],
  ],
  det: (x) => {
    const m = x.m;
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
      - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
      + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  },
  /** Normal matrix: cofactor matrix of m (inverse transpose up to a positive scale when det > 0). */
  normalMatrix(x) {
    const m = x.m;
    const c = [
      [m[1][1] * m[2][2] - m[1][2] * m[2][1], m[1][2] * m[2][0] - m[1][0] * m[2][2], m[1][0] * m[2][1] - m[1][1] * m[2][0]],
      [m[0][2] * m[2][1] - m[0][1] * m[2][2], m[0][0] * m[2][2] - m[0][2] * m[2][0], m[0][1] * m[2][0] - m[0][0] * m[2][1]],
      [m[0][1] * m[1][2] - m[0][2] * m[1][1], m[0][2] * m[1][0] - m[0][0] * m[1][2], m[0][0] * m[1][1] - m[0][1] * m[1][0]],
    ];
    return { m: c, t: [0, 0, 0] };
  },
};

export class Mesh {
  constructor() {
    /** @type {number[]} */ this.positions = [];
    /** @type {number[]} */ this.normals = [];
    /** @type {number[]} */ this.uvs = [];
    /** @type {number[] | null} */ this.tangents = null;
    /** @type {number[]} */ this.indices = [];
  }

  get vertexCount() { return this.positions.length / 3; }
  get triangleCount() { return this.indices.length / 3; }

  /** Adds a vertex and returns its index. */
  vertex(p, n, uv, tangent) {
    const i = this.vertexCount;
    const nn = v3.normalize(n);
    this.positions.push(p[0], p[1], p[2]);
    this.normals.push(nn[0], nn[1], nn[2]);
    this.uvs.push(uv[0], uv[1]);
    if (tangent) {
      if (!this.tangents) {
        if (i > 0) throw new Error('tangents must be given for all vertices or none');
        this.tangents = [];
      }
      this.tangents.push(tangent[0], tangent[1], tangent[2], tangent[3]);
    } else if (this.tangents) {
      throw new Error('tangents must be given for all vertices or none');
    }
    return i;
  }

  tri(a, b, c) { this.indices.push(a, b, c); }

  /** Quad a-b-c-d in counter-clockwise order (as seen from the front). */
  quad(a, b, c, d) { this.indices.push(a, b, c, a, c, d); }

  pos(i) { return [this.positions[3 * i], this.positions[3 * i + 1], this.positions[3 * i + 2]]; }
  nrm(i) { return [this.normals[3 * i], this.normals[3 * i + 1], this.normals[3 * i + 2]]; }

  /** Appends `other`, optionally transformed by an affine transform (see `xf`). Returns this. */
  append(other, transform = null) {
    const base = this.vertexCount;
    if (this.vertexCount > 0 && !!this.tangents !== !!other.tangents) {
      throw new Error('cannot merge meshes with and without tangents');
    }
    const nm = transform ? xf.normalMatrix(transform) : null;
    if (transform && xf.det(transform) <= 0) throw new Error('mirroring transforms are not supported');
    for (let i = 0; i < other.vertexCount; i++) {
      let p = other.pos(i);
      let n = other.nrm(i);
      if (transform) {
        p = xf.apply(transform, p);
        n = v3.normalize(xf.applyDir(nm, n));
      }
      this.positions.push(...p);
      this.normals.push(...n);
      this.uvs.push(other.uvs[2 * i], other.uvs[2 * i + 1]);
      if (other.tangents) {
        if (!this.tangents) this.tangents = [];
        let t = other.tangents.slice(4 * i, 4 * i + 3);
        if (transform) t = v3.normalize(xf.applyDir(transform, t));
        this.tangents.push(...t, other.tangents[4 * i + 3]);
      }
    }
    for (const idx of other.indices) this.indices.push(idx + base);
    return this;
  }

  /** Returns a transformed copy. */
  transformed(transform) { return new Mesh().append(this, transform); }

  /**
   * Merges vertices with (nearly) equal position and UV whose normals point the same way
   * (cosine above `minCos`), averaging their normals; then drops triangles that became degenerate.
   * With `ignoreUV` the first UV of each merged group is kept.
   */
  weld({ epsilon = 1e-5, minCos = 0.7, ignoreUV = false } = {}) {
    const key = (i) => {
      const q = (x) => Math.round(x / epsilon);
      const p = this.pos(i);
      const parts = [q(p[0]), q(p[1]), q(p[2])];
      if (!ignoreUV) parts.push(q(this.uvs[2 * i]), q(this.uvs[2 * i + 1]));
      return parts.join(',');
    };
    /** @type {Map<string, number[]>} */
    const groups = new Map(); // key → list of new-vertex indices
    const remap = new Int32Array(this.vertexCount);
    const out = new Mesh();
    const sums = [];
    for (let i = 0; i < this.vertexCount; i++) {
      const k = key(i);
      const n = this.nrm(i);
      let list = groups.get(k);
      if (!list) { list = []; groups.set(k, list); }
      let target = -1;
      for (const j of list) {
        const s = v3.normalize(sums[j]);
        if (v3.dot(s, n) >= minCos) { target = j; break; }
      }
      if (target < 0) {
        target = out.vertex(this.pos(i), n, [this.uvs[2 * i], this.uvs[2 * i + 1]],
          this.tangents ? this.tangents.slice(4 * i, 4 * i + 4) : undefined);
        sums[target] = [0, 0, 0];
        list.push(target);
      }
      sums[target] = v3.add(sums[target], n);
      remap[i] = target;
    }
    for (let j = 0; j < out.vertexCount; j++) {
      const n = v3.normalize(sums[j]);
      out.normals[3 * j] = n[0]; out.normals[3 * j + 1] = n[1]; out.normals[3 * j + 2] = n[2];
    }
    for (let t = 0; t < this.indices.length; t += 3) {
      const a = remap[this.indices[t]], b = remap[this.indices[t + 1]], c = remap[this.indices[t + 2]];
      if (a === b || b === c || a === c) continue;
      out.tri(a, b, c);
    }
    return out;
  }

  /**
   * Without merging anything, gives every group of coincident vertices whose normals agree
   * (cosine above `minCos`) their averaged normal: smooths seams between separately built pieces
   * (e.g. Bézier patches) while keeping their own UVs.
   */
  averageCoincidentNormals({ epsilon = 1e-5, minCos = 0.7 } = {}) {
    const q = (x) => Math.round(x / epsilon);
    /** @type {Map<string, number[]>} */
    const byPos = new Map();
    for (let i = 0; i < this.vertexCount; i++) {
      const p = this.pos(i);
      const k = `${q(p[0])},${q(p[1])},${q(p[2])}`;
      const list = byPos.get(k);
      if (list) list.push(i); else byPos.set(k, [i]);
    }
    const out = this.normals.slice();
    for (const list of byPos.values()) {
      if (list.length < 2) continue;
      for (const i of list) {
        const ni = this.nrm(i);
        let sum = [0, 0, 0];
        for (const j of list) {
          const nj = this.nrm(j);
          if (v3.dot(ni, nj) >= minCos) sum = v3.add(sum, nj);
        }
        const n = v3.normalize(sum);
        out[3 * i] = n[0]; out[3 * i + 1] = n[1]; out[3 * i + 2] = n[2];
      }
    }
    this.normals = out;
    return this;
  }

  /**
   * Per-vertex tangents from the UV layout (Lengyel 2001, "Computing Tangent Space Basis Vectors
   * for an Arbitrary Mesh"): T along +u, w = ±1 so that cross(N, T)·w runs along +v, as glTF
   * expects. Vertices on an axis or in a UV-less patch get any tangent perpendicular to N.
   */
  computeTangents() {
    const n = this.vertexCount;
    const tan = new Float64Array(3 * n), bit = new Float64Array(3 * n);
    for (let t = 0; t < this.indices.length; t += 3) {
      const ids = [this.indices[t], this.indices[t + 1], this.indices[t + 2]];
      const [p0, p1, p2] = ids.map((i) => this.pos(i));
      const [u0, u1, u2] = ids.map((i) => [this.uvs[2 * i], this.uvs[2 * i + 1]]);
      const e1 = v3.sub(p1, p0), e2 = v3.sub(p2, p0);
      const du1 = u1[0] - u0[0], dv1 = u1[1] - u0[1], du2 = u2[0] - u0[0], dv2 = u2[1] - u0[1];
      const det = du1 * dv2 - du2 * dv1;
      if (Math.abs(det) < 1e-20) continue;
      const r = 1 / det;
      const sdir = v3.scale(v3.sub(v3.scale(e1, dv2), v3.scale(e2, dv1)), r);
      const tdir = v3.scale(v3.sub(v3.scale(e2, du1), v3.scale(e1, du2)), r);
      for (const i of ids) {
        for (let k = 0; k < 3; k++) { tan[3 * i + k] += sdir[k]; bit[3 * i + k] += tdir[k]; }
      }
    }
    this.tangents = [];
    for (let i = 0; i < n; i++) {
      const N = this.nrm(i);
      let T = [tan[3 * i], tan[3 * i + 1], tan[3 * i + 2]];
      T = v3.normalize(v3.sub(T, v3.scale(N, v3.dot(N, T))));
      if (v3.len(T) < 0.5) T = v3.normalize(v3.cross(N, Math.abs(N[0]) < 0.9 ? [1, 0, 0] : [0, 1, 0]));
      const B = [bit[3 * i], bit[3 * i + 1], bit[3 * i + 2]];
      const w = v3.dot(v3.cross(N, T), B) < 0 ? -1 : 1;
      this.tangents.push(T[0], T[1], T[2], w);
    }
    return this;
  }

  /** Drops triangles whose area is below `minArea` (e.g. at collapsed patch poles). */
  dropDegenerate(minArea = 1e-12) {
    const keep = [];
    for (let t = 0; t < this.indices.length; t += 3) {
      const a = this.pos(this.indices[t]), b = this.pos(this.indices[t + 1]), c = this.pos(this.indices[t + 2]);
      const area = 0.5 * v3.len(v3.cross(v3.sub(b, a), v3.sub(c, a)));
      if (area > minArea) keep.push(this.indices[t], this.indices[t + 1], this.indices[t + 2]);
    }
    this.indices = keep;
    return this;
  }

  /** Signed volume (positive for closed meshes with outward-facing CCW triangles). */
  signedVolume() {
    let vol = 0;
    for (let t = 0; t < this.indices.length; t += 3) {
      const a = this.pos(this.indices[t]), b = this.pos(this.indices[t + 1]), c = this.pos(this.indices[t + 2]);
      vol += v3.dot(a, v3.cross(b, c)) / 6;
    }
    return vol;
  }

  /** Fraction of triangles whose winding normal agrees with the summed vertex normals. */
  windingAgreement() {
    let ok = 0;
    const n = this.triangleCount;
    for (let t = 0; t < this.indices.length; t += 3) {
      const [i, j, k] = [this.indices[t], this.indices[t + 1], this.indices[t + 2]];
      const a = this.pos(i), b = this.pos(j), c = this.pos(k);
      const face = v3.cross(v3.sub(b, a), v3.sub(c, a));
      const vn = v3.add(v3.add(this.nrm(i), this.nrm(j)), this.nrm(k));
      if (v3.dot(face, vn) > 0) ok++;
    }
    return n ? ok / n : 1;
  }
}
