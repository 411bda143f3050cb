// An oracle for the noise tests, independent of the code under test: a literal transcription of
// glsl-noise's cnoise and snoise (node_modules/glsl-noise classic/3d.glsl, simplex/3d.glsl),
// statement by statement, over a small GLSL vector library whose arithmetic is either float64 or
// float32 (Math.fround after every operation, i.e. what a GPU computes).

// ---- a tiny GLSL vector library with selectable float precision ------------------------------------

export type V = number[];
type A = V | number;
export type Round = (x: number) => number;

export interface Glsl {
  add(a: A, b: A): V;
  sub(a: A, b: A): V;
  mul(a: A, b: A): V;
  neg(a: A): V;
  floor(a: A): V;
  fract(a: A): V;
  abs(a: A): V;
  step(edge: A, x: A): V;
  min(a: A, b: A): V;
  max(a: A, b: A): V;
  dot(a: V, b: V): number;
  mix(x: A, y: A, a: A): V;
}

function makeGlsl(R: Round): Glsl {
  const vec = (a: A): V => (typeof a === 'number' ? [a] : a);
  const at = (v: V, i: number): number => v[v.length === 1 ? 0 : i];
  const size = (...vs: V[]): number => {
    const n = Math.max(...vs.map((v) => v.length));
    for (const v of vs) if (v.length !== 1 && v.length !== n) throw new Error('GLSL size mismatch');
    return n;
  };
  const map2 = (a: A, b: A, f: (x: number, y: number) => number): V => {
    const va = vec(a);
    const vb = vec(b);
    return Array.from({ length: size(va, vb) }, (_, i) => R(f(at(va, i), at(vb, i))));
  };
  const map1 = (a: A, f: (x: number) => number): V => vec(a).map((x) => R(f(x)));
  return {
    add: (a, b) => map2(a, b, (x, y) => x + y),
    sub: (a, b) => map2(a, b, (x, y) => x - y),
    mul: (a, b) => map2(a, b, (x, y) => x * y),
    neg: (a) => map1(a, (x) => -x),
    floor: (a) => map1(a, Math.floor),
    fract: (a) => map1(a, (x) => x - Math.floor(x)),
    abs: (a) => map1(a, Math.abs),
    step: (e, x) => map2(e, x, (edge, v) => (v < edge ? 0 : 1)),
    min: (a, b) => map2(a, b, Math.min),
    max: (a, b) => map2(a, b, Math.max),
    dot: (a, b) => {
      size(a, b);
      let s = R(a[0] * b[0]);
      for (let i = 1; i < a.length; i++) s = R(s + R(a[i] * b[i]));
      return s;
    },
    mix: (x, y, a) => {
      const vx = vec(x);
      const vy = vec(y);
      const va = vec(a);
      return Array.from({ length: size(vx, vy, va) }, (_, i) =>
        R(R(at(vx, i) * R(1 - at(va, i))) + R(at(vy, i) * at(va, i))),
      );
    },
  };
}

export const F64 = makeGlsl((x) => x);
export const F32 = makeGlsl(Math.fround);
const sw = (v: V, s: string): V => Array.from(s, (c) => v['xyzw'.indexOf(c)]);
const rep = (x: number, n: number): V => Array.from({ length: n }, () => x);

// ---- literal transcription of glsl-noise classic/3d.glsl and simplex/3d.glsl ------------------------
// L: arithmetic of the lattice statements (hashes, gradient selection, normalisation);
// X: arithmetic of the position statements. GPU = (F32, F32); the mirror's contract = (F32, F64).

function mod289(g: Glsl, x: V, lit: Round): V {
  return g.sub(x, g.mul(g.floor(g.mul(x, lit(1.0 / 289.0))), 289.0));
}
function permute(g: Glsl, x: V, lit: Round): V {
  return mod289(g, g.mul(g.add(g.mul(x, 34.0), 1.0), x), lit);
}
function taylorInvSqrt(g: Glsl, r: V, lit: Round): V {
  return g.sub(lit(1.79284291400159), g.mul(lit(0.85373472095314), r));
}
function fadeRef(g: Glsl, t: V): V {
  return g.mul(g.mul(g.mul(t, t), t), g.add(g.mul(t, g.sub(g.mul(t, 6.0), 15.0)), 10.0));
}

export function cnoiseRef(P: V, L: Glsl, X: Glsl, lit: Round = Math.fround): number {
  let Pi0 = X.floor(P); // Integer part for indexing
  let Pi1 = X.add(Pi0, rep(1.0, 3)); // Integer part + 1
  Pi0 = mod289(X, Pi0, lit);
  Pi1 = mod289(X, Pi1, lit);
  const Pf0 = X.fract(P); // Fractional part for interpolation
  const Pf1 = X.sub(Pf0, rep(1.0, 3)); // Fractional part - 1.0
  const ix = [Pi0[0], Pi1[0], Pi0[0], Pi1[0]];
  const iy = [Pi0[1], Pi0[1], Pi1[1], Pi1[1]];
  const iz0 = rep(Pi0[2], 4);
  const iz1 = rep(Pi1[2], 4);

  const ixy = permute(L, L.add(permute(L, ix, lit), iy), lit);
  const ixy0 = permute(L, L.add(ixy, iz0), lit);
  const ixy1 = permute(L, L.add(ixy, iz1), lit);

  let gx0 = L.mul(ixy0, lit(1.0 / 7.0));
  let gy0 = L.sub(L.fract(L.mul(L.floor(gx0), lit(1.0 / 7.0))), 0.5);
  gx0 = L.fract(gx0);
  const gz0 = L.sub(L.sub(rep(0.5, 4), L.abs(gx0)), L.abs(gy0));
  const sz0 = L.step(gz0, rep(0.0, 4));
  gx0 = L.sub(gx0, L.mul(sz0, L.sub(L.step(0.0, gx0), 0.5)));
  gy0 = L.sub(gy0, L.mul(sz0, L.sub(L.step(0.0, gy0), 0.5)));

  let gx1 = L.mul(ixy1, lit(1.0 / 7.0));
  let gy1 = L.sub(L.fract(L.mul(L.floor(gx1), lit(1.0 / 7.0))), 0.5);
  gx1 = L.fract(gx1);
  const gz1 = L.sub(L.sub(rep(0.5, 4), L.abs(gx1)), L.abs(gy1));
  const sz1 = L.step(gz1, rep(0.0, 4));
  gx1 = L.sub(gx1, L.mul(sz1, L.sub(L.step(0.0, gx1), 0.5)));
  gy1 = L.sub(gy1, L.mul(sz1, L.sub(L.step(0.0, gy1), 0.5)));

  let g000 = [gx0[0], gy0[0], gz0[0]];
  let g100 = [gx0[1], gy0[1], gz0[1]];
  let g010 = [gx0[2], gy0[2], gz0[2]];
  let g110 = [gx0[3], gy0[3], gz0[3]];
  let g001 = [gx1[0], gy1[0], gz1[0]];
  let g101 = [gx1[1], gy1[1], gz1[1]];
  let g011 = [gx1[2], gy1[2], gz1[2]];
  let g111 = [gx1[3], gy1[3], gz1[3]];

  const norm0 = taylorInvSqrt(L, [L.dot(g000, g000), L.dot(g010, g010), L.dot(g100, g100), L.dot(g110, g110)], lit);
  g000 = L.mul(g000, norm0[0]);
  g010 = L.mul(g010, norm0[1]);
  g100 = L.mul(g100, norm0[2]);
  g110 = L.mul(g110, norm0[3]);
  const norm1 = taylorInvSqrt(L, [L.dot(g001, g001), L.dot(g011, g011), L.dot(g101, g101), L.dot(g111, g111)], lit);
  g001 = L.mul(g001, norm1[0]);
  g011 = L.mul(g011, norm1[1]);
  g101 = L.mul(g101, norm1[2]);
  g111 = L.mul(g111, norm1[3]);

  const n000 = X.dot(g000, Pf0);
  const n100 = X.dot(g100, [Pf1[0], Pf0[1], Pf0[2]]);
  const n010 = X.dot(g010, [Pf0[0], Pf1[1], Pf0[2]]);
  const n110 = X.dot(g110, [Pf1[0], Pf1[1], Pf0[2]]);
  const n001 = X.dot(g001, [Pf0[0], Pf0[1], Pf1[2]]);
  const n101 = X.dot(g101, [Pf1[0], Pf0[1], Pf1[2]]);
  const n011 = X.dot(g011, [Pf0[0], Pf1[1], Pf1[2]]);
  const n111 = X.dot(g111, Pf1);

  const fade_xyz = fadeRef(X, Pf0);
  const n_z = X.mix([n000, n100, n010, n110], [n001, n101, n011, n111], fade_xyz[2]);
  const n_yz = X.mix(sw(n_z, 'xy'), sw(n_z, 'zw'), fade_xyz[1]);
  const n_xyz = X.mix(n_yz[0], n_yz[1], fade_xyz[0]);
  return X.mul(lit(2.2), n_xyz)[0];
}

export function snoiseRef(v: V, L: Glsl, X: Glsl, lit: Round = Math.fround): number {
  const C = [lit(1.0 / 6.0), lit(1.0 / 3.0)];
  const D = [0.0, 0.5, 1.0, 2.0];

  // First corner
  let i = X.floor(X.add(v, X.dot(v, rep(C[1], 3))));
  const x0 = X.add(X.sub(v, i), X.dot(i, rep(C[0], 3)));

  // Other corners
  const g = X.step(sw(x0, 'yzx'), sw(x0, 'xyz'));
  const l = X.sub(1.0, g);
  const i1 = X.min(sw(g, 'xyz'), sw(l, 'zxy'));
  const i2 = X.max(sw(g, 'xyz'), sw(l, 'zxy'));

  const x1 = X.add(X.sub(x0, i1), rep(C[0], 3));
  const x2 = X.add(X.sub(x0, i2), rep(C[1], 3)); // 2.0*C.x = 1/3 = C.y
  const x3 = X.sub(x0, rep(D[1], 3)); // -1.0+3.0*C.x = -0.5 = -D.y

  // Permutations
  i = mod289(X, i, lit);
  const p = permute(
    L,
    L.add(
      L.add(
        permute(
          L,
          L.add(L.add(permute(L, L.add(i[2], [0.0, i1[2], i2[2], 1.0]), lit), i[1]), [0.0, i1[1], i2[1], 1.0]),
          lit,
        ),
        i[0],
      ),
      [0.0, i1[0], i2[0], 1.0],
    ),
    lit,
  );

  // Gradients: 7x7 points over a square, mapped onto an octahedron.
  const n_ = lit(0.142857142857); // 1.0/7.0
  const ns = L.sub(L.mul(n_, [D[3], D[1], D[2]]), [D[0], D[2], D[0]]);

  const j = L.sub(p, L.mul(49.0, L.floor(L.mul(L.mul(p, ns[2]), ns[2])))); //  mod(p,7*7)

  const x_ = L.floor(L.mul(j, ns[2]));
  const y_ = L.floor(L.sub(j, L.mul(7.0, x_))); // mod(j,N)

  const x = L.add(L.mul(x_, ns[0]), rep(ns[1], 4));
  const y = L.add(L.mul(y_, ns[0]), rep(ns[1], 4));
  const h = L.sub(L.sub(1.0, L.abs(x)), L.abs(y));

  const b0 = [x[0], x[1], y[0], y[1]];
  const b1 = [x[2], x[3], y[2], y[3]];

  const s0 = L.add(L.mul(L.floor(b0), 2.0), 1.0);
  const s1 = L.add(L.mul(L.floor(b1), 2.0), 1.0);
  const sh = L.neg(L.step(h, rep(0.0, 4)));

  const a0 = L.add(sw(b0, 'xzyw'), L.mul(sw(s0, 'xzyw'), sw(sh, 'xxyy')));
  const a1 = L.add(sw(b1, 'xzyw'), L.mul(sw(s1, 'xzyw'), sw(sh, 'zzww')));

  let p0 = [a0[0], a0[1], h[0]];
  let p1 = [a0[2], a0[3], h[1]];
  let p2 = [a1[0], a1[1], h[2]];
  let p3 = [a1[2], a1[3], h[3]];

  // Normalise gradients
  const norm = taylorInvSqrt(L, [L.dot(p0, p0), L.dot(p1, p1), L.dot(p2, p2), L.dot(p3, p3)], lit);
  p0 = L.mul(p0, norm[0]);
  p1 = L.mul(p1, norm[1]);
  p2 = L.mul(p2, norm[2]);
  p3 = L.mul(p3, norm[3]);

  // Mix final noise value
  let m = X.max(X.sub(lit(0.6), [X.dot(x0, x0), X.dot(x1, x1), X.dot(x2, x2), X.dot(x3, x3)]), 0.0);
  m = X.mul(m, m);
  return X.mul(42.0, X.dot(X.mul(m, m), [X.dot(p0, x0), X.dot(p1, x1), X.dot(p2, x2), X.dot(p3, x3)]))[0];
}
