// Noise parity on the GPU (WebGL2; SwiftShader in CI):
//   1. our cnoise (src/shaders/noise/perlin.glsl, unshifted lattice) and snoise (test-only,
//      tests/glsl/noise/simplex.glsl) against the glsl-noise reference files
//      (node_modules/glsl-noise/classic/3d.glsl, simplex/3d.glsl), each compiled as-is into its
//      own program, at the same float32 points;
//   2. every GLSL noise function against its CPU mirror in src/math/noise.ts, including the
//      app's field at frequency 64 with 8 octaves for seeds 0 and 999 (the seed moves the
//      lattice, not p, so both meet one tolerance; the old offset of p is shown to fail it);
//   3. that the harness can fail: a deliberately different function is reported as different.
// Points: three 64×64 RGBA32F textures (one texel per point); results come back through an
// RGBA32F framebuffer with readPixels(FLOAT). The app is not involved (about:blank, own canvas).

import { mulberry32 } from '../random';
import { expect, test, type Page } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import * as N from '../../src/math/noise';
import { compare, evalFragment, evaluateOnGpu, loadShaderSources, range, repoRoot, type Stats } from './gpu-eval';

const f32 = Math.fround;
const SIZE = 64;
const COUNT = SIZE * SIZE;

// ---- sample points (float32, deterministic) -------------------------------------------------


// Small offsets from a lattice coordinate, both sides, down to float32 resolution near 0.
const OFFSETS = [0, 0, 0, 1e-7, -1e-7, 1e-6, -1e-6, 1e-4, -1e-4, 1e-2, -1e-2];

interface PointSet {
  readonly name: string;
  /** xyzw per point (w = 0), float32 values */
  readonly xyzw: number[];
  /** indices of uniformly random points */
  readonly random: number[];
  /** indices of points at or near lattice points */
  readonly lattice: number[];
}

/**
 * `nRandom` uniform points in [-r, r]^3, then points near lattice points: integer points scaled
 * by `cell` (|coordinate| ≤ r) plus, with `simplex`, the second half near vertices of the
 * skewed simplex lattice (v = i − (i.x + i.y + i.z) / 6).
 */
function pointSet(name: string, seed: number, r: number, nRandom: number, cell: number, simplex: boolean): PointSet {
  const rnd = mulberry32(seed);
  const pick = (): number => OFFSETS[Math.floor(rnd() * OFFSETS.length)];
  const lattice = (): number => Math.round((2 * rnd() - 1) * (r / cell - 1)) * cell;
  const xyzw: number[] = [];
  for (let i = 0; i < COUNT; i++) {
    let p: [number, number, number];
    if (i < nRandom) p = [(2 * rnd() - 1) * r, (2 * rnd() - 1) * r, (2 * rnd() - 1) * r];
    else if (!simplex || i < (nRandom + COUNT) / 2) p = [lattice() + pick(), lattice() + pick(), lattice() + pick()];
    else {
      let v: number[];
      do {
        const iv = [lattice(), lattice(), lattice()];
        const t = (iv[0] + iv[1] + iv[2]) / 6;
        v = iv.map((c) => c - t);
      } while (v.some((c) => Math.abs(c) > r - 0.5)); // stay inside [-r, r]^3
      p = [v[0] + pick(), v[1] + pick(), v[2] + pick()];
    }
    if (p.some((c) => !(Math.abs(c) <= r))) throw new Error(`point ${p} outside [-${r}, ${r}]^3`);
    xyzw.push(f32(p[0]), f32(p[1]), f32(p[2]), 0);
  }
  return { name, xyzw, random: range(0, nRandom), lattice: range(nRandom, COUNT) };
}

const WIDE = pointSet('[-50,50]^3', 1, 50, 2048, 1, true); // reference parity
const MID = pointSet('[-10,10]^3', 2, 10, 3072, 1, true); // cnoise / snoise mirror
const SMALL = pointSet('[-1,1]^3', 3, 1, 3072, 1 / 32, false); // fractals; 1/32 = cell of octave 4 at frequency 4
const UNIT = pointSet('[-1,1]^3 random', 4, 1, COUNT, 1, false); // the high-frequency field
const SETS = [WIDE, MID, SMALL, UNIT];
const ALL = range(0, COUNT);

// ---- what is evaluated -----------------------------------------------------------------------

const T = N.THESIS_TURBULENCE; // frequency 4, amplitude 0.5, persistence 0.5, lacunarity 2, 4 octaves
const T_GLSL = '4.0, 0.5, 0.5, 2.0, 4';
const O2 = { frequency: f32(1.5), amplitude: f32(0.8), persistence: f32(0.6), lacunarity: f32(1.9), octaves: 6 };
const O2_GLSL = '1.5, 0.8, 0.6, 1.9, 6';
const M1 = N.THESIS_MARBLE; // axis x, k 1, s 1
const M1_GLSL = 'vec3(1.0, 0.0, 0.0), 1.0, 1.0';
const M2 = { axis: [f32(0.48), f32(0.6), f32(0.64)] as const, k: 3, s: 2 };
const M2_GLSL = 'vec3(0.48, 0.6, 0.64), 3.0, 2.0';
const FOOTPRINT = f32(0.011); // octave weights 1, 1, 1, 0.41 (f·footprint = 0.044 … 0.352)
const FP_GLSL = '0.011';
/** NoiseParams of noise/field.glsl: thesis octaves, marble axis x, k 1, s 1, seed 0. */
const FIELD_GLSL = 'NoiseParams(4.0, 0.5, 0.5, 2.0, vec3(1.0, 0.0, 0.0), 1.0, 1.0, 0)';
/** A lattice shift of cnoise (seed 1's). */
const SHIFT = N.seedLattice(1).shift;
const SHIFT_GLSL = `vec3(${SHIFT.map((c) => c.toFixed(1)).join(', ')})`;

type Cpu = (x: number, y: number, z: number) => ArrayLike<number>;
type Filter = (x: number, y: number, z: number) => boolean;

interface MirrorCheck {
  readonly name: string;
  /** vec4 GLSL expression of p */
  readonly glsl: string;
  readonly cpu: Cpu;
  /** compared components: 1 (value) or 4 (value, gradient) */
  readonly comps: 1 | 4;
  readonly set: PointSet;
  /** 'random': only the uniformly random points of the set (default: all its points) */
  readonly subset?: 'random';
  /** points left out (where the function is not differentiable), with the reason */
  readonly exclude?: { readonly why: string; readonly at: Filter };
  /** max error of the value (component 0) and of the gradient (1..3) */
  readonly tol: readonly [value: number, gradient: number];
  /** 'abs': |gpu − cpu|; 'scaled': |gpu − cpu| / max(1, |cpu|) */
  readonly metric: 'abs' | 'scaled';
}

const v1 = (f: (x: number, y: number, z: number) => number): Cpu => (x, y, z) => [f(x, y, z)];

/** Turbulence's kinks: some octave's noise within 1e-5 of 0, where sign(n_i) (and so the gradient) flips. */
const turbulenceKink = (o: N.FractalOptions): { why: string; at: Filter } => ({
  why: 'some |cnoise(f_i p)| < 1e-5 (kink of |n|)',
  at: (x, y, z) => {
    const { shift, phase } = N.seedLattice(o.seed ?? 0);
    let f = o.frequency;
    for (let i = 0; i < o.octaves; i++, f *= o.lacunarity) {
      if (Math.abs(N.cnoise(f * x + phase[0], f * y + phase[1], f * z + phase[2], shift)) < 1e-5) return true;
    }
    return false;
  },
});
/** Marble's kinks: |sin T| < 1e-3 (the GPU's sin is good to ~2e-4), where sign(sin T) flips. */
const marbleKink = (o: N.FractalOptions, m: N.MarbleOptions, footprint = 0): { why: string; at: Filter } => ({
  why: '|sin T| < 1e-3 (kink of |sin|)',
  at: (x, y, z) =>
    Math.abs(Math.sin(m.k * (m.axis[0] * x + m.axis[1] * y + m.axis[2] * z) + m.s * N.fbmBL(x, y, z, o, footprint))) < 1e-3,
});

// Tolerances: the noise author's measurements (src/math/noise.ts header), except where this
// test measured more (SwiftShader Subzero via ANGLE/Vulkan, Debian's Chromium): then the
// comment gives the measured maximum.
// fbm-family values: the author's 1e-6 is exceeded slightly here: measured 1.15e-6 (thesis
// octaves, fbm / turbulence / fbmGradBL / turbulenceBL), so 1.5e-6.
const FRACTAL_VALUE = 1.5e-6;
const MIRROR: MirrorCheck[] = [
  { name: 'cnoise', glsl: 'vec4(cnoise(p, vec3(0.0)), 0.0, 0.0, 0.0)', cpu: v1(N.cnoise), comps: 1, set: MID, tol: [5e-6, 0], metric: 'abs' },
  { name: 'cnoise [-50,50]', glsl: 'vec4(cnoise(p, vec3(0.0)), 0.0, 0.0, 0.0)', cpu: v1(N.cnoise), comps: 1, set: WIDE, tol: [5e-6, 0], metric: 'abs' },
  { name: 'cnoiseGrad', glsl: 'cnoiseGrad(p, vec3(0.0))', cpu: (x, y, z) => N.cnoiseGrad(x, y, z), comps: 4, set: MID, tol: [5e-6, 5e-6], metric: 'abs' },
  { name: `cnoiseGrad (shift ${SHIFT})`, glsl: `cnoiseGrad(p, ${SHIFT_GLSL})`, cpu: (x, y, z) => N.cnoiseGrad(x, y, z, SHIFT), comps: 4, set: MID, tol: [5e-6, 5e-6], metric: 'abs' },
  // Simplex on random points only. At (near-)ties of the simplex lattice (integer points, points
  // on simplex faces) the mirror's float64 skew picks another simplex than the GPU's float32 one
  // and the noise is discontinuous there (up to ~1.5 at exact ties, where the reference's i1/i2
  // degenerate); the near-lattice numbers are logged, not asserted (see the test below).
  { name: 'snoise', glsl: 'vec4(snoise(p), 0.0, 0.0, 0.0)', cpu: v1(N.snoise), comps: 1, set: MID, subset: 'random', tol: [4e-6, 0], metric: 'abs' },
  { name: 'snoiseGrad', glsl: 'snoiseGrad(p)', cpu: N.snoiseGrad, comps: 4, set: MID, subset: 'random', tol: [4e-6, 2e-5], metric: 'abs' },
  { name: 'fbm', glsl: `vec4(fbm(p, ${T_GLSL}), 0.0, 0.0, 0.0)`, cpu: v1((x, y, z) => N.fbm(x, y, z, T)), comps: 1, set: SMALL, tol: [FRACTAL_VALUE, 0], metric: 'abs' },
  { name: 'turbulence', glsl: `vec4(turbulence(p, ${T_GLSL}), 0.0, 0.0, 0.0)`, cpu: v1((x, y, z) => N.turbulence(x, y, z, T)), comps: 1, set: SMALL, tol: [FRACTAL_VALUE, 0], metric: 'abs' },
  { name: 'marble', glsl: `vec4(marble(p, ${T_GLSL}, ${M1_GLSL}), 0.0, 0.0, 0.0)`, cpu: v1((x, y, z) => N.marble(x, y, z, T, M1)), comps: 1, set: SMALL, tol: [2e-4, 0], metric: 'scaled' },
  { name: 'fbmGrad', glsl: `fbmGrad(p, ${T_GLSL})`, cpu: (x, y, z) => N.fbmGrad(x, y, z, T), comps: 4, set: SMALL, tol: [FRACTAL_VALUE, 1e-4], metric: 'abs' },
  { name: 'turbulenceGrad', glsl: `turbulenceGrad(p, ${T_GLSL})`, cpu: (x, y, z) => N.turbulenceGrad(x, y, z, T), comps: 4, set: SMALL, exclude: turbulenceKink(T), tol: [FRACTAL_VALUE, 1e-4], metric: 'abs' },
  // Non-power-of-2 frequency/lacunarity: f·p is rounded on the GPU. Value measured 1.83e-6, so 2.5e-6.
  { name: 'turbulenceGrad (1.5, 0.8, 0.6, 1.9, 6)', glsl: `turbulenceGrad(p, ${O2_GLSL})`, cpu: (x, y, z) => N.turbulenceGrad(x, y, z, O2), comps: 4, set: SMALL, exclude: turbulenceKink(O2), tol: [2.5e-6, 1e-4], metric: 'abs' },
  { name: 'marbleGrad', glsl: `marbleGrad(p, ${T_GLSL}, ${M1_GLSL})`, cpu: (x, y, z) => N.marbleGrad(x, y, z, T, M1), comps: 4, set: SMALL, exclude: marbleKink(T, M1), tol: [2e-4, 2e-4], metric: 'scaled' },
  { name: 'marbleGrad (axis 0.48,0.6,0.64; k 3; s 2)', glsl: `marbleGrad(p, ${T_GLSL}, ${M2_GLSL})`, cpu: (x, y, z) => N.marbleGrad(x, y, z, T, M2), comps: 4, set: SMALL, exclude: marbleKink(T, M2), tol: [2e-4, 2e-4], metric: 'scaled' },
  { name: 'fbmGradBL (footprint 0.011)', glsl: `fbmGradBL(p, ${T_GLSL}, ${FP_GLSL})`, cpu: (x, y, z) => N.fbmGradBL(x, y, z, T, FOOTPRINT), comps: 4, set: SMALL, tol: [FRACTAL_VALUE, 1e-4], metric: 'abs' },
  { name: 'turbulenceBL (footprint 0.011)', glsl: `vec4(turbulenceBL(p, ${T_GLSL}, ${FP_GLSL}), 0.0, 0.0, 0.0)`, cpu: v1((x, y, z) => N.turbulenceBL(x, y, z, T, FOOTPRINT)), comps: 1, set: SMALL, tol: [FRACTAL_VALUE, 0], metric: 'abs' },
  { name: 'marbleGradBL (footprint 0.011)', glsl: `marbleGradBL(p, ${T_GLSL}, ${M2_GLSL}, ${FP_GLSL})`, cpu: (x, y, z) => N.marbleGradBL(x, y, z, T, M2, FOOTPRINT), comps: 4, set: SMALL, exclude: marbleKink(T, M2, FOOTPRINT), tol: [2e-4, 2e-4], metric: 'scaled' },
  // noise/field.glsl: the app's one-loop field (fBm, turbulence and marble together, 4 octaves
  // by its NOISE_OCTAVES default) must equal the separate band-limited fractals.
  { name: 'noiseField.fbm (footprint 0.011)', glsl: `noiseField(p, ${FIELD_GLSL}, ${FP_GLSL}).fbm`, cpu: (x, y, z) => N.fbmGradBL(x, y, z, T, FOOTPRINT), comps: 4, set: SMALL, tol: [FRACTAL_VALUE, 1e-4], metric: 'abs' },
  { name: 'noiseField.turbulence (footprint 0.011)', glsl: `noiseField(p, ${FIELD_GLSL}, ${FP_GLSL}).turbulence`, cpu: (x, y, z) => N.turbulenceGradBL(x, y, z, T, FOOTPRINT), comps: 4, set: SMALL, exclude: turbulenceKink(T), tol: [FRACTAL_VALUE, 1e-4], metric: 'abs' },
  { name: 'noiseField.marble (footprint 0.011)', glsl: `noiseField(p, ${FIELD_GLSL}, ${FP_GLSL}).marble`, cpu: (x, y, z) => N.marbleGradBL(x, y, z, T, M1, FOOTPRINT), comps: 4, set: SMALL, exclude: marbleKink(T, M1, FOOTPRINT), tol: [2e-4, 2e-4], metric: 'scaled' },
  { name: 'noiseFieldValue.fbm (no band limit)', glsl: `vec4(noiseFieldValue(p, ${FIELD_GLSL}, 0.0).fbm.x, 0.0, 0.0, 0.0)`, cpu: v1((x, y, z) => N.fbm(x, y, z, T)), comps: 1, set: SMALL, tol: [FRACTAL_VALUE, 0], metric: 'abs' },
];

// ---- the app's field at high frequency, seed 0 against seed 999 ------------------------------
// noise/field.glsl compiled with NOISE_OCTAVES 8, frequency 64 (octave frequencies 64 … 8192),
// lacunarity 2, no band limit, at uniformly random points of [-1, 1]^3 (the normalised model). The seed moves the lattice, so
// seed 999 must meet the tolerance of seed 0 on value and gradient; the old offset of p,
// p + 999 · (17.31, −29.17, 41.73), is evaluated too and must fail it.
const HF: N.FractalOptions = { frequency: 64, amplitude: 0.5, persistence: 0.5, lacunarity: 2, octaves: 8 };
const HF_SEEDS = [0, 999] as const;
const OLD_SEED_OFFSET = [17.31, -29.17, 41.73].map((c) => 999 * f32(c));
const hfParams = (seed: number): string => `NoiseParams(64.0, 0.5, 0.5, 2.0, vec3(1.0, 0.0, 0.0), 1.0, 1.0, ${seed})`;
const hfField = (x: number, y: number, z: number, seed: number): N.OctaveSums => N.octaveSumsGrad(x, y, z, { ...HF, seed });
// One tolerance for both seeds: relative (scaled) errors, since the gradients reach ~10^3 at
// these frequencies. Measured on SwiftShader (seed 0 / seed 999): fbm value 6.9e-7 / 5.4e-7,
// gradient 8.8e-5 / 9.2e-5; turbulence 7.5e-7 / 5.8e-7, 1.1e-4 / 1.3e-4; marble 1.9e-4 / 1.9e-4
// (the GPU's sin), 2.3e-4 / 2.1e-4. The old offset of p: fbm value 0.28, gradient 291.
const HF_TOL = {
  fbm: [FRACTAL_VALUE, 2e-4],
  turbulence: [FRACTAL_VALUE, 2e-4],
  marble: [2e-4, 3e-4],
} as const satisfies Record<string, readonly [number, number]>;
const HF_CHECKS: MirrorCheck[] = HF_SEEDS.flatMap((seed): MirrorCheck[] => [
  { name: `field fbm f=64 x8 seed ${seed}`, glsl: `noiseField(p, ${hfParams(seed)}, 0.0).fbm`, cpu: (x, y, z) => hfField(x, y, z, seed).fbm, comps: 4, set: UNIT, tol: HF_TOL.fbm, metric: 'scaled' },
  { name: `field turbulence f=64 x8 seed ${seed}`, glsl: `noiseField(p, ${hfParams(seed)}, 0.0).turbulence`, cpu: (x, y, z) => hfField(x, y, z, seed).turbulence, comps: 4, set: UNIT, exclude: turbulenceKink({ ...HF, seed }), tol: HF_TOL.turbulence, metric: 'scaled' },
  { name: `field marble f=64 x8 seed ${seed}`, glsl: `noiseField(p, ${hfParams(seed)}, 0.0).marble`, cpu: (x, y, z) => N.marbleGradient(hfField(x, y, z, seed).fbm, x, y, z, M1), comps: 4, set: UNIT, exclude: marbleKink({ ...HF, seed }, M1), tol: HF_TOL.marble, metric: 'scaled' },
]);
/** The old seed formula on the GPU against its own float64 mirror: must fail HF_TOL.fbm. */
const OLD_SEED = {
  glsl: `noiseField(p + float(999) * vec3(17.31, -29.17, 41.73), ${hfParams(0)}, 0.0).fbm`,
  cpu: (x: number, y: number, z: number): N.NoiseGrad => hfField(x + OLD_SEED_OFFSET[0], y + OLD_SEED_OFFSET[1], z + OLD_SEED_OFFSET[2], 0).fbm,
};
const FIELD8_MODES = [...HF_CHECKS.map((c) => c.glsl), OLD_SEED.glsl];

// Extra modes of our program, after the MIRROR ones.
const EXTRA = {
  cnoise: 'vec4(cnoise(p, vec3(0.0)), 0.0, 0.0, 0.0)',
  snoise: 'vec4(snoise(p), 0.0, 0.0, 0.0)',
  shifted: 'vec4(cnoise(p + vec3(0.5), vec3(0.0)), 0.0, 0.0, 0.0)', // deliberately different
  fbmGrad: `fbmGrad(p, ${T_GLSL})`,
};
const OUR_MODES = [...MIRROR.map((c) => c.glsl), ...Object.values(EXTRA)];
const extraMode = (k: keyof typeof EXTRA): number => MIRROR.length + Object.keys(EXTRA).indexOf(k);

const TEST_CHUNKS = {
  'test/noise-octaves-8.glsl': '#define NOISE_OCTAVES 8',
};

// ---- one GPU run for the whole file ----------------------------------------------------------

let page: Page;
let renderer = '';
let gpuMs = 0;

type ProgramName = 'ours' | 'field8' | 'classic' | 'simplex';
const PROGRAMS: readonly ProgramName[] = ['ours', 'field8', 'classic', 'simplex'];
// What is drawn: each mirror check on its point set, cnoise / snoise on every set (reference
// parity), the deliberately different function on WIDE, fbmGrad on SMALL (band-limit check).
const JOBS: Record<ProgramName, [mode: number, set: number][]> = {
  ours: [
    ...MIRROR.map((c, m): [number, number] => [m, SETS.indexOf(c.set)]),
    ...SETS.flatMap((_, k): [number, number][] => [[extraMode('cnoise'), k], [extraMode('snoise'), k]]),
    [extraMode('shifted'), SETS.indexOf(WIDE)],
    [extraMode('fbmGrad'), SETS.indexOf(SMALL)],
  ],
  field8: FIELD8_MODES.map((_, m): [number, number] => [m, SETS.indexOf(UNIT)]),
  classic: SETS.map((_, k): [number, number] => [0, k]),
  simplex: SETS.map((_, k): [number, number] => [0, k]),
};
const results = new Map<string, Float32Array>();
/** The GPU result of `program`'s mode on a point set (float32 RGBA per point). */
function gpu(program: ProgramName, mode: number, set: PointSet): Float32Array {
  const r = results.get(`${program}:${mode}:${SETS.indexOf(set)}`);
  if (!r) throw new Error(`not evaluated: ${program} mode ${mode} on ${set.name}`);
  return r;
}

const fmt = (x: number): string => (x === 0 ? '0' : x.toExponential(2));
const maxOf = (xs: readonly number[], from = 0): number => Math.max(0, ...xs.slice(from));
const at = (s: PointSet, i: number): [number, number, number] => [s.xyzw[4 * i], s.xyzw[4 * i + 1], s.xyzw[4 * i + 2]];

test.beforeAll(async ({ browser }) => {
  const t0 = Date.now();
  const sources = loadShaderSources();
  const glslNoise = (f: string): string => readFileSync(join(repoRoot, 'node_modules', 'glsl-noise', f), 'utf8');
  const oursFs = evalFragment(
    { includes: ['noise/simplex.glsl', 'noise/fractal-variants.glsl', 'noise/field.glsl'], modes: OUR_MODES },
    { ...sources, ...TEST_CHUNKS },
  );
  const field8Fs = evalFragment(
    { includes: ['test/noise-octaves-8.glsl', 'noise/field.glsl'], modes: FIELD8_MODES },
    { ...sources, ...TEST_CHUNKS },
  );
  // The reference files as they are, each in its own program (they define mod289 etc. too).
  const classicFs = evalFragment(
    { includes: ['glsl-noise/classic/3d.glsl'], modes: ['vec4(cnoise(p), 0.0, 0.0, 0.0)'] },
    { 'glsl-noise/classic/3d.glsl': glslNoise('classic/3d.glsl') },
  );
  const simplexFs = evalFragment(
    { includes: ['glsl-noise/simplex/3d.glsl'], modes: ['vec4(snoise(p), 0.0, 0.0, 0.0)'] },
    { 'glsl-noise/simplex/3d.glsl': glslNoise('simplex/3d.glsl') },
  );
  page = await browser.newPage();
  await page.goto('about:blank');
  const res = await evaluateOnGpu(page, {
    programs: [
      { name: 'ours', fragment: oursFs, jobs: JOBS.ours },
      { name: 'field, 8 octaves', fragment: field8Fs, jobs: JOBS.field8 },
      { name: 'glsl-noise classic/3d.glsl', fragment: classicFs, jobs: JOBS.classic },
      { name: 'glsl-noise simplex/3d.glsl', fragment: simplexFs, jobs: JOBS.simplex },
    ],
    pointSets: SETS.map((s) => s.xyzw),
    size: SIZE,
  });
  renderer = res.renderer;
  PROGRAMS.forEach((p, pi) => JOBS[p].forEach(([mode, set], j) => results.set(`${p}:${mode}:${set}`, res.results[pi][j])));
  gpuMs = Date.now() - t0;
  const draws = PROGRAMS.reduce((n, p) => n + JOBS[p].length, 0);
  console.log(`GPU: ${renderer}; ${draws} draws of ${COUNT} points in ${gpuMs} ms (compile ${Math.round(res.ms.compile)} ms, draw + read back ${Math.round(res.ms.draw)} ms)`);
});

test.afterAll(async () => {
  await page?.close();
});

// ---- 1. reference parity ---------------------------------------------------------------------

for (const [name, mode, ref] of [
  ['cnoise ≡ glsl-noise classic/3d.glsl', 'cnoise', 'classic'],
  ['snoise ≡ glsl-noise simplex/3d.glsl', 'snoise', 'simplex'],
] as const) {
  test(`reference parity: ${name}`, () => {
    for (const s of SETS) {
      const reference = gpu(ref, 0, s);
      const st = compare(gpu('ours', extraMode(mode), s), (i) => [reference[4 * i]], ALL, 1);
      console.log(`${name} on ${s.name}: ${st.points} points, max |diff| ${fmt(st.maxAbs[0])}${st.identical ? ' (bit-identical)' : ''}`);
      expect(st.points).toBeGreaterThanOrEqual(4096);
      expect(st.maxAbs[0], `max |diff| on ${s.name}, worst at ${at(s, st.worst)}`).toBeLessThanOrEqual(1e-5);
      // cnoise on the unshifted lattice (seed 0) is the reference statement for statement, so on
      // one GPU it is the same float32 function.
      if (mode === 'cnoise') expect(st.identical, `cnoise(p, vec3(0.0)) bit-identical to glsl-noise on ${s.name}`).toBe(true);
    }
  });
}

// ---- 2. GPU ≡ CPU mirror ---------------------------------------------------------------------

const report: string[] = [];
const describe = (c: MirrorCheck, st: Stats, excluded: number): string => {
  const err = c.metric === 'abs' ? st.maxAbs : st.maxScaled;
  const pts = `${st.points} pts${c.subset ? ` (${c.subset})` : ''}${excluded ? `, ${excluded} at kinks left out` : ''}`;
  return `${c.name.padEnd(42)} ${c.set.name.padEnd(11)} ${pts.padEnd(36)} ${c.metric.padEnd(6)} value ${fmt(err[0]).padEnd(8)}${c.comps === 4 ? ` gradient ${fmt(maxOf(err, 1))}` : ''}`;
};
for (const [program, checks] of [['ours', MIRROR], ['field8', HF_CHECKS]] as const) {
  for (const [m, c] of checks.entries()) {
    test(`CPU mirror: ${c.name}`, () => {
      const s = c.set;
      const candidates = c.subset ? s[c.subset] : ALL;
      const indices = c.exclude ? candidates.filter((i) => !c.exclude!.at(...at(s, i))) : candidates;
      const st = compare(gpu(program, m, s), (i) => c.cpu(...at(s, i)), indices, c.comps);
      const line = describe(c, st, candidates.length - indices.length);
      report.push(line);
      console.log(line);
      const err = c.metric === 'abs' ? st.maxAbs : st.maxScaled;
      const where = `worst at p = (${at(s, st.worst).join(', ')})`;
      // A guard against a filter that leaves out everything. The thesis turbulence loses the most,
      // 165 of 4096 (measured), almost all among SMALL's near-lattice points, where an octave's n ≈ 0.
      expect(candidates.length - indices.length, `points left out: ${c.exclude?.why}`).toBeLessThan(candidates.length / 10);
      expect(err[0], `${c.name} value, ${where}`).toBeLessThanOrEqual(c.tol[0]);
      if (c.comps === 4) expect(maxOf(err, 1), `${c.name} gradient, ${where}`).toBeLessThanOrEqual(c.tol[1]);
      if (c.subset === 'random') {
        // Not asserted (see MIRROR): the same comparison at the near-lattice points of the set.
        const g = gpu(program, m, s);
        const near = compare(g, (i) => c.cpu(...at(s, i)), s.lattice, c.comps);
        const over = s.lattice.filter((i) => {
          const st1 = compare(g, (j) => c.cpu(...at(s, j)), [i], c.comps);
          return st1.maxAbs[0] > c.tol[0] || maxOf(st1.maxAbs, 1) > c.tol[1];
        }).length;
        const note = `  (not asserted) ${c.name} at ${near.points} near-lattice points: value ${fmt(near.maxAbs[0])}${c.comps === 4 ? `, gradient ${fmt(maxOf(near.maxAbs, 1))}` : ''}; ${over} points over tolerance`;
        report.push(note);
        console.log(note);
      }
    });
  }
}

test('the old seed formula, an offset of p, fails the high-frequency tolerance that seed 999 meets', () => {
  const st = compare(gpu('field8', HF_CHECKS.length, UNIT), (i) => OLD_SEED.cpu(...at(UNIT, i)), ALL, 4);
  const line = `old seed offset p + 999·(17.31, −29.17, 41.73), field fbm f=64 x8: scaled value ${fmt(st.maxScaled[0])} gradient ${fmt(maxOf(st.maxScaled, 1))} (tolerance ${HF_TOL.fbm.map(fmt).join(', ')})`;
  report.push(line);
  console.log(line);
  expect(st.maxScaled[0]).toBeGreaterThan(HF_TOL.fbm[0]);
  expect(maxOf(st.maxScaled, 1)).toBeGreaterThan(HF_TOL.fbm[1]);
});

// ---- 3. the harness can tell functions apart -------------------------------------------------

test('sanity: a deliberately different function is detected', () => {
  // GPU vs GPU: cnoise(p + 0.5) against the reference cnoise(p).
  const reference = gpu('classic', 0, WIDE);
  const shifted = compare(gpu('ours', extraMode('shifted'), WIDE), (i) => [reference[4 * i]], ALL, 1);
  console.log(`cnoise(p + 0.5) vs reference cnoise(p): max |diff| ${fmt(shifted.maxAbs[0])}`);
  expect(shifted.maxAbs[0]).toBeGreaterThan(0.01);
  // GPU vs CPU: our GPU cnoise against the CPU mirror at p + 0.5.
  const cpuShifted = compare(gpu('ours', extraMode('cnoise'), MID), (i) => {
    const [x, y, z] = at(MID, i);
    return [N.cnoise(x + 0.5, y + 0.5, z + 0.5)];
  }, ALL, 1);
  console.log(`GPU cnoise(p) vs CPU cnoise(p + 0.5): max |diff| ${fmt(cpuShifted.maxAbs[0])}`);
  expect(cpuShifted.maxAbs[0]).toBeGreaterThan(0.01);
  // The band limit at footprint 0.011 really removes part of octave 4.
  const blIndex = MIRROR.findIndex((c) => c.name.startsWith('fbmGradBL'));
  const unlimited = gpu('ours', extraMode('fbmGrad'), SMALL);
  const bl = compare(gpu('ours', blIndex, SMALL), (i) => [unlimited[4 * i]], ALL, 1);
  console.log(`fbmGradBL(footprint 0.011) vs fbmGrad: max |diff| ${fmt(bl.maxAbs[0])}`);
  expect(bl.maxAbs[0]).toBeGreaterThan(0.01);
  // A NaN on the GPU side is an infinite error, not a silent pass.
  const nan = compare(new Float32Array([Number.NaN, 0, 0, 0]), () => [0], [0], 1);
  expect(nan.maxAbs[0]).toBe(Infinity);
});

test.afterAll(() => {
  if (report.length) console.log(`\nGPU ≡ CPU mirror (${renderer}):\n${report.join('\n')}`);
});

