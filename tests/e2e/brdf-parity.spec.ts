// BRDF parity on the GPU (WebGL2; SwiftShader here): the GLSL of src/shaders/brdf/*.glsl —
// D_GGX, G_SchlickGGX, G_Smith, F_Schlick, F0_metallic, cookTorrance and blinnPhong (with
// shininessFromRoughness) — evaluated at sampled angles, roughness and metallic values against
// the CPU mirror src/math/brdf.ts, with stated tolerances; and a sanity part showing that a
// deliberately wrong function is detected. Only brdf/ chunks (and common/constants.glsl, which
// cook-torrance.glsl includes) are compiled: they use no enum define, so nothing is injected.
// Inputs: one 64×64 RGBA32F point set per check, four texels per point (gpu-eval.ts's wide
// points); the CPU gets the same float32 inputs. The app is not involved (about:blank).

import { expect, test, type Page } from '@playwright/test';
import * as B from '../../src/math/brdf';
import { mulberry32 } from '../random';
import { compare, evaluateOnGpu, evalWideFragment, loadShaderSources, packWidePoints, range, type Stats } from './gpu-eval';

const SIZE = 64;
const K = 4; // vec4 inputs per point
const f32 = Math.fround;
const deg = (d: number): number => (d * Math.PI) / 180;

// ---- sampled values --------------------------------------------------------------------------

/** The app's roughness range starts at 0.02 (schema); GGX α = roughness². */
const ROUGHNESS = [0.02, 0.05, 0.1, 0.2, 0.35, 0.5, 0.75, 1];
const METALLIC = [0, 0.25, 0.5, 1];
/** Angles from the normal for V (up to grazing) and for L (also below the horizon: 95°, 120°). */
const VIEW_DEG = [0, 1, 5, 15, 30, 45, 60, 75, 85, 89, 90];
const LIGHT_DEG = [0, 1, 5, 15, 30, 45, 60, 75, 85, 95, 120];
/** Reflectances at normal incidence: dielectric, gold, copper, silver-ish, black, white, tinted. */
const F0S: B.RGB[] = [[0.04, 0.04, 0.04], [1, 0.71, 0.29], [0.95, 0.64, 0.54], [0.97, 0.96, 0.91], [0, 0, 0], [1, 1, 1], [0.2, 0.5, 0.9], [0.5, 0.5, 0.5]];
/** 128 cosines from 1 (0°) down to 0 (90°), denser near 1 where the sharp GGX lobes live. */
const COSINES = range(0, 128).map((i) => Math.cos((Math.PI / 2) * (i / 127) ** 2));

type V3 = [number, number, number];
const cross = (a: V3, b: V3): V3 => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const unit = (a: V3): V3 => {
  const l = Math.hypot(...a);
  return [a[0] / l, a[1] / l, a[2] / l];
};
/** A direction at `theta` from n, at azimuth phi around it. */
function around(n: V3, theta: number, phi: number): V3 {
  const t = unit(cross(Math.abs(n[2]) < 0.9 ? [0, 0, 1] : [1, 0, 0], n));
  const b = cross(n, t);
  const [s, c] = [Math.sin(theta), Math.cos(theta)];
  return unit([0, 1, 2].map((i) => c * n[i] + s * (Math.cos(phi) * t[i] + Math.sin(phi) * b[i])) as V3);
}

/** Input points: 4·K numbers each (t[0..3] in GLSL). */
type Points = number[][];
const pad = (xs: number[]): number[] => [...xs, ...new Array<number>(4 * K - xs.length).fill(0)];

const D_POINTS: Points = ROUGHNESS.flatMap((r) => COSINES.map((c) => pad([c, r]))); // t[0] = (NdotH, roughness)
const G1_POINTS: Points = ROUGHNESS.flatMap((r) => COSINES.map((c) => pad([c, ((r + 1) * (r + 1)) / 8]))); // (NdotX, k)
const cosDeg = (d: number): number => Math.max(0, Math.cos(deg(d)));
const SMITH_POINTS: Points = ROUGHNESS.flatMap((r) => VIEW_DEG.flatMap((v) => VIEW_DEG.map((l) => pad([cosDeg(v), cosDeg(l), r])))); // (NdotV, NdotL, roughness)
const F_POINTS: Points = F0S.flatMap((f0) => COSINES.map((c) => pad([c, ...f0]))); // (VdotH, f0)
const F0_POINTS: Points = range(0, 1024).map((i) => {
  const r = mulberry32(100 + i);
  return pad([r(), r(), r(), METALLIC[i % METALLIC.length] * (i % 8 < 4 ? 1 : r())]); // (albedo, metallic)
});
/** Full shade: t[0] = (N, metallic), t[1] = (V, roughness), t[2] = (L, 0), t[3] = (albedo, 0); random N and azimuths. */
const SHADE_POINTS: Points = (() => {
  const rnd = mulberry32(7);
  const out: Points = [];
  for (const r of ROUGHNESS)
    for (const v of VIEW_DEG)
      for (const l of LIGHT_DEG) {
        const n = unit([2 * rnd() - 1, 2 * rnd() - 1, 2 * rnd() - 1]);
        const phiV = 2 * Math.PI * rnd();
        // Half the lights in the plane of V and N, opposite V (through the mirror direction).
        const phiL = rnd() < 0.5 ? phiV + Math.PI : 2 * Math.PI * rnd();
        const m = METALLIC[Math.floor(rnd() * METALLIC.length)];
        out.push([...n, m, ...around(n, deg(v), phiV), r, ...around(n, deg(l), phiL), 0, rnd(), rnd(), rnd(), 0]);
      }
  return out;
})();

/** The float32 inputs as the GPU sees them: input k of point i. */
const t = (pts: Points, i: number, k: number): number[] => pts[i].slice(4 * k, 4 * k + 4).map(f32);
const xyz = (v: number[]): V3 => [v[0], v[1], v[2]];

// ---- what is evaluated -----------------------------------------------------------------------

interface Check {
  readonly name: string;
  readonly glsl: string;
  readonly cpu: (i: number) => ArrayLike<number>;
  readonly points: Points;
  readonly comps: 1 | 3;
  /** max |gpu − cpu| / max(1, |cpu|) (absolute for values ≤ 1, relative for D's and specular peaks) */
  readonly tol: number;
  /**
   * Where the function itself amplifies float32 rounding: at point i the tolerance is
   * max(tol, k · 2⁻²⁴ · kappa(i)), kappa the amplification (a condition number).
   */
  readonly conditioning?: { readonly why: string; readonly kappa: (i: number) => number; readonly k: number };
}

const ULP = 2 ** -24;
const tolAt = (c: Check, i: number): number => Math.max(c.tol, c.conditioning ? c.conditioning.k * ULP * c.conditioning.kappa(i) : 0);

const shadeArgs = (pts: Points, i: number): [V3, V3, V3, V3, number, number] => {
  const [a, b, c, d] = [0, 1, 2, 3].map((k) => t(pts, i, k));
  return [xyz(a), xyz(b), xyz(c), xyz(d), a[3], b[3]];
};
const SHADE_GLSL_ARGS = 't[0].xyz, t[1].xyz, t[2].xyz, t[3].xyz';
/**
 * GGX near NdotH = 1: the denominator NdotH²(α² − 1) + 1 is about α², and one float32 rounding of
 * NdotH² moves it by 2⁻²⁴, so D's relative error is about 2⁻²⁴/α² (40 % at the app's lowest
 * roughness, 0.02): the function is ill-conditioned there whatever the code. kappa = 1/α² = 1/r⁴.
 */
const ggxConditioning = (pts: Points, k: number, component: number, factor: number) => ({
  why: 'float32 GGX near NdotH = 1 is good to about 2⁻²⁴/α²',
  kappa: (i: number) => t(pts, i, k)[component] ** -4,
  k: factor,
});

// Tolerances: measured on SwiftShader (Subzero, ANGLE/Vulkan; Debian's Chromium), then rounded up;
// each test logs its measured maximum (README, "Tests").
const CHECKS: Check[] = [
  // measured: at most 1.76 · 2⁻²⁴/α² (0.2 relative at roughness 0.02, 6.6e-5 at 0.2)
  { name: 'D_GGX', glsl: 'vec4(D_GGX(t[0].x, t[0].y), 0.0, 0.0, 0.0)', cpu: (i) => [B.distributionGGX(...(t(D_POINTS, i, 0).slice(0, 2) as [number, number]))], points: D_POINTS, comps: 1, tol: 2e-6, conditioning: ggxConditioning(D_POINTS, 0, 1, 4) },
  // measured 1.3e-7, 1.0e-7, 1.8e-7, 4.0e-8
  { name: 'G_SchlickGGX', glsl: 'vec4(G_SchlickGGX(t[0].x, t[0].y), 0.0, 0.0, 0.0)', cpu: (i) => [B.geometrySchlickGGX(...(t(G1_POINTS, i, 0).slice(0, 2) as [number, number]))], points: G1_POINTS, comps: 1, tol: 3e-7 },
  { name: 'G_Smith', glsl: 'vec4(G_Smith(t[0].x, t[0].y, t[0].z), 0.0, 0.0, 0.0)', cpu: (i) => [B.geometrySmith(...(t(SMITH_POINTS, i, 0).slice(0, 3) as [number, number, number]))], points: SMITH_POINTS, comps: 1, tol: 3e-7 },
  { name: 'F_Schlick', glsl: 'vec4(F_Schlick(t[0].x, t[0].yzw), 0.0)', cpu: (i) => { const p = t(F_POINTS, i, 0); return B.fresnelSchlick(p[0], [p[1], p[2], p[3]]); }, points: F_POINTS, comps: 3, tol: 3e-7 },
  { name: 'F0_metallic', glsl: 'vec4(F0_metallic(t[0].xyz, t[0].w), 0.0)', cpu: (i) => { const p = t(F0_POINTS, i, 0); return B.f0Metallic(xyz(p), p[3]); }, points: F0_POINTS, comps: 3, tol: 2e-7 },
  {
    // H = normalize(V + L) adds a few roundings to NdotH before GGX amplifies them. Measured: 0.89
    // relative at roughness 0.02, 3.5e-5 at 0.75; worst 0.54 of the tolerance.
    name: 'cookTorrance (one point light)',
    glsl: `vec4(cookTorrance(${SHADE_GLSL_ARGS}, t[0].w, t[1].w), 0.0)`,
    cpu: (i) => { const [n, v, l, albedo, m, r] = shadeArgs(SHADE_POINTS, i); return B.cookTorrance(n, v, l, albedo, m, r); },
    points: SHADE_POINTS, comps: 3, tol: 7e-5, conditioning: ggxConditioning(SHADE_POINTS, 1, 3, 16),
  },
  {
    // pow(NdotH, n ≤ 2048) multiplies NdotH's float32 rounding by n: kappa = n. Measured 2.6e-4 at n = 2048.
    name: 'blinnPhong (shininessFromRoughness, strength 1)',
    glsl: `vec4(blinnPhong(${SHADE_GLSL_ARGS}, shininessFromRoughness(t[1].w), 1.0), 0.0)`,
    cpu: (i) => { const [n, v, l, albedo, , r] = shadeArgs(SHADE_POINTS, i); return B.blinnPhong(n, v, l, albedo, B.shininessFromRoughness(r), 1); },
    points: SHADE_POINTS, comps: 3, tol: 2e-5,
    conditioning: { why: 'pow(NdotH, n) amplifies rounding by n', kappa: (i) => B.shininessFromRoughness(t(SHADE_POINTS, i, 1)[3]), k: 4 },
  },
];

// Deliberately wrong functions: each must fail the tolerance of the check it imitates.
interface Wrong {
  readonly name: string;
  /** index in CHECKS of the function it pretends to be */
  readonly check: number;
  readonly glsl: string;
}
const checkIndex = (name: string): number => CHECKS.findIndex((c) => c.name.startsWith(name));
const WRONG: Wrong[] = [
  { name: 'D_GGX with α = roughness (not roughness²)', check: checkIndex('D_GGX'), glsl: 'vec4(D_GGX(t[0].x, sqrt(t[0].y)), 0.0, 0.0, 0.0)' },
  { name: 'G_Smith with the image-based k = α/2', check: checkIndex('G_Smith'), glsl: 'vec4(G_SchlickGGX(t[0].x, t[0].z * t[0].z / 2.0) * G_SchlickGGX(t[0].y, t[0].z * t[0].z / 2.0), 0.0, 0.0, 0.0)' },
  { name: 'F_Schlick with (1 − VdotH)^4', check: checkIndex('F_Schlick'), glsl: 'vec4(t[0].yzw + (vec3(1.0) - t[0].yzw) * pow(1.0 - t[0].x, 4.0), 0.0)' },
  { name: 'cookTorrance given roughness² (squared twice)', check: checkIndex('cookTorrance'), glsl: `vec4(cookTorrance(${SHADE_GLSL_ARGS}, t[0].w, t[1].w * t[1].w), 0.0)` },
];

// ---- one GPU run for the whole file ----------------------------------------------------------

const SETS: Points[] = [...new Set(CHECKS.map((c) => c.points))];
const MODES = [...CHECKS.map((c) => c.glsl), ...WRONG.map((w) => w.glsl)];
const JOBS: [mode: number, set: number][] = [
  ...CHECKS.map((c, m): [number, number] => [m, SETS.indexOf(c.points)]),
  ...WRONG.map((w, j): [number, number] => [CHECKS.length + j, SETS.indexOf(CHECKS[w.check].points)]),
];
let results: Float32Array[] = [];
let renderer = '';
let page: Page;

test.beforeAll(async ({ browser }) => {
  const fragment = evalWideFragment(
    { includes: ['brdf/fresnel.glsl', 'brdf/distribution.glsl', 'brdf/geometry.glsl', 'brdf/cook-torrance.glsl', 'brdf/blinn-phong.glsl'], modes: MODES, texelsPerPoint: K },
    loadShaderSources(),
    SIZE,
  );
  page = await browser.newPage();
  await page.goto('about:blank');
  const res = await evaluateOnGpu(page, { programs: [{ name: 'brdf', fragment, jobs: JOBS }], pointSets: SETS.map((s) => packWidePoints(s, SIZE, K)), size: SIZE });
  renderer = res.renderer;
  results = res.results[0];
  console.log(`GPU: ${renderer}; ${JOBS.length} draws in ${Math.round(res.ms.compile + res.ms.draw)} ms`);
});
test.afterAll(async () => {
  await page?.close();
});

const fmt = (x: number): string => (x === 0 ? '0' : x.toExponential(2));
const worstOf = (st: Stats): number => Math.max(...st.maxScaled);

/** GPU result of check `c` against its CPU mirror, on the points `indices`. */
function measure(gpu: Float32Array, c: Check, indices: number[]): Stats {
  return compare(gpu, c.cpu, indices, c.comps);
}

/** The worst point of a check: largest error relative to its tolerance at that point. */
function worstRatio(gpu: Float32Array, c: Check): { ratio: number; at: number; error: number } {
  let worst = { ratio: -1, at: -1, error: 0 };
  for (let i = 0; i < c.points.length; i++) {
    const error = worstOf(compare(gpu, c.cpu, [i], c.comps));
    const ratio = error / tolAt(c, i);
    if (ratio > worst.ratio) worst = { ratio, at: i, error };
  }
  return worst;
}

for (const [m, c] of CHECKS.entries()) {
  test(`BRDF parity: ${c.name}`, () => {
    const st = measure(results[m], c, range(0, c.points.length));
    const w = worstRatio(results[m], c);
    const conditioned = c.conditioning ? ` + ${c.conditioning.k} · 2⁻²⁴ · kappa (${c.conditioning.why})` : '';
    console.log(`${c.name.padEnd(48)} ${st.points} pts  max scaled error ${fmt(worstOf(st))}; worst error / tolerance ${w.ratio.toFixed(3)} (tolerance ${fmt(c.tol)}${conditioned})`);
    expect(st.points).toBe(c.points.length);
    expect(w.ratio, `${c.name}: error ${fmt(w.error)} at input ${t(c.points, w.at, 0)} | ${t(c.points, w.at, 1)}`).toBeLessThanOrEqual(1);
  });
}

test('BRDF parity: the sampled shades cover lit, unlit, metal, dielectric and sharp highlights', () => {
  const c = CHECKS[checkIndex('cookTorrance')];
  const gpu = results[checkIndex('cookTorrance')];
  const lum = (i: number): number => gpu[4 * i] + gpu[4 * i + 1] + gpu[4 * i + 2];
  const idx = range(0, SHADE_POINTS.length);
  expect(idx.filter((i) => lum(i) === 0).length, 'lights below the horizon give exactly 0').toBeGreaterThan(100);
  expect(idx.filter((i) => lum(i) > 0).length).toBeGreaterThan(600);
  expect(idx.filter((i) => lum(i) > 30).length, 'sharp specular peaks (> 10 per channel)').toBeGreaterThan(3);
  for (const m of [0, 1]) expect(idx.filter((i) => t(c.points, i, 0)[3] === m).length, `metallic ${m}`).toBeGreaterThan(150);
});

test('sanity: a deliberately wrong BRDF function is detected', () => {
  for (const [j, w] of WRONG.entries()) {
    const c = CHECKS[w.check];
    const wr = worstRatio(results[CHECKS.length + j], c);
    console.log(`${w.name.padEnd(48)} worst error / tolerance of ${c.name}: ${wr.ratio.toExponential(2)}`);
    expect(wr.ratio, w.name).toBeGreaterThan(100);
  }
  // A NaN on the GPU side is an infinite error, not a silent pass.
  expect(compare(new Float32Array([Number.NaN, 0, 0, 0]), () => [0], [0], 1).maxAbs[0]).toBe(Infinity);
});
