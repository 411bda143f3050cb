// Unit tests of the noise: src/math/noise.ts (CPU mirror) and src/shaders/noise/*.glsl (GPU chunks).
//
// Oracles, independent of the code under test:
// - the GLSL files of the npm package glsl-noise (the reference), read with fs: the GPU chunks must
//   contain their function bodies verbatim;
// - a literal transcription of glsl-noise's cnoise and snoise in this file, statement by statement,
//   over a small GLSL vector library whose arithmetic is either float64 or float32 (Math.fround after
//   every operation, i.e. what a GPU computes);
// - central differences for the analytic gradients.
import { mulberry32 } from '../random';
import { readFileSync, existsSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { dirname, resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import {
  BAND_LIMIT_END,
  BAND_LIMIT_START,
  MAX_OCTAVES,
  THESIS_MARBLE,
  THESIS_TURBULENCE,
  cnoise,
  cnoiseGrad,
  fade,
  fadeDerivative,
  fbm,
  fbmBL,
  fbmGrad,
  fbmGradBL,
  marble,
  marbleBL,
  marbleGrad,
  marbleGradBL,
  octaveWeight,
  snoise,
  snoiseGrad,
  turbulence,
  turbulenceBL,
  turbulenceGrad,
  turbulenceGradBL,
  type FractalOptions,
  type MarbleOptions,
  type NoiseGrad,
} from '../../src/math/noise';

const ROOT = resolve(dirname(fileURLToPath(import.meta.url)), '../..');
const SHADERS = resolve(ROOT, 'src/shaders');
const read = (path: string): string => readFileSync(resolve(ROOT, path), 'utf8');

// ---- deterministic random points -----------------------------------------------------------------


type P3 = [number, number, number];

function randomPoints(n: number, seed: number, lo: number, hi: number, float32 = false): P3[] {
  const r = mulberry32(seed);
  const c = (): number => {
    const v = lo + (hi - lo) * r();
    return float32 ? Math.fround(v) : v;
  };
  return Array.from({ length: n }, (): P3 => [c(), c(), c()]);
}

// ---- a tiny GLSL vector library with selectable float precision ------------------------------------

type V = number[];
type A = V | number;
type Round = (x: number) => number;

interface Glsl {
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

const F64 = makeGlsl((x) => x);
const F32 = makeGlsl(Math.fround);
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

function cnoiseRef(P: V, L: Glsl, X: Glsl, lit: Round = Math.fround): number {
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

function snoiseRef(v: V, L: Glsl, X: Glsl, lit: Round = Math.fround): number {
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

// ---- GLSL source helpers ---------------------------------------------------------------------------

const stripComments = (src: string): string => src.replace(/\/\*[\s\S]*?\*\//g, '').replace(/\/\/[^\n]*/g, '');
const normalise = (src: string): string => stripComments(src).replace(/\s+/g, '');

/** The text of the function whose signature is `signature` (up to its closing brace). */
function glslFunction(src: string, signature: string): string {
  const code = stripComments(src);
  const start = code.indexOf(signature);
  if (start < 0) throw new Error(`not found: ${signature}`);
  let i = code.indexOf('{', start);
  let depth = 0;
  for (; i < code.length; i++) {
    if (code[i] === '{') depth++;
    else if (code[i] === '}' && --depth === 0) return code.slice(start, i + 1);
  }
  throw new Error(`unbalanced braces: ${signature}`);
}

const REF_CLASSIC = read('node_modules/glsl-noise/classic/3d.glsl');
const REF_SIMPLEX = read('node_modules/glsl-noise/simplex/3d.glsl');
const GLSL_FILES = ['common', 'perlin', 'simplex', 'fractal'] as const;
const GLSL = Object.fromEntries(GLSL_FILES.map((f) => [f, read(`src/shaders/noise/${f}.glsl`)])) as Record<
  (typeof GLSL_FILES)[number],
  string
>;

// ---- gradient check helpers ------------------------------------------------------------------------

const H = 1e-4;
type Fn = (x: number, y: number, z: number) => number;
type GradFn = (x: number, y: number, z: number) => NoiseGrad;

/** p and its six central-difference neighbours. */
function stencil([x, y, z]: P3): P3[] {
  return [
    [x, y, z],
    [x + H, y, z],
    [x - H, y, z],
    [x, y + H, z],
    [x, y - H, z],
    [x, y, z + H],
    [x, y, z - H],
  ];
}

/** Largest |analytic − central difference| component over the points accepted by `smooth`. */
function gradientError(value: Fn, grad: GradFn, pts: P3[], smooth: (p: P3) => boolean = () => true) {
  let maxError = 0;
  let compared = 0;
  for (const p of pts) {
    if (!smooth(p)) continue;
    compared++;
    const [x, y, z] = p;
    const g = grad(x, y, z);
    const cd = [
      (value(x + H, y, z) - value(x - H, y, z)) / (2 * H),
      (value(x, y + H, z) - value(x, y - H, z)) / (2 * H),
      (value(x, y, z + H) - value(x, y, z - H)) / (2 * H),
    ];
    for (let k = 0; k < 3; k++) maxError = Math.max(maxError, Math.abs(g[k + 1] - cd[k]));
  }
  return { maxError, compared };
}

/** True if every octave's cnoise keeps one strict sign over the stencil (turbulence is smooth there). */
function octavesKeepSign(p: P3, o: FractalOptions): boolean {
  let f = o.frequency;
  for (let i = 0; i < Math.min(o.octaves, MAX_OCTAVES); i++) {
    const s = stencil(p).map(([x, y, z]) => Math.sign(cnoise(f * x, f * y, f * z)));
    if (s.some((v) => v === 0 || v !== s[0])) return false;
    f *= o.lacunarity;
  }
  return true;
}

/** True if sin(k·dot(axis, q) + s·fbm(q)) keeps one strict sign over the stencil. */
function marbleKeepsSign(p: P3, o: FractalOptions, m: MarbleOptions, footprint = 0): boolean {
  const s = stencil(p).map(([x, y, z]) =>
    Math.sign(Math.sin(m.k * (m.axis[0] * x + m.axis[1] * y + m.axis[2] * z) + m.s * fbmBL(x, y, z, o, footprint))),
  );
  return s.every((v) => v !== 0 && v === s[0]);
}

/** Simplex cell of a point (first corner and corner order), computed as in snoise. */
function simplexCell([x, y, z]: P3): string {
  const c3 = Math.fround(1 / 3);
  const c6 = Math.fround(1 / 6);
  const s = x * c3 + y * c3 + z * c3;
  const i = [Math.floor(x + s), Math.floor(y + s), Math.floor(z + s)];
  const t = i[0] * c6 + i[1] * c6 + i[2] * c6;
  const x0 = [x - i[0] + t, y - i[1] + t, z - i[2] + t];
  return `${i.join()}|${x0[0] < x0[1]}${x0[1] < x0[2]}${x0[2] < x0[0]}`;
}
const sameSimplex = (p: P3): boolean => new Set(stencil(p).map(simplexCell)).size === 1;

const OTHER_FRACTAL: FractalOptions = { frequency: 1.5, amplitude: 0.8, persistence: 0.6, lacunarity: 1.9, octaves: 6 };
const OTHER_MARBLE: MarbleOptions = { axis: [0.48, 0.6, 0.64], k: 3, s: 2 };

// =====================================================================================================

describe('cnoise: classic Perlin noise', () => {
  it('is exactly 0 at integer lattice points (value and Grad value)', () => {
    let count = 0;
    for (let x = -12; x <= 12; x++)
      for (let y = -12; y <= 12; y++)
        for (let z = -12; z <= 12; z++) {
          expect(Math.abs(cnoise(x, y, z))).toBe(0);
          count++;
        }
    const r = mulberry32(7);
    for (let k = 0; k < 2000; k++) {
      const p = [0, 0, 0].map(() => Math.floor(2000 * r() - 1000));
      expect(Math.abs(cnoise(p[0], p[1], p[2]))).toBe(0);
      expect(Math.abs(cnoiseGrad(p[0], p[1], p[2])[0])).toBe(0);
      count++;
    }
    expect(count).toBe(25 ** 3 + 2000);
    // ... and not 0 between them
    expect(Math.abs(cnoise(0.5, 0.25, 0.75))).toBeGreaterThan(1e-3);
  });

  it('stays within ±1.1 over 100k random points, uses the range, has mean ≈ 0', () => {
    // (random samples rarely exceed 1.1; the true extrema, ~1.13, are checked below)
    const pts = randomPoints(100_000, 1, -60, 60);
    let min = Infinity;
    let max = -Infinity;
    let sum = 0;
    let sum2 = 0;
    for (const [x, y, z] of pts) {
      const v = cnoise(x, y, z);
      min = Math.min(min, v);
      max = Math.max(max, v);
      sum += v;
      sum2 += v * v;
    }
    const mean = sum / pts.length;
    const std = Math.sqrt(sum2 / pts.length - mean * mean);
    expect(Math.max(-min, max)).toBeLessThanOrEqual(1.1);
    expect(max).toBeGreaterThan(0.8);
    expect(min).toBeLessThan(-0.8);
    expect(Math.abs(mean)).toBeLessThan(0.01);
    expect(std).toBeGreaterThan(0.15);
  });

  it('has extrema of magnitude between 1 and 1.2 (gradient ascent from 200 random starts)', () => {
    const r = mulberry32(8);
    let best = 0;
    for (let k = 0; k < 200; k++) {
      let p: P3 = [100 * r(), 100 * r(), 100 * r()];
      let v = cnoise(...p);
      const s = Math.sign(v) || 1;
      for (let step = 0.05, it = 0; it < 200 && step > 1e-9; it++) {
        const g = cnoiseGrad(...p);
        const q: P3 = [p[0] + s * step * g[1], p[1] + s * step * g[2], p[2] + s * step * g[3]];
        const vq = cnoise(...q);
        if (s * vq > s * v) [p, v] = [q, vq];
        else step *= 0.5;
      }
      best = Math.max(best, Math.abs(v));
    }
    expect(best).toBeGreaterThan(1.0);
    expect(best).toBeLessThan(1.2);
  });

  it('is deterministic (no hidden state) and not constant', () => {
    const pts = randomPoints(2000, 2, -20, 20);
    const a = pts.map(([x, y, z]) => cnoise(x, y, z));
    const b = [...pts].reverse().map(([x, y, z]) => cnoise(x, y, z)).reverse();
    snoise(1.3, 2.1, 0.4); // interleave other functions using the shared scratch
    fbmGrad(0.3, 0.2, 0.1);
    const c = pts.map(([x, y, z]) => cnoiseGrad(x, y, z)[0]);
    expect(b).toEqual(a);
    expect(c).toEqual(a);
    expect(new Set(a.map((v) => v.toFixed(6))).size).toBeGreaterThan(1990);
  });

  it('has period 289 in x, y and z (mod289 hashing)', () => {
    for (const [x, y, z] of randomPoints(500, 3, -5, 5)) {
      const v = cnoise(x, y, z);
      expect(cnoise(x + 289, y, z)).toBeCloseTo(v, 9);
      expect(cnoise(x, y - 289, z)).toBeCloseTo(v, 9);
      expect(cnoise(x, y, z + 578)).toBeCloseTo(v, 9);
    }
  });

  it('is C1 across cell faces (no jumps of value or gradient)', () => {
    const r = mulberry32(4);
    for (let k = 0; k < 300; k++) {
      const y = 20 * r() - 10;
      const z = 20 * r() - 10;
      const x = Math.floor(20 * r() - 10);
      const e = 1e-7;
      const a = cnoiseGrad(x - e, y, z);
      const b = cnoiseGrad(x + e, y, z);
      for (let c = 0; c < 4; c++) expect(Math.abs(a[c] - b[c])).toBeLessThan(1e-5);
    }
  });
});

describe('snoise: simplex noise', () => {
  it('stays within ±1.1, uses the range, mean ≈ 0, deterministic', () => {
    const pts = randomPoints(100_000, 5, -60, 60);
    let min = Infinity;
    let max = -Infinity;
    let sum = 0;
    for (const [x, y, z] of pts) {
      const v = snoise(x, y, z);
      min = Math.min(min, v);
      max = Math.max(max, v);
      sum += v;
    }
    expect(Math.max(-min, max)).toBeLessThanOrEqual(1.1);
    expect(max).toBeGreaterThan(0.8);
    expect(min).toBeLessThan(-0.8);
    expect(Math.abs(sum / pts.length)).toBeLessThan(0.01);
    expect(snoise(pts[9][0], pts[9][1], pts[9][2])).toBe(snoise(pts[9][0], pts[9][1], pts[9][2]));
  });
});

describe('CPU mirror = glsl-noise reference', () => {
  const pts = randomPoints(5000, 11, -50, 50);
  const pts32 = randomPoints(5000, 12, -50, 50, true);

  it('cnoise equals the literal transcription of classic/3d.glsl to 1e-12 (5000 points)', () => {
    let maxError = 0;
    for (const p of pts) maxError = Math.max(maxError, Math.abs(cnoise(p[0], p[1], p[2]) - cnoiseRef(p, F32, F64)));
    expect(maxError).toBeLessThan(1e-12);
  });

  it('snoise equals the literal transcription of simplex/3d.glsl to 1e-12 (5000 points)', () => {
    let maxError = 0;
    for (const p of pts) maxError = Math.max(maxError, Math.abs(snoise(p[0], p[1], p[2]) - snoiseRef(p, F32, F64)));
    expect(maxError).toBeLessThan(1e-12);
  });

  it('agrees with the reference evaluated entirely in float32 (what the GPU computes)', () => {
    // What is left is the GPU's own float32 rounding: for cnoise mostly the quintic fade
    // near t = 1 (~1e-6, independent of |p| since fract is exact for float32 inputs); for
    // snoise the skewed offsets v - i + dot(i, C), which grow with |p|.
    for (const [range, tolerance] of [
      [1, 5e-6],
      [16, 1e-5],
      [50, 3e-5],
    ] as const) {
      let errC = 0;
      let errS = 0;
      for (const p of randomPoints(3000, 12 + range, -range, range, true)) {
        errC = Math.max(errC, Math.abs(cnoise(p[0], p[1], p[2]) - cnoiseRef(p, F32, F32)));
        errS = Math.max(errS, Math.abs(snoise(p[0], p[1], p[2]) - snoiseRef(p, F32, F32)));
      }
      expect(errC, `cnoise, |p| <= ${range}`).toBeLessThan(tolerance);
      expect(errS, `snoise, |p| <= ${range}`).toBeLessThan(tolerance);
    }
  });

  it('needs the float32 gradient selection: an all-float64 evaluation picks other gradients', () => {
    // cnoise: with 1/7 in float64, gz = 0.5 - |gx| - |gy| lands on +1e-16 instead of the GPU's
    // -1e-7 for many hashes (no fold instead of fold); snoise: 0.142857142857 < 1/7 in float64
    // misplaces every 7th hash. Either would disagree with the GPU at many points.
    const id: Round = (x) => x;
    let errC = 0;
    let errS = 0;
    let badC = 0;
    for (const p of pts32) {
      const eC = Math.abs(cnoiseRef(p, F64, F64, id) - cnoiseRef(p, F32, F32));
      errC = Math.max(errC, eC);
      if (eC > 1e-3) badC++;
      errS = Math.max(errS, Math.abs(snoiseRef(p, F64, F64, id) - snoiseRef(p, F32, F32)));
    }
    expect(errC).toBeGreaterThan(0.1);
    expect(badC).toBeGreaterThan(pts32.length / 20);
    expect(errS).toBeGreaterThan(0.1);
  });
});

describe('GLSL chunks are the reference', () => {
  it('perlin.glsl cnoise body equals glsl-noise classic/3d.glsl cnoise (whitespace/comments ignored)', () => {
    const ours = normalise(glslFunction(GLSL.perlin, 'float cnoise(vec3 P)'));
    const ref = normalise(glslFunction(REF_CLASSIC, 'float cnoise(vec3 P)'));
    expect(ref.length).toBeGreaterThan(1500);
    expect(ours).toBe(ref);
  });

  it('simplex.glsl snoise body equals glsl-noise simplex/3d.glsl snoise', () => {
    const ours = normalise(glslFunction(GLSL.simplex, 'float snoise(vec3 v)'));
    const ref = normalise(glslFunction(REF_SIMPLEX, 'float snoise(vec3 v)'));
    expect(ref.length).toBeGreaterThan(1000);
    expect(ours).toBe(ref);
  });

  it('common.glsl helpers equal the reference helpers', () => {
    for (const sig of [
      'vec3 mod289(vec3 x)',
      'vec4 mod289(vec4 x)',
      'vec4 permute(vec4 x)',
      'vec4 taylorInvSqrt(vec4 r)',
      'vec3 fade(vec3 t)',
    ]) {
      expect(normalise(glslFunction(GLSL.common, sig)), sig).toBe(normalise(glslFunction(REF_CLASSIC, sig)));
    }
    // simplex/3d.glsl's copies are the same functions
    for (const sig of ['vec4 permute(vec4 x)', 'vec4 taylorInvSqrt(vec4 r)', 'vec3 mod289(vec3 x)']) {
      expect(normalise(glslFunction(REF_SIMPLEX, sig)), sig).toBe(normalise(glslFunction(REF_CLASSIC, sig)));
    }
  });

  it('cnoiseGrad / snoiseGrad compute their value with the reference statements', () => {
    const cBody = normalise(glslFunction(GLSL.perlin, 'float cnoise(vec3 P)'));
    const cGrad = normalise(glslFunction(GLSL.perlin, 'vec4 cnoiseGrad(vec3 P)'));
    const cPrefix = cBody.slice('floatcnoise(vec3P)'.length, cBody.indexOf('return2.2*n_xyz;'));
    expect(cGrad.startsWith(`vec4cnoiseGrad(vec3P)${cPrefix}`)).toBe(true);
    expect(cGrad.endsWith('return2.2*vec4(n_xyz,gradient);}')).toBe(true);

    const sBody = normalise(glslFunction(GLSL.simplex, 'float snoise(vec3 v)'));
    const sGrad = normalise(glslFunction(GLSL.simplex, 'vec4 snoiseGrad(vec3 v)'));
    const sPrefix = sBody.slice('floatsnoise(vec3v)'.length, sBody.indexOf('vec4m=max('));
    expect(sGrad.startsWith(`vec4snoiseGrad(vec3v)${sPrefix}`)).toBe(true);
    expect(sGrad).toContain('vec4m0=max(0.6-vec4(dot(x0,x0),dot(x1,x1),dot(x2,x2),dot(x3,x3)),0.0);');
    expect(sGrad.endsWith('return42.0*vec4(dot(m4,pdotx),gradient);}')).toBe(true);
  });
});

describe('GLSL chunks: structure and API', () => {
  it('are guarded, function-only, ASCII, and their includes resolve', () => {
    for (const name of GLSL_FILES) {
      const src = GLSL[name];
      const guard = `NOISE_${name.toUpperCase()}_GLSL`;
      expect(src.startsWith(`// noise/${name}.glsl`), name).toBe(true);
      expect(src).toMatch(new RegExp(`#ifndef ${guard}\\n#define ${guard}\\n`));
      expect(src.trimEnd().endsWith(`#endif // ${guard}`), name).toBe(true);
      expect(/^[\x09\x0a\x20-\x7e]*$/.test(src), `${name}: ASCII only`).toBe(true);
      const code = stripComments(src);
      expect(code, name).not.toMatch(/#version|\bprecision\b|\buniform\b|^\s*(in|out)\s/m);
      for (const [, inc] of code.matchAll(/#include "([^"]+)"/g)) expect(existsSync(resolve(SHADERS, inc)), inc).toBe(true);
      // code before the guard: only comments
      expect(code.slice(0, code.indexOf('#ifndef')).trim(), name).toBe('');
    }
  });

  it('declare the documented signatures', () => {
    const F = 'float frequency, float amplitude, float persistence, float lacunarity, int octaves';
    const M = 'vec3 axis, float k, float s';
    const expected: [keyof typeof GLSL, string][] = [
      ['common', 'vec3 fadeDerivative(vec3 t)'],
      ['perlin', 'float cnoise(vec3 P)'],
      ['perlin', 'vec4 cnoiseGrad(vec3 P)'],
      ['simplex', 'float snoise(vec3 v)'],
      ['simplex', 'vec4 snoiseGrad(vec3 v)'],
      ['fractal', 'float octaveWeight(float frequency, float footprint)'],
      ['fractal', `float fbm(vec3 p, ${F})`],
      ['fractal', `float turbulence(vec3 p, ${F})`],
      ['fractal', `float marble(vec3 p, ${F}, ${M})`],
      ['fractal', `vec4 fbmGrad(vec3 p, ${F})`],
      ['fractal', `vec4 turbulenceGrad(vec3 p, ${F})`],
      ['fractal', `vec4 marbleGrad(vec3 p, ${F}, ${M})`],
      ['fractal', `float fbmBL(vec3 p, ${F}, float footprint)`],
      ['fractal', `float turbulenceBL(vec3 p, ${F}, float footprint)`],
      ['fractal', `float marbleBL(vec3 p, ${F}, ${M}, float footprint)`],
      ['fractal', `vec4 fbmGradBL(vec3 p, ${F}, float footprint)`],
      ['fractal', `vec4 turbulenceGradBL(vec3 p, ${F}, float footprint)`],
      ['fractal', `vec4 marbleGradBL(vec3 p, ${F}, ${M}, float footprint)`],
    ];
    for (const [file, sig] of expected) {
      const flat = stripComments(GLSL[file]).replace(/\s+/g, ' ').replace(/\( /g, '(');
      expect(flat, sig).toContain(`${sig} {`);
    }
  });

  it('share their constants with the TS mirror', () => {
    const code = stripComments(GLSL.fractal);
    expect(code).toContain(`#define NOISE_MAX_OCTAVES ${MAX_OCTAVES}`);
    expect(code).toContain(`return 1.0 - smoothstep(${BAND_LIMIT_START}, ${BAND_LIMIT_END}, frequency * footprint);`);
    expect(code.match(/for \(int i = 0; i < NOISE_MAX_OCTAVES; \+\+i\) \{\n\s*if \(i >= octaves\) break;/g)?.length).toBe(8);
    expect(stripComments(GLSL.common)).toContain('return 30.0 * t * t * (t * (t - 2.0) + 1.0);');
  });
});

describe('analytic gradients = central differences (h = 1e-4, tolerance 1e-3)', () => {
  const pts = randomPoints(1000, 21, -10, 10);
  const unit = randomPoints(1000, 22, -1, 1); // normalised model frame, where the fractals are used

  it('fade and fadeDerivative', () => {
    for (let t = 0; t <= 1; t += 1 / 64) {
      expect(fadeDerivative(t)).toBeCloseTo((fade(t + H) - fade(t - H)) / (2 * H), 6);
    }
    expect(fade(0)).toBe(0);
    expect(fade(1)).toBe(1);
    expect(fadeDerivative(0)).toBe(0);
    expect(fadeDerivative(1)).toBe(0);
  });

  it('cnoiseGrad', () => {
    const { maxError, compared } = gradientError(cnoise, cnoiseGrad, pts);
    expect(compared).toBe(1000);
    expect(maxError).toBeLessThan(1e-3);
  });

  it('the check can fail: wrong gradients are rejected', () => {
    const swapped: GradFn = (x, y, z) => {
      const g = cnoiseGrad(x, y, z);
      return [g[0], g[2], g[1], g[3]];
    };
    const scaled: GradFn = (x, y, z) => {
      const g = cnoiseGrad(x, y, z);
      return [g[0], 1.01 * g[1], 1.01 * g[2], 1.01 * g[3]];
    };
    expect(gradientError(cnoise, swapped, pts).maxError).toBeGreaterThan(0.1);
    expect(gradientError(cnoise, scaled, pts).maxError).toBeGreaterThan(1e-3);
  });

  it('snoiseGrad (points whose stencil stays in one simplex)', () => {
    const { maxError, compared } = gradientError(snoise, snoiseGrad, pts, sameSimplex);
    expect(compared).toBeGreaterThan(950);
    expect(maxError).toBeLessThan(1e-3);
  });

  for (const [name, o, p] of [
    ['thesis', THESIS_TURBULENCE, unit],
    ['other', OTHER_FRACTAL, pts],
  ] as const) {
    it(`fbmGrad (${name} parameters)`, () => {
      const { maxError, compared } = gradientError((x, y, z) => fbm(x, y, z, o), (x, y, z) => fbmGrad(x, y, z, o), p);
      expect(compared).toBe(1000);
      expect(maxError).toBeLessThan(1e-3);
    });

    it(`turbulenceGrad (${name} parameters; where no octave changes sign)`, () => {
      const { maxError, compared } = gradientError(
        (x, y, z) => turbulence(x, y, z, o),
        (x, y, z) => turbulenceGrad(x, y, z, o),
        p,
        (q) => octavesKeepSign(q, o),
      );
      expect(compared).toBeGreaterThan(800);
      expect(maxError).toBeLessThan(1e-3);
    });
  }

  for (const [name, m] of [
    ['thesis', THESIS_MARBLE],
    ['other', OTHER_MARBLE],
  ] as const) {
    it(`marbleGrad (${name} veins; where sin does not change sign)`, () => {
      const o = THESIS_TURBULENCE;
      const { maxError, compared } = gradientError(
        (x, y, z) => marble(x, y, z, o, m),
        (x, y, z) => marbleGrad(x, y, z, o, m),
        unit,
        (q) => marbleKeepsSign(q, o, m),
      );
      expect(compared).toBeGreaterThan(900);
      expect(maxError).toBeLessThan(1e-3);
    });
  }

  it('band-limited Grad variants (partial octave weights)', () => {
    const o = THESIS_TURBULENCE;
    const fp = 0.011; // octave weights 1, 1, 0.98, 0.30 (f·fp = 0.044 … 0.352)
    const m = OTHER_MARBLE;
    const r1 = gradientError((x, y, z) => fbmBL(x, y, z, o, fp), (x, y, z) => fbmGradBL(x, y, z, o, fp), unit);
    const r2 = gradientError(
      (x, y, z) => turbulenceBL(x, y, z, o, fp),
      (x, y, z) => turbulenceGradBL(x, y, z, o, fp),
      unit,
      (q) => octavesKeepSign(q, o),
    );
    const r3 = gradientError(
      (x, y, z) => marbleBL(x, y, z, o, m, fp),
      (x, y, z) => marbleGradBL(x, y, z, o, m, fp),
      unit,
      (q) => marbleKeepsSign(q, o, m, fp),
    );
    expect(r1.compared).toBe(1000);
    expect(r2.compared).toBeGreaterThan(800);
    expect(r3.compared).toBeGreaterThan(900);
    for (const r of [r1, r2, r3]) expect(r.maxError).toBeLessThan(1e-3);
  });
});

describe('value component of each Grad function = the value-only function', () => {
  const pts = randomPoints(1000, 31, -3, 3);
  it('exactly, for every function and several footprints', () => {
    const o = OTHER_FRACTAL;
    const m = OTHER_MARBLE;
    for (const [x, y, z] of pts) {
      expect(cnoiseGrad(x, y, z)[0]).toBe(cnoise(x, y, z));
      expect(snoiseGrad(x, y, z)[0]).toBe(snoise(x, y, z));
      expect(fbmGrad(x, y, z, o)[0]).toBe(fbm(x, y, z, o));
      expect(turbulenceGrad(x, y, z, o)[0]).toBe(turbulence(x, y, z, o));
      expect(marbleGrad(x, y, z, o, m)[0]).toBe(marble(x, y, z, o, m));
      for (const fp of [0, 0.01, 0.05]) {
        expect(fbmGradBL(x, y, z, o, fp)[0]).toBe(fbmBL(x, y, z, o, fp));
        expect(turbulenceGradBL(x, y, z, o, fp)[0]).toBe(turbulenceBL(x, y, z, o, fp));
        expect(marbleGradBL(x, y, z, o, m, fp)[0]).toBe(marbleBL(x, y, z, o, m, fp));
      }
    }
  });
});

describe('fractals', () => {
  const pts = randomPoints(10_000, 41, -2, 2);

  it('THESIS_TURBULENCE is the thesis Figure 3 parameter set', () => {
    expect(THESIS_TURBULENCE).toEqual({ frequency: 4, amplitude: 0.5, persistence: 0.5, lacunarity: 2, octaves: 4 });
    expect(Object.isFrozen(THESIS_TURBULENCE)).toBe(true);
  });

  it('fBm with one octave = amplitude · cnoise(frequency · p)', () => {
    const r = mulberry32(42);
    for (const [x, y, z] of pts.slice(0, 1000)) {
      const o = { frequency: 0.5 + 8 * r(), amplitude: 2 * r(), persistence: r(), lacunarity: 1 + 2 * r(), octaves: 1 };
      const f = o.frequency;
      expect(fbm(x, y, z, o)).toBe(o.amplitude * cnoise(f * x, f * y, f * z));
      expect(turbulence(x, y, z, o)).toBe(o.amplitude * Math.abs(cnoise(f * x, f * y, f * z)));
    }
  });

  it('the default fbm / turbulence are CONTRACT.md §7: Σ 0.5^(i+1) · n(4 · 2^i · p), i < 4', () => {
    for (const [x, y, z] of pts.slice(0, 500)) {
      let sum = 0;
      let abs = 0;
      for (let i = 0; i < 4; i++) {
        const f = 4 * 2 ** i;
        const n = cnoise(f * x, f * y, f * z);
        sum += 0.5 ** (i + 1) * n;
        abs += 0.5 ** (i + 1) * Math.abs(n);
      }
      expect(fbm(x, y, z)).toBeCloseTo(sum, 14);
      expect(turbulence(x, y, z)).toBeCloseTo(abs, 14);
      expect(marble(x, y, z)).toBeCloseTo(Math.abs(Math.sin(x + sum)), 14);
    }
  });

  it('octaves: truncated, capped at 8, none for ≤ 0', () => {
    const [x, y, z] = [0.3, -0.7, 0.45];
    const o = (octaves: number): FractalOptions => ({ ...OTHER_FRACTAL, lacunarity: 1.3, octaves });
    expect(fbm(x, y, z, o(12))).toBe(fbm(x, y, z, o(8)));
    expect(fbm(x, y, z, o(8))).not.toBe(fbm(x, y, z, o(7)));
    expect(fbm(x, y, z, o(3.9))).toBe(fbm(x, y, z, o(3)));
    expect(fbm(x, y, z, o(0))).toBe(0);
    expect(fbmGrad(x, y, z, o(-1))).toEqual([0, 0, 0, 0]);
  });

  it('turbulence ≥ 0 everywhere and ≥ |fbm|; marble in [0, 1] and uses it', () => {
    let mMin = Infinity;
    let mMax = -Infinity;
    for (const [x, y, z] of pts) {
      const t = turbulence(x, y, z);
      expect(t).toBeGreaterThanOrEqual(0);
      expect(t).toBeGreaterThanOrEqual(Math.abs(fbm(x, y, z)) - 1e-15);
      expect(turbulenceGrad(x, y, z, OTHER_FRACTAL)[0]).toBeGreaterThanOrEqual(0);
      for (const m of [THESIS_MARBLE, OTHER_MARBLE]) {
        const v = marble(x, y, z, THESIS_TURBULENCE, m);
        expect(v).toBeGreaterThanOrEqual(0);
        expect(v).toBeLessThanOrEqual(1);
        mMin = Math.min(mMin, v);
        mMax = Math.max(mMax, v);
      }
    }
    expect(mMin).toBeLessThan(0.01);
    expect(mMax).toBeGreaterThan(0.99);
  });
});

describe('band-limiting', () => {
  it('octaveWeight: 1 for coarse octaves, 0 for octaves finer than the footprint, smooth between', () => {
    expect(octaveWeight(1000, 0)).toBe(1);
    expect(octaveWeight(4, 0.01)).toBe(1); // 0.04 cells per pixel
    expect(octaveWeight(4, 0.25 / 4)).toBe(1); // edge: 0.25
    expect(octaveWeight(4, 0.375 / 4)).toBeCloseTo(0.5, 12); // midpoint
    expect(octaveWeight(4, 0.5 / 4)).toBe(0); // 2 pixels per cell
    expect(octaveWeight(32, 0.05)).toBe(0); // 1.6 cells per pixel
    let prev = 1;
    for (let s = 0; s <= 0.75; s += 0.001) {
      const w = octaveWeight(1, s);
      expect(w).toBeLessThanOrEqual(prev);
      expect(prev - w).toBeLessThan(0.007); // continuous: max slope 6 per unit
      if (s > 0.2501 && s < 0.4999) expect(w > 0 && w < 1).toBe(true);
      prev = w;
    }
  });

  it('footprint 0 equals the unlimited functions exactly', () => {
    for (const [x, y, z] of randomPoints(500, 51, -2, 2)) {
      for (const o of [THESIS_TURBULENCE, OTHER_FRACTAL]) {
        expect(fbmBL(x, y, z, o, 0)).toBe(fbm(x, y, z, o));
        expect(turbulenceBL(x, y, z, o, 0)).toBe(turbulence(x, y, z, o));
        expect(marbleBL(x, y, z, o, OTHER_MARBLE, 0)).toBe(marble(x, y, z, o, OTHER_MARBLE));
        expect(fbmGradBL(x, y, z, o, 0)).toEqual(fbmGrad(x, y, z, o));
        expect(turbulenceGradBL(x, y, z, o, 0)).toEqual(turbulenceGrad(x, y, z, o));
        expect(marbleGradBL(x, y, z, o, OTHER_MARBLE, 0)).toEqual(marbleGrad(x, y, z, o, OTHER_MARBLE));
      }
    }
  });

  it('drops the octaves finer than the footprint', () => {
    const o = THESIS_TURBULENCE; // f = 4, 8, 16, 32
    for (const [x, y, z] of randomPoints(500, 52, -2, 2)) {
      // footprint 1/16: f·fp = 0.25, 0.5, 1, 2 → only octave 0 survives, at full weight
      expect(fbmBL(x, y, z, o, 1 / 16)).toBe(0.5 * cnoise(4 * x, 4 * y, 4 * z));
      expect(turbulenceBL(x, y, z, o, 1 / 16)).toBe(0.5 * Math.abs(cnoise(4 * x, 4 * y, 4 * z)));
      // footprint 1/64: octaves 0, 1 whole, 2 (0.25) whole, 3 (0.5) gone = the 3-octave sum
      expect(fbmBL(x, y, z, o, 1 / 64)).toBe(fbm(x, y, z, { ...o, octaves: 3 }));
      // footprint ≥ half the coarsest cell: nothing left
      expect(fbmBL(x, y, z, o, 0.125)).toBe(0);
      expect(fbmGradBL(x, y, z, o, 1)).toEqual([0, 0, 0, 0]);
      expect(marbleBL(x, y, z, o, THESIS_MARBLE, 1)).toBeCloseTo(Math.abs(Math.sin(x)), 15);
    }
  });
});
