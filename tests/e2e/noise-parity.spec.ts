// Noise parity on the GPU (WebGL2; SwiftShader in CI):
//   1. our cnoise / snoise (src/shaders/noise/*.glsl) against the glsl-noise reference files
//      (node_modules/glsl-noise/classic/3d.glsl, simplex/3d.glsl), each compiled as-is into its
//      own program, at the same float32 points;
//   2. every GLSL noise function against its CPU mirror in src/math/noise.ts;
//   3. that the harness can fail: a deliberately different function is reported as different.
// Points: three 64×64 RGBA32F textures (one texel per point); results come back through an
// RGBA32F framebuffer with readPixels(FLOAT). The app is not involved (about:blank, own canvas).

import { expect, test, type Page } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import * as N from '../../src/math/noise';
import { compare, evalFragment, evaluateOnGpu, loadShaderSources, range, repoRoot, type Stats } from './gpu-eval';

const f32 = Math.fround;
const SIZE = 64;
const COUNT = SIZE * SIZE;

// ---- sample points (float32, deterministic) -------------------------------------------------

function mulberry32(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

// Small offsets from a lattice coordinate, both sides, down to float32 resolution near 0.
const OFFSETS = [0, 0, 0, 1e-7, -1e-7, 1e-6, -1e-6, 1e-4, -1e-4, 1e-2, -1e-2, 0.25, -0.25];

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
      const iv = [lattice(), lattice(), lattice()];
      const t = (iv[0] + iv[1] + iv[2]) / 6;
      p = [iv[0] - t + pick(), iv[1] - t + pick(), iv[2] - t + pick()];
    }
    xyzw.push(f32(p[0]), f32(p[1]), f32(p[2]), 0);
  }
  return { name, xyzw, random: range(0, nRandom), lattice: range(nRandom, COUNT) };
}

const WIDE = pointSet('[-50,50]^3', 1, 50, 2048, 1, true); // reference parity
const MID = pointSet('[-10,10]^3', 2, 10, 3072, 1, true); // cnoise / snoise mirror
const SMALL = pointSet('[-1,1]^3', 3, 1, 3072, 1 / 32, false); // fractals; 1/32 = cell of octave 4 at frequency 4
const SETS = [WIDE, MID, SMALL];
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

type Cpu = (x: number, y: number, z: number) => ArrayLike<number>;

interface MirrorCheck {
  readonly name: string;
  /** vec4 GLSL expression of p */
  readonly glsl: string;
  readonly cpu: Cpu;
  /** compared components: 1 (value) or 4 (value, gradient) */
  readonly comps: 1 | 4;
  readonly set: PointSet;
  /** which points of the set; default: all */
  readonly points?: 'random' | 'lattice';
  /** max error of the value (component 0) and of the gradient (1..3) */
  readonly tol: readonly [value: number, gradient: number];
  /** 'abs': |gpu − cpu|; 'scaled': |gpu − cpu| / max(1, |cpu|) */
  readonly metric: 'abs' | 'scaled';
}

const v1 = (f: (x: number, y: number, z: number) => number): Cpu => (x, y, z) => [f(x, y, z)];

const MIRROR: MirrorCheck[] = [
  { name: 'cnoise', glsl: 'vec4(cnoise(p), 0.0, 0.0, 0.0)', cpu: v1(N.cnoise), comps: 1, set: MID, tol: [5e-6, 0], metric: 'abs' },
  { name: 'cnoise [-50,50]', glsl: 'vec4(cnoise(p), 0.0, 0.0, 0.0)', cpu: v1(N.cnoise), comps: 1, set: WIDE, tol: [5e-6, 0], metric: 'abs' },
  { name: 'cnoiseGrad', glsl: 'cnoiseGrad(p)', cpu: N.cnoiseGrad, comps: 4, set: MID, tol: [5e-6, 5e-6], metric: 'abs' },
  { name: 'snoise', glsl: 'vec4(snoise(p), 0.0, 0.0, 0.0)', cpu: v1(N.snoise), comps: 1, set: MID, tol: [4e-6, 0], metric: 'abs' },
  { name: 'snoiseGrad', glsl: 'snoiseGrad(p)', cpu: N.snoiseGrad, comps: 4, set: MID, tol: [4e-6, 2e-5], metric: 'abs' },
  { name: 'fbm', glsl: `vec4(fbm(p, ${T_GLSL}), 0.0, 0.0, 0.0)`, cpu: v1((x, y, z) => N.fbm(x, y, z, T)), comps: 1, set: SMALL, tol: [1e-6, 0], metric: 'abs' },
  { name: 'turbulence', glsl: `vec4(turbulence(p, ${T_GLSL}), 0.0, 0.0, 0.0)`, cpu: v1((x, y, z) => N.turbulence(x, y, z, T)), comps: 1, set: SMALL, tol: [1e-6, 0], metric: 'abs' },
  { name: 'marble', glsl: `vec4(marble(p, ${T_GLSL}, ${M1_GLSL}), 0.0, 0.0, 0.0)`, cpu: v1((x, y, z) => N.marble(x, y, z, T, M1)), comps: 1, set: SMALL, tol: [2e-4, 0], metric: 'scaled' },
  { name: 'fbmGrad', glsl: `fbmGrad(p, ${T_GLSL})`, cpu: (x, y, z) => N.fbmGrad(x, y, z, T), comps: 4, set: SMALL, tol: [1e-6, 1e-4], metric: 'abs' },
  { name: 'turbulenceGrad', glsl: `turbulenceGrad(p, ${T_GLSL})`, cpu: (x, y, z) => N.turbulenceGrad(x, y, z, T), comps: 4, set: SMALL, tol: [1e-6, 1e-4], metric: 'abs' },
  { name: 'turbulenceGrad (1.5, 0.8, 0.6, 1.9, 6)', glsl: `turbulenceGrad(p, ${O2_GLSL})`, cpu: (x, y, z) => N.turbulenceGrad(x, y, z, O2), comps: 4, set: SMALL, tol: [1e-6, 1e-4], metric: 'abs' },
  { name: 'marbleGrad', glsl: `marbleGrad(p, ${T_GLSL}, ${M1_GLSL})`, cpu: (x, y, z) => N.marbleGrad(x, y, z, T, M1), comps: 4, set: SMALL, tol: [2e-4, 2e-4], metric: 'scaled' },
  { name: 'marbleGrad (axis 0.48,0.6,0.64; k 3; s 2)', glsl: `marbleGrad(p, ${T_GLSL}, ${M2_GLSL})`, cpu: (x, y, z) => N.marbleGrad(x, y, z, T, M2), comps: 4, set: SMALL, tol: [2e-4, 2e-4], metric: 'scaled' },
  { name: 'fbmGradBL (footprint 0.011)', glsl: `fbmGradBL(p, ${T_GLSL}, ${FP_GLSL})`, cpu: (x, y, z) => N.fbmGradBL(x, y, z, T, FOOTPRINT), comps: 4, set: SMALL, tol: [1e-6, 1e-4], metric: 'abs' },
  { name: 'turbulenceBL (footprint 0.011)', glsl: `vec4(turbulenceBL(p, ${T_GLSL}, ${FP_GLSL}), 0.0, 0.0, 0.0)`, cpu: v1((x, y, z) => N.turbulenceBL(x, y, z, T, FOOTPRINT)), comps: 1, set: SMALL, tol: [1e-6, 0], metric: 'abs' },
  { name: 'marbleGradBL (footprint 0.011)', glsl: `marbleGradBL(p, ${T_GLSL}, ${M2_GLSL}, ${FP_GLSL})`, cpu: (x, y, z) => N.marbleGradBL(x, y, z, T, M2, FOOTPRINT), comps: 4, set: SMALL, tol: [2e-4, 2e-4], metric: 'scaled' },
];

// Extra modes of our program, after the MIRROR ones.
const EXTRA = {
  cnoise: 'vec4(cnoise(p), 0.0, 0.0, 0.0)',
  snoise: 'vec4(snoise(p), 0.0, 0.0, 0.0)',
  shifted: 'vec4(cnoise(p + vec3(0.5)), 0.0, 0.0, 0.0)', // deliberately different
  fbmGrad: `fbmGrad(p, ${T_GLSL})`,
};
const OUR_MODES = [...MIRROR.map((c) => c.glsl), ...Object.values(EXTRA)];
const extraMode = (k: keyof typeof EXTRA): number => MIRROR.length + Object.keys(EXTRA).indexOf(k);

// ---- one GPU run for the whole file ----------------------------------------------------------

let page: Page;
let renderer = '';
let ours: Float32Array[][]; // [mode][set]
let refClassic: Float32Array[]; // [set]
let refSimplex: Float32Array[]; // [set]
let gpuMs = 0;

const fmt = (x: number): string => (x === 0 ? '0' : x.toExponential(2));
const maxOf = (xs: readonly number[], from = 0): number => Math.max(0, ...xs.slice(from));
const pointsOf = (s: PointSet, which?: 'random' | 'lattice'): number[] => (which ? s[which] : ALL);
const at = (s: PointSet, i: number): [number, number, number] => [s.xyzw[4 * i], s.xyzw[4 * i + 1], s.xyzw[4 * i + 2]];

test.beforeAll(async ({ browser }) => {
  const t0 = Date.now();
  const sources = loadShaderSources();
  const glslNoise = (f: string): string => readFileSync(join(repoRoot, 'node_modules', 'glsl-noise', f), 'utf8');
  const oursFs = evalFragment(
    { includes: ['noise/common.glsl', 'noise/perlin.glsl', 'noise/simplex.glsl', 'noise/fractal.glsl'], modes: OUR_MODES },
    sources,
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
      { name: 'ours', fragment: oursFs, modes: OUR_MODES.length },
      { name: 'glsl-noise classic/3d.glsl', fragment: classicFs, modes: 1 },
      { name: 'glsl-noise simplex/3d.glsl', fragment: simplexFs, modes: 1 },
    ],
    pointSets: SETS.map((s) => s.xyzw),
    size: SIZE,
  });
  renderer = res.renderer;
  ours = res.results[0];
  refClassic = res.results[1][0];
  refSimplex = res.results[2][0];
  gpuMs = Date.now() - t0;
  console.log(`GPU: ${renderer}; ${OUR_MODES.length + 2} modes × ${SETS.length} sets of ${COUNT} points in ${gpuMs} ms`);
});

test.afterAll(async () => {
  await page?.close();
});

// ---- 1. reference parity ---------------------------------------------------------------------

for (const [name, mode, ref] of [
  ['cnoise ≡ glsl-noise classic/3d.glsl', 'cnoise', () => refClassic],
  ['snoise ≡ glsl-noise simplex/3d.glsl', 'snoise', () => refSimplex],
] as const) {
  test(`reference parity: ${name}`, () => {
    for (const s of SETS) {
      const reference = ref()[SETS.indexOf(s)];
      const st = compare(ours[extraMode(mode)][SETS.indexOf(s)], (i) => [reference[4 * i]], ALL, 1);
      console.log(`${name} on ${s.name}: ${st.points} points, max |diff| ${fmt(st.maxAbs[0])}${st.identical ? ' (bit-identical)' : ''}`);
      expect(st.points).toBeGreaterThanOrEqual(4096);
      expect(st.maxAbs[0], `max |diff| on ${s.name}, worst at ${at(s, st.worst)}`).toBeLessThanOrEqual(1e-5);
    }
  });
}

// ---- 2. GPU ≡ CPU mirror ---------------------------------------------------------------------

const report: string[] = [];
for (const [m, c] of MIRROR.entries()) {
  test(`CPU mirror: ${c.name}`, () => {
    const s = c.set;
    const gpu = ours[m][SETS.indexOf(s)];
    const st: Stats = compare(gpu, (i) => c.cpu(...at(s, i)), pointsOf(s, c.points), c.comps);
    const err = c.metric === 'abs' ? st.maxAbs : st.maxScaled;
    const value = err[0];
    const gradient = maxOf(err, 1);
    const line = `${c.name.padEnd(44)} ${s.name.padEnd(11)} ${String(st.points).padStart(5)} pts  ${c.metric.padEnd(6)} value ${fmt(value).padEnd(8)}${c.comps === 4 ? ` gradient ${fmt(gradient)}` : ''}`;
    report.push(line);
    console.log(line);
    const where = `worst at p = (${at(s, st.worst).join(', ')})`;
    expect(value, `${c.name} value, ${where}`).toBeLessThanOrEqual(c.tol[0]);
    if (c.comps === 4) expect(gradient, `${c.name} gradient, ${where}`).toBeLessThanOrEqual(c.tol[1]);
  });
}

// ---- 3. the harness can tell functions apart -------------------------------------------------

test('sanity: a deliberately different function is detected', () => {
  const w = SETS.indexOf(WIDE);
  // GPU vs GPU: cnoise(p + 0.5) against the reference cnoise(p).
  const shifted = compare(ours[extraMode('shifted')][w], (i) => [refClassic[w][4 * i]], ALL, 1);
  console.log(`cnoise(p + 0.5) vs reference cnoise(p): max |diff| ${fmt(shifted.maxAbs[0])}`);
  expect(shifted.maxAbs[0]).toBeGreaterThan(0.01);
  // GPU vs CPU: our GPU cnoise against the CPU mirror at p + 0.5.
  const m = SETS.indexOf(MID);
  const cpuShifted = compare(ours[extraMode('cnoise')][m], (i) => {
    const [x, y, z] = at(MID, i);
    return [N.cnoise(x + 0.5, y + 0.5, z + 0.5)];
  }, ALL, 1);
  expect(cpuShifted.maxAbs[0]).toBeGreaterThan(0.01);
  // The band limit at footprint 0.011 really removes part of octave 4.
  const sm = SETS.indexOf(SMALL);
  const blIndex = MIRROR.findIndex((c) => c.name.startsWith('fbmGradBL'));
  const bl = compare(ours[blIndex][sm], (i) => [ours[extraMode('fbmGrad')][sm][4 * i]], ALL, 1);
  expect(bl.maxAbs[0]).toBeGreaterThan(0.01);
  // A NaN on the GPU side is an infinite error, not a silent pass.
  const nan = compare(new Float32Array([Number.NaN, 0, 0, 0]), () => [0], [0], 1);
  expect(nan.maxAbs[0]).toBe(Infinity);
});

test.afterAll(() => {
  if (report.length) console.log(`\nGPU ≡ CPU mirror (${renderer}):\n${report.join('\n')}`);
});
