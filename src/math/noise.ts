/**
 * src/math/noise.ts — CPU mirror of the GLSL noise chunks: src/shaders/noise/ (common.glsl,
 * perlin.glsl, fractal.glsl, field.glsl: what the app ships) and tests/glsl/noise/ (simplex.glsl,
 * fractal-variants.glsl: test-only). No DOM, no GL; imported by tests only.
 *
 * Same functions, same names, same operation order as the GLSL:
 *   cnoise / cnoiseGrad    classic 3D Perlin noise of Stefan Gustavson (glsl-noise classic/3d.glsl,
 *                          2011-10-11) and its analytic gradient, on a lattice shifted by an
 *                          integer vector (the seed; no shift = glsl-noise)
 *   seedLattice            the seed's lattice: whole-cell shift + sub-cell phase (field.glsl noiseSeedLattice)
 *   snoise / snoiseGrad    3D simplex noise of Ian McEwan, Ashima Arts (glsl-noise simplex/3d.glsl)
 *   octaveSums / octaveSumsGrad  the two octave loops (fBm and turbulence together)
 *   fbm, turbulence, marble (+ Grad, BL, GradBL variants)  built on those two loops
 *   octaveWeight           the band-limiting weight 1 − smoothstep(0.25, 0.5, frequency · footprint)
 * Gradient results are `[value, d/dx, d/dy, d/dz]`, like the GLSL vec4(value, gradient).
 *
 * Seed (FractalOptions.seed): moves the lattice of every octave, never the position: whole cells
 * inside the hash (exact: integers) and a sub-cell phase added to f·p (one float32 rounding of a
 * number below |f·p| + 1, mirrored with Math.fround), so the cell fraction keeps its bits at any
 * seed and frequency; seed 0 is glsl-noise's lattice. Reasons: src/shaders/noise/field.glsl.
 *
 * Precision. Float64, agreeing with the GPU's float32 to ~1e-5. Everything that depends on the
 * position (cell offsets, dot products, fade, interpolation, octave sums) is computed in float64;
 * GLSL literals take the float32 values the GPU sees (Math.fround). The lattice gradient of a
 * corner, though, is a discrete choice made from its integer hash (0..288) by floor/fract/step
 * tests, some of which compare an exact 0 (cnoise hash 147: gz = 0.5 - 0 - 0.5). Float64 takes
 * other branches there (hash 147; with the exact 1/7, 35 of the 289 hashes; in simplex, the float64
 * value of the literal 0.142857142857 < 1/7 misplaces every 7th hash), changing the noise by up to
 * ~1 at the affected points. So the gradient selection runs in float32 (Math.fround after every
 * operation), as on the GPU (the hash chain itself only sees integers < 2^24, exact in both).
 * Measured against WebGL2 (SwiftShader) on float32 inputs: cnoise, cnoiseGrad ≤ 5e-6; snoise
 * ≤ 4e-6 and snoiseGrad ≤ 2e-5 for |p| ≤ 10 (the GPU's own error grows with |p|); fbm, turbulence
 * values ≤ 1e-6 and gradients ≤ 1e-4 for |p| ≤ 1 with the thesis octaves; marble ≈ 2e-4
 * (relative, also on its gradient), the accuracy of the GPU's sin/cos; high octaves
 * (|f·p| ≳ 100) ≈ 5e-4 relative on gradients. Value parts of the Grad functions equal the
 * value-only functions exactly, on the CPU and (same GLSL operations) on the GPU.
 * Tests: tests/unit/math/noise.test.ts (against a float32 emulation of the glsl-noise source),
 * tests/e2e/noise-parity.spec.ts (against the GPU).
 *
 * Band-limiting (the *BL variants): octave i (frequency f_i) is weighted by
 * octaveWeight(f_i, footprint) = 1 − smoothstep(0.25, 0.5, f_i · footprint), footprint = the
 * pixel size in the space of p (GLSL: e.g. length(fwidth(p))). Full weight up to 0.25 lattice
 * cells per pixel, 0 from 0.5 (2 pixels per cell, the Nyquist limit), skipped when 0;
 * footprint 0 turns it off (weights exactly 1, results identical to the unlimited functions).
 *
 * Time: animate with p + offset or (x, y, z + t); the functions have no time argument.
 *
 * Credit: noise algorithms © 2011 Stefan Gustavson and Ashima Arts, MIT licence
 * (node_modules/glsl-noise/LICENSE); S. Gustavson, I. McEwan, "Efficient computational noise
 * in GLSL", JGT 16(2), 2012. Thesis parameters: /work/shared/reference/THESIS.md (Figure 3).
 * Mirror of src/shaders/noise/*.glsl and tests/glsl/noise/*.glsl — change both together.
 */

/** `[value, d/dx, d/dy, d/dz]`, the GLSL vec4(value, gradient). */
export type NoiseGrad = [value: number, dx: number, dy: number, dz: number];
export type Vec3Tuple = readonly [number, number, number];

/** Octave-sum parameters (thesis chapter 1). `octaves` is an integer in 1..MAX_OCTAVES. */
export interface FractalOptions {
  /** multiplies the coordinates of the first octave */
  readonly frequency: number;
  /** multiplies the first octave's noise */
  readonly amplitude: number;
  /** multiplies the amplitude after each octave (usually < 1) */
  readonly persistence: number;
  /** multiplies the frequency after each octave (usually ≈ 2) */
  readonly lacunarity: number;
  /** number of octaves, truncated to an integer, at most MAX_OCTAVES; ≤ 0 gives 0 */
  readonly octaves: number;
  /** integer noise seed ≥ 0 (negative counts as 0): picks the lattice shift; 0 or absent = glsl-noise's lattice */
  readonly seed?: number;
}

/** Marble veins: |sin(k · dot(axis, p) + s · fbm(p))|. */
export interface MarbleOptions {
  /** direction across the veins (the thesis uses x: vertical veins) */
  readonly axis: Vec3Tuple;
  /** carrier frequency along the axis, radians per unit */
  readonly k: number;
  /** strength of the fBm distortion of the veins */
  readonly s: number;
}

/** Loop bound of the GLSL fractals (NOISE_MAX_OCTAVES in fractal.glsl). */
export const MAX_OCTAVES = 8;
/** Band-limiting: octaves with frequency · footprint ≤ this keep their full weight. */
export const BAND_LIMIT_START = 0.25;
/** Band-limiting: octaves with frequency · footprint ≥ this get weight 0 (not evaluated). */
export const BAND_LIMIT_END = 0.5;

/** Thesis Figure 3 (and CONTRACT.md §7): frequency 4, amplitude 0.5, persistence 0.5, lacunarity 2, 4 octaves. */
export const THESIS_TURBULENCE: FractalOptions = Object.freeze({
  frequency: 4,
  amplitude: 0.5,
  persistence: 0.5,
  lacunarity: 2,
  octaves: 4,
});

/** The thesis' marble, abs(sin(pos.x + fbm(pos))): axis x, k = 1, s = 1. */
export const THESIS_MARBLE: MarbleOptions = Object.freeze({
  axis: Object.freeze([1, 0, 0] as const),
  k: 1,
  s: 1,
});

// ---- GLSL built-ins and literals -------------------------------------------------------------

const f32 = Math.fround;

/** GLSL fract: x − floor(x). */
const fract = (x: number): number => x - Math.floor(x);
/** GLSL step: 0 if x < edge, else 1. */
const step = (edge: number, x: number): number => (x < edge ? 0 : 1);
/** GLSL mix: x·(1 − a) + y·a. */
const mix = (x: number, y: number, a: number): number => x * (1 - a) + y * a;
/** GLSL sign. */
const sign = (x: number): number => (x > 0 ? 1 : x < 0 ? -1 : 0);
/** GLSL smoothstep. */
function smoothstep(edge0: number, edge1: number, x: number): number {
  const t = Math.min(Math.max((x - edge0) / (edge1 - edge0), 0), 1);
  return t * t * (3 - 2 * t);
}

// GLSL literals with the float32 values the GPU sees.
const INV_289 = f32(1 / 289);
const INV_7 = f32(1 / 7);
const TAYLOR_A = f32(1.79284291400159);
const TAYLOR_B = f32(0.85373472095314);
const CNOISE_SCALE = f32(2.2);
const SIMPLEX_CX = f32(1 / 6);
const SIMPLEX_CY = f32(1 / 3);
const SIMPLEX_N = f32(0.142857142857); // the reference's "1.0/7.0"
const SIMPLEX_NSX = f32(SIMPLEX_N * 2); // ns = n_ * D.wyz - D.xzx
const SIMPLEX_NSY = f32(SIMPLEX_N * 0.5 - 1);
const SIMPLEX_NSZ = SIMPLEX_N;
const SIMPLEX_R2 = f32(0.6);
const SIMPLEX_SCALE = 42;

// ---- common.glsl -------------------------------------------------------------------------------

/** x mod 289 as x − floor(x · (1/289)) · 289 (exact for the integers the noise uses). */
export function mod289(x: number): number {
  return x - Math.floor(x * INV_289) * 289;
}

/** (34x² + x) mod 289: a permutation of 0..288. */
export function permute(x: number): number {
  return mod289((x * 34 + 1) * x);
}

/** 1.79284291400159 − 0.85373472095314 · r ≈ 1/sqrt(r) near r = 0.7. */
export function taylorInvSqrt(r: number): number {
  return TAYLOR_A - TAYLOR_B * r;
}

/** Quintic fade 6t⁵ − 15t⁴ + 10t³. */
export function fade(t: number): number {
  return t * t * t * (t * (t * 6 - 15) + 10);
}

/** d/dt fade(t) = 30t²(t − 1)². */
export function fadeDerivative(t: number): number {
  return 30 * t * t * (t * (t - 2) + 1);
}

// ---- lattice gradients, in float32 as on the GPU ---------------------------------------------

let gradX = 0;
let gradY = 0;
let gradZ = 0;

const taylorInvSqrt32 = (r: number): number => f32(TAYLOR_A - f32(TAYLOR_B * r));
const dot32 = (x: number, y: number, z: number): number => f32(f32(f32(x * x) + f32(y * y)) + f32(z * z));

/** cnoise's normalised gradient for a corner hash (perlin.glsl, gx0 … g111 *= norm), into gradX/Y/Z. */
function perlinLatticeGradient(hash: number): void {
  let gx = f32(hash * INV_7);
  const gy0 = f32(f32(fract(f32(Math.floor(gx) * INV_7))) - 0.5);
  gx = f32(fract(gx));
  const gz = f32(f32(0.5 - Math.abs(gx)) - Math.abs(gy0));
  const sz = step(gz, 0);
  gx = f32(gx - sz * (step(0, gx) - 0.5));
  const gy = f32(gy0 - sz * (step(0, gy0) - 0.5));
  const norm = taylorInvSqrt32(dot32(gx, gy, gz));
  gradX = f32(gx * norm);
  gradY = f32(gy * norm);
  gradZ = f32(gz * norm);
}

/** snoise's normalised gradient for a corner hash (simplex.glsl, j … p3 *= norm.w), into gradX/Y/Z. */
function simplexLatticeGradient(p: number): void {
  const j = f32(p - f32(49 * Math.floor(f32(f32(p * SIMPLEX_NSZ) * SIMPLEX_NSZ))));
  const xi = Math.floor(f32(j * SIMPLEX_NSZ));
  const yi = Math.floor(f32(j - f32(7 * xi)));
  const x = f32(f32(xi * SIMPLEX_NSX) + SIMPLEX_NSY);
  const y = f32(f32(yi * SIMPLEX_NSX) + SIMPLEX_NSY);
  const h = f32(f32(1 - Math.abs(x)) - Math.abs(y));
  const sh = -step(h, 0);
  const gx = f32(x + f32((Math.floor(x) * 2 + 1) * sh));
  const gy = f32(y + f32((Math.floor(y) * 2 + 1) * sh));
  const norm = taylorInvSqrt32(dot32(gx, gy, h));
  gradX = f32(gx * norm);
  gradY = f32(gy * norm);
  gradZ = f32(h * norm);
}

// ---- perlin.glsl -------------------------------------------------------------------------------

// Scratch: corner c = i + 2j + 4k of the cell; G = its gradient (3 per corner), N = dot(G, offset).
const G = new Float64Array(24);
const N = new Float64Array(8);
const HXY = new Float64Array(4);

/** Trilinear mix in the order of the GLSL: z first (per corner pair), then y, then x. */
function trilinear(v: ArrayLike<number>, o: number, s: number, ux: number, uy: number, uz: number): number {
  const z00 = mix(v[o], v[o + 4 * s], uz);
  const z10 = mix(v[o + s], v[o + 5 * s], uz);
  const z01 = mix(v[o + 2 * s], v[o + 6 * s], uz);
  const z11 = mix(v[o + 3 * s], v[o + 7 * s], uz);
  return mix(mix(z00, z01, uy), mix(z10, z11, uy), ux);
}

/** cnoise on the lattice shifted by `shift`; with `out`, also its gradient (cnoiseGrad). Returns the value. */
function perlin(x: number, y: number, z: number, out: NoiseGrad | null, shift: Vec3Tuple): number {
  const fx = Math.floor(x);
  const fy = Math.floor(y);
  const fz = Math.floor(z);
  const sx = fx + shift[0]; // Pi0 = floor(P) + shift (integers: exact)
  const sy = fy + shift[1];
  const sz = fz + shift[2];
  // Pf0 = fract(P), untouched by the shift
  return latticeNoise(sx, sy, sz, sx + 1, sy + 1, sz + 1, x - fx, y - fy, z - fz, out);
}

/** GLSL mod for integers: x − y·⌊x / y⌋ (non-negative for y > 0). */
const modPositive = (x: number, y: number): number => x - y * Math.floor(x / y);

/** pnoise (glsl-noise periodic/3d.glsl, period `rep`, an integer); with `out`, also its gradient (pnoiseGrad). */
function periodicPerlin(x: number, y: number, z: number, out: NoiseGrad | null, rep: number): number {
  const fx = Math.floor(x);
  const fy = Math.floor(y);
  const fz = Math.floor(z);
  const X = modPositive(fx, rep); // Pi0 = mod(floor(P), rep); Pi1 = mod(Pi0 + 1, rep)
  const Y = modPositive(fy, rep);
  const Z = modPositive(fz, rep);
  return latticeNoise(X, Y, Z, modPositive(X + 1, rep), modPositive(Y + 1, rep), modPositive(Z + 1, rep), x - fx, y - fy, z - fz, out);
}

/** perlin.glsl latticeNoiseGrad: the noise of the cell with corners (sx, sy, sz), (tx, ty, tz) at fract(P) = (x0, y0, z0). */
function latticeNoise(sx: number, sy: number, sz: number, tx: number, ty: number, tz: number, x0: number, y0: number, z0: number, out: NoiseGrad | null): number {
  const X0 = mod289(sx);
  const Y0 = mod289(sy);
  const Z0 = mod289(sz);
  const X1 = mod289(tx);
  const Y1 = mod289(ty);
  const Z1 = mod289(tz);
  const x1 = x0 - 1; // Pf1 = Pf0 - 1
  const y1 = y0 - 1;
  const z1 = z0 - 1;

  // ixy = permute(permute(ix) + iy), ix = (X0, X1, X0, X1), iy = (Y0, Y0, Y1, Y1)
  const pX0 = permute(X0);
  const pX1 = permute(X1);
  HXY[0] = permute(pX0 + Y0);
  HXY[1] = permute(pX1 + Y0);
  HXY[2] = permute(pX0 + Y1);
  HXY[3] = permute(pX1 + Y1);

  for (let c = 0; c < 8; c++) {
    const k = c >> 2;
    perlinLatticeGradient(permute(HXY[c & 3] + (k ? Z1 : Z0))); // ixy0 / ixy1
    G[3 * c] = gradX;
    G[3 * c + 1] = gradY;
    G[3 * c + 2] = gradZ;
    N[c] = gradX * (c & 1 ? x1 : x0) + gradY * (c & 2 ? y1 : y0) + gradZ * (k ? z1 : z0);
  }

  const ux = fade(x0);
  const uy = fade(y0);
  const uz = fade(z0);
  const nxyz = trilinear(N, 0, 1, ux, uy, uz);
  if (out) {
    // n_z = mix(n_ij0, n_ij1, uz) in the order (00, 10, 01, 11); n_yz = (mix over y at x=0, x=1)
    const nz00 = mix(N[0], N[4], uz);
    const nz10 = mix(N[1], N[5], uz);
    const nz01 = mix(N[2], N[6], uz);
    const nz11 = mix(N[3], N[7], uz);
    const dnx = mix(nz10, nz11, uy) - mix(nz00, nz01, uy);
    const dny = mix(nz01 - nz00, nz11 - nz10, ux);
    const dnz = mix(mix(N[4] - N[0], N[6] - N[2], uy), mix(N[5] - N[1], N[7] - N[3], uy), ux);
    out[0] = CNOISE_SCALE * nxyz;
    out[1] = CNOISE_SCALE * (trilinear(G, 0, 3, ux, uy, uz) + fadeDerivative(x0) * dnx);
    out[2] = CNOISE_SCALE * (trilinear(G, 1, 3, ux, uy, uz) + fadeDerivative(y0) * dny);
    out[3] = CNOISE_SCALE * (trilinear(G, 2, 3, ux, uy, uz) + fadeDerivative(z0) * dnz);
  }
  return CNOISE_SCALE * nxyz;
}

/** The unshifted lattice: glsl-noise's cnoise. */
export const NO_SHIFT: Vec3Tuple = Object.freeze([0, 0, 0] as const);

/**
 * Classic 3D Perlin noise (glsl-noise classic/3d.glsl): roughly [−1, 1], 0 at integer points.
 * `shift` (integers) moves the lattice: cnoise(p, k) = cnoise(p + k), computed without touching p.
 */
export function cnoise(x: number, y: number, z: number, shift: Vec3Tuple = NO_SHIFT): number {
  return perlin(x, y, z, null, shift);
}

/** [cnoise, ∂/∂x, ∂/∂y, ∂/∂z] (perlin.glsl cnoiseGrad). */
export function cnoiseGrad(x: number, y: number, z: number, shift: Vec3Tuple = NO_SHIFT): NoiseGrad {
  const out: NoiseGrad = [0, 0, 0, 0];
  perlin(x, y, z, out, shift);
  return out;
}

/**
 * [pnoise, ∂/∂x, ∂/∂y, ∂/∂z] (perlin.glsl pnoiseGrad): classic noise with period `rep` (an
 * integer) in x, y and z; equal to cnoiseGrad wherever 0 ≤ floor(P) and floor(P) + 1 < rep.
 */
export function pnoiseGrad(x: number, y: number, z: number, rep: number): NoiseGrad {
  const out: NoiseGrad = [0, 0, 0, 0];
  periodicPerlin(x, y, z, out, rep);
  return out;
}

/** fractal.glsl NoiseLattice: whole cells `shift` (inside the hash) and a sub-cell `phase` added to each octave's f·p. */
export interface NoiseLattice {
  /** integers */
  readonly shift: Vec3Tuple;
  /** in [0, 1) */
  readonly phase: Vec3Tuple;
}

/** fractal.glsl GLSL_NOISE_LATTICE: glsl-noise's own lattice (seed 0). */
export const GLSL_NOISE_LATTICE: NoiseLattice = Object.freeze({ shift: NO_SHIFT, phase: NO_SHIFT });

/**
 * The lattice of a seed (field.glsl noiseSeedLattice), with s = max(seed, 0) truncated and q = ⌊s / 289⌋:
 * shift = (97 s, 151 s + 89 q, 233 s + 131 q) mod 289, phase = (1024 + (1597 s, 2207 s, 3571 s) mod 2048) / 4096
 * (in [1/4, 3/4)); seed 0 gives GLSL_NOISE_LATTICE. The shift is injective for seeds below 289².
 */
export function seedLattice(seed: number): NoiseLattice {
  const s = Math.max(Math.trunc(seed), 0);
  if (s === 0) return GLSL_NOISE_LATTICE;
  const q = Math.trunc(s / 289);
  return {
    shift: [(97 * s) % 289, (151 * s + 89 * q) % 289, (233 * s + 131 * q) % 289],
    phase: [(1024 + ((1597 * s) % 2048)) / 4096, (1024 + ((2207 * s) % 2048)) / 4096, (1024 + ((3571 * s) % 2048)) / 4096],
  };
}

// ---- simplex.glsl ------------------------------------------------------------------------------

const SX = new Float64Array(12); // corner offsets x0..x3
const SH = new Float64Array(4); // corner hashes

/** snoise; with `out`, also its gradient (snoiseGrad). Returns the value. */
function simplex(vx: number, vy: number, vz: number, out: NoiseGrad | null): number {
  // First corner
  const s = vx * SIMPLEX_CY + vy * SIMPLEX_CY + vz * SIMPLEX_CY; // dot(v, C.yyy)
  const ix = Math.floor(vx + s);
  const iy = Math.floor(vy + s);
  const iz = Math.floor(vz + s);
  const t = ix * SIMPLEX_CX + iy * SIMPLEX_CX + iz * SIMPLEX_CX; // dot(i, C.xxx)
  const x0x = vx - ix + t;
  const x0y = vy - iy + t;
  const x0z = vz - iz + t;
  // Other corners: g = step(x0.yzx, x0.xyz), l = 1 - g, i1 = min(g, l.zxy), i2 = max(g, l.zxy)
  const gx = step(x0y, x0x);
  const gy = step(x0z, x0y);
  const gz = step(x0x, x0z);
  const lx = 1 - gx;
  const ly = 1 - gy;
  const lz = 1 - gz;
  const i1x = Math.min(gx, lz);
  const i1y = Math.min(gy, lx);
  const i1z = Math.min(gz, ly);
  const i2x = Math.max(gx, lz);
  const i2y = Math.max(gy, lx);
  const i2z = Math.max(gz, ly);
  SX[0] = x0x;
  SX[1] = x0y;
  SX[2] = x0z;
  SX[3] = x0x - i1x + SIMPLEX_CX;
  SX[4] = x0y - i1y + SIMPLEX_CX;
  SX[5] = x0z - i1z + SIMPLEX_CX;
  SX[6] = x0x - i2x + SIMPLEX_CY;
  SX[7] = x0y - i2y + SIMPLEX_CY;
  SX[8] = x0z - i2z + SIMPLEX_CY;
  SX[9] = x0x - 0.5;
  SX[10] = x0y - 0.5;
  SX[11] = x0z - 0.5;
  // Permutations
  const mx = mod289(ix);
  const my = mod289(iy);
  const mz = mod289(iz);
  SH[0] = permute(permute(permute(mz + 0) + my + 0) + mx + 0);
  SH[1] = permute(permute(permute(mz + i1z) + my + i1y) + mx + i1x);
  SH[2] = permute(permute(permute(mz + i2z) + my + i2y) + mx + i2x);
  SH[3] = permute(permute(permute(mz + 1) + my + 1) + mx + 1);

  let value = 0;
  let ax = 0; // Σ m²·m·(g·x) x
  let ay = 0;
  let az = 0;
  let bx = 0; // Σ m⁴ g
  let by = 0;
  let bz = 0;
  for (let c = 0; c < 4; c++) {
    simplexLatticeGradient(SH[c]);
    const px = SX[3 * c];
    const py = SX[3 * c + 1];
    const pz = SX[3 * c + 2];
    const m0 = Math.max(SIMPLEX_R2 - (px * px + py * py + pz * pz), 0);
    const m2 = m0 * m0;
    const m4 = m2 * m2;
    const pdotx = gradX * px + gradY * py + gradZ * pz;
    value += m4 * pdotx;
    if (out) {
      const temp = m2 * m0 * pdotx;
      ax += temp * px;
      ay += temp * py;
      az += temp * pz;
      bx += m4 * gradX;
      by += m4 * gradY;
      bz += m4 * gradZ;
    }
  }
  if (out) {
    out[0] = SIMPLEX_SCALE * value;
    out[1] = SIMPLEX_SCALE * (-8 * ax + bx);
    out[2] = SIMPLEX_SCALE * (-8 * ay + by);
    out[3] = SIMPLEX_SCALE * (-8 * az + bz);
  }
  return SIMPLEX_SCALE * value;
}

/** 3D simplex noise (glsl-noise simplex/3d.glsl): roughly [−1, 1]. */
export function snoise(x: number, y: number, z: number): number {
  return simplex(x, y, z, null);
}

/** [snoise, ∂/∂x, ∂/∂y, ∂/∂z] (simplex.glsl snoiseGrad). */
export function snoiseGrad(x: number, y: number, z: number): NoiseGrad {
  const out: NoiseGrad = [0, 0, 0, 0];
  simplex(x, y, z, out);
  return out;
}

// ---- fractal.glsl ------------------------------------------------------------------------------

/**
 * Band-limiting weight of an octave: 1 − smoothstep(0.25, 0.5, frequency · footprint).
 * 1 while the pixel footprint is at most a quarter of the octave's lattice cell, 0 from half a cell.
 */
export function octaveWeight(frequency: number, footprint: number): number {
  return 1 - smoothstep(BAND_LIMIT_START, BAND_LIMIT_END, frequency * footprint);
}

const octaveCount = (octaves: number): number => Math.min(Math.trunc(octaves), MAX_OCTAVES);
const NG: NoiseGrad = [0, 0, 0, 0]; // scratch for cnoiseGrad inside the loop
/**
 * An octave's cell coordinate f·p + phase. The GPU rounds the sum to float32; so does the mirror,
 * except with phase 0, which adds nothing (seed 0 stays the plain float64 f·p).
 */
const cell = (fp: number, phase: number): number => (phase === 0 ? fp : f32(fp + phase));

/** fBm and turbulence with their gradients (fractal.glsl OctaveSums). */
export interface OctaveSums {
  readonly fbm: NoiseGrad;
  readonly turbulence: NoiseGrad;
}

/**
 * fractal.glsl octaveSums: [fbm, turbulence] = [Σ w_i a_i n_i, Σ w_i a_i |n_i|],
 * n_i = cnoise(f_i p + phase, shift) on the lattice seedLattice(o.seed), w_i = octaveWeight(f_i, footprint) (1 when footprint ≤ 0).
 */
export function octaveSums(x: number, y: number, z: number, o: FractalOptions, footprint = 0): [fbm: number, turbulence: number] {
  const octaves = octaveCount(o.octaves);
  const { shift, phase } = seedLattice(o.seed ?? 0);
  let sum = 0;
  let abs = 0;
  let f = o.frequency;
  let a = o.amplitude;
  for (let i = 0; i < MAX_OCTAVES; i++) {
    if (i >= octaves) break;
    const w = footprint > 0 ? octaveWeight(f, footprint) : 1;
    if (w > 0) {
      const n = perlin(cell(f * x, phase[0]), cell(f * y, phase[1]), cell(f * z, phase[2]), null, shift);
      const aw = a * w;
      sum += aw * n;
      abs += aw * Math.abs(n);
    }
    f *= o.lacunarity;
    a *= o.persistence;
  }
  return [sum, abs];
}

/** fractal.glsl octaveSumsGrad: octaveSums with gradients (∇ turbulence = Σ w_i a_i f_i sign(n_i) ∇n_i). */
export function octaveSumsGrad(x: number, y: number, z: number, o: FractalOptions, footprint = 0): OctaveSums {
  const octaves = octaveCount(o.octaves);
  const { shift, phase } = seedLattice(o.seed ?? 0);
  const fbmSum: NoiseGrad = [0, 0, 0, 0];
  const turbulenceSum: NoiseGrad = [0, 0, 0, 0];
  let f = o.frequency;
  let a = o.amplitude;
  for (let i = 0; i < MAX_OCTAVES; i++) {
    if (i >= octaves) break;
    const w = footprint > 0 ? octaveWeight(f, footprint) : 1;
    if (w > 0) {
      perlin(cell(f * x, phase[0]), cell(f * y, phase[1]), cell(f * z, phase[2]), NG, shift);
      const aw = a * w;
      const s = sign(NG[0]);
      for (let k = 0; k < 4; k++) {
        const term = aw * (k === 0 ? NG[0] : f * NG[k]); // term = (a w) vec4(n.x, f n.yzw)
        fbmSum[k] += term;
        turbulenceSum[k] += s * term;
      }
    }
    f *= o.lacunarity;
    a *= o.persistence;
  }
  return { fbm: fbmSum, turbulence: turbulenceSum };
}

const dot3 = (v: Vec3Tuple, x: number, y: number, z: number): number => v[0] * x + v[1] * y + v[2] * z;

/** fractal.glsl marbleValue: |sin(k · dot(axis, p) + s · fbm)|. */
export function marbleValue(fbmValue: number, x: number, y: number, z: number, m: MarbleOptions): number {
  return Math.abs(Math.sin(m.k * dot3(m.axis, x, y, z) + m.s * fbmValue));
}

/** fractal.glsl marbleGradient: [marble, sign(sin T) cos T (k·axis + s ∇fbm)] from [fbm, ∇fbm]. */
export function marbleGradient(n: NoiseGrad, x: number, y: number, z: number, m: MarbleOptions): NoiseGrad {
  const theta = m.k * dot3(m.axis, x, y, z) + m.s * n[0];
  const sinTheta = Math.sin(theta);
  const sc = sign(sinTheta) * Math.cos(theta);
  return [
    Math.abs(sinTheta),
    sc * (m.k * m.axis[0] + m.s * n[1]),
    sc * (m.k * m.axis[1] + m.s * n[2]),
    sc * (m.k * m.axis[2] + m.s * n[3]),
  ];
}

/** fBm: Σ a_i · cnoise(f_i · p). */
export function fbm(x: number, y: number, z: number, o: FractalOptions = THESIS_TURBULENCE): number {
  return octaveSums(x, y, z, o)[0];
}

/** Turbulence: Σ a_i · |cnoise(f_i · p)| (≥ 0). */
export function turbulence(x: number, y: number, z: number, o: FractalOptions = THESIS_TURBULENCE): number {
  return octaveSums(x, y, z, o)[1];
}

/** Marble: |sin(k · dot(axis, p) + s · fbm(p))|, in [0, 1]. */
export function marble(
  x: number,
  y: number,
  z: number,
  o: FractalOptions = THESIS_TURBULENCE,
  m: MarbleOptions = THESIS_MARBLE,
): number {
  return marbleValue(fbm(x, y, z, o), x, y, z, m);
}

/** [fbm, ∇fbm], ∇fbm = Σ a_i f_i ∇cnoise(f_i p). */
export function fbmGrad(x: number, y: number, z: number, o: FractalOptions = THESIS_TURBULENCE): NoiseGrad {
  return octaveSumsGrad(x, y, z, o).fbm;
}

/** [turbulence, ∇turbulence], ∇ = Σ a_i f_i sign(n_i) ∇n_i (not differentiable where an n_i = 0). */
export function turbulenceGrad(x: number, y: number, z: number, o: FractalOptions = THESIS_TURBULENCE): NoiseGrad {
  return octaveSumsGrad(x, y, z, o).turbulence;
}

/** [marble, ∇marble], ∇ = sign(sin T) cos T (k·axis + s ∇fbm) (not differentiable where sin T = 0). */
export function marbleGrad(
  x: number,
  y: number,
  z: number,
  o: FractalOptions = THESIS_TURBULENCE,
  m: MarbleOptions = THESIS_MARBLE,
): NoiseGrad {
  return marbleGradient(fbmGrad(x, y, z, o), x, y, z, m);
}

/** Band-limited fbm: octave i weighted by octaveWeight(f_i, footprint); footprint 0 = fbm. */
export function fbmBL(x: number, y: number, z: number, o: FractalOptions, footprint: number): number {
  return octaveSums(x, y, z, o, footprint)[0];
}

/** Band-limited turbulence; footprint 0 = turbulence. */
export function turbulenceBL(x: number, y: number, z: number, o: FractalOptions, footprint: number): number {
  return octaveSums(x, y, z, o, footprint)[1];
}

/** Band-limited marble (its fBm is band-limited); footprint 0 = marble. */
export function marbleBL(
  x: number,
  y: number,
  z: number,
  o: FractalOptions,
  m: MarbleOptions,
  footprint: number,
): number {
  return marbleValue(fbmBL(x, y, z, o, footprint), x, y, z, m);
}

/** Band-limited fbmGrad; footprint 0 = fbmGrad. */
export function fbmGradBL(x: number, y: number, z: number, o: FractalOptions, footprint: number): NoiseGrad {
  return octaveSumsGrad(x, y, z, o, footprint).fbm;
}

/** Band-limited turbulenceGrad; footprint 0 = turbulenceGrad. */
export function turbulenceGradBL(x: number, y: number, z: number, o: FractalOptions, footprint: number): NoiseGrad {
  return octaveSumsGrad(x, y, z, o, footprint).turbulence;
}

/** Band-limited marbleGrad; footprint 0 = marbleGrad. */
export function marbleGradBL(
  x: number,
  y: number,
  z: number,
  o: FractalOptions,
  m: MarbleOptions,
  footprint: number,
): NoiseGrad {
  return marbleGradient(fbmGradBL(x, y, z, o, footprint), x, y, z, m);
}
