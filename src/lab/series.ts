// The noise lab's numbers (thesis Figures 1–3, 17–19 in 1D): the octave stack, fBm, turbulence,
// marble and the clamped bump height sampled along a line, from the CPU mirror (math/noise.ts),
// with the same parameters the shaders get. Pure: no DOM, no GL. patina.lab() returns
// labSeries(); the lab panel (lab-panel.ts, a lazy chunk) plots it.
//
// The line is given in normalised model space (the model's unit bounding sphere, before noise
// scale and offset): each sample point goes through the fragment shader's own mapping
// (entry/mesh.frag.glsl: noiseSpacePosition, then p · noiseScale + noiseOffset + t · noiseFlow).

import {
  cnoise,
  marbleValue,
  octaveWeight,
  seedLattice,
  MAX_OCTAVES,
  type FractalOptions,
  type MarbleOptions,
  type Vec3Tuple,
} from '../math/noise';
import type { Params } from '../params/schema';

import { DEFAULT_LAB_LINE, type PlaneLine } from './lab-line';

export { DEFAULT_LAB_LINE, type LabLine, type PlaneLine } from './lab-line';

/** The sampled series (patina.lab()). */
export interface LabSeries {
  /** position of each sample along the line: noise-space units from its start (`xUnit` 'noise', the plane line) or canvas CSS px from its start (`xUnit` 'px', a line on the model) */
  x: number[];
  xUnit: 'noise' | 'px';
  /** octaves[i][j] = a_i · cnoise(f_i · p_j): each octave already multiplied by its amplitude (no band-limit weight) */
  octaves: number[][];
  /** Σ_i octaves[i][j] (the fragment shader's octave loop, without band-limiting) */
  fbm: number[];
  /** Σ_i |octaves[i][j]| */
  turbulence: number[];
  /** |sin(k · dot(axis, p) + s · fbm)| */
  marble: number[];
  /** the bump height h = min(threshold, f) of the bump's fractal f (f itself when the threshold is off) */
  height: number[];
  /** Σ_i w_i(footprints[j]) · octaves[i][j]: the fBm the shader computes with band-limiting at each sample's own pixel */
  bandLimited: number[];
  /** band-limit weight of each octave at `footprint` (all 1 when band-limiting is off or footprint is 0) */
  weights: number[];
  /** frequency and amplitude of each octave */
  frequencies: number[];
  amplitudes: number[];
  /** pixel size in noise space used for `weights` (0: band-limiting off or no pixel) */
  footprint: number;
  /** where `footprint` was taken: at the pointer's pixel on the model, or at the camera's target (the plane line, or no pointer) */
  footprintAt: 'pointer' | 'centre';
  /** that pixel, canvas CSS px (null for 'centre') */
  footprintPixel: [number, number] | null;
  /** each sample's own pixel size in noise space (the plane line: `footprint` for all) */
  footprints: number[];
  /** the sample points in noise space */
  points: [number, number, number][];
  /** each sample's canvas pixel (CSS px) on a line on the model; empty for the plane line */
  pixels: [number, number][];
  /** indices j where the line leaves the model and comes back: sample j does not follow j − 1 */
  breaks: number[];
  /** the line's length in noise space (a line on the model: summed between neighbouring samples, not across breaks) */
  length: number;
  /** 'plane': computed along the central-plane segment; 'surface': at the pixels of the model the line crosses, read from the GPU */
  source: 'plane' | 'surface';
  /** a line on the model: the GPU's own fBm, turbulence and marble at each sample (band-limited, and the fast noise's values when noiseQuality is fast) */
  gpu: { fbm: number[]; turbulence: number[]; marble: number[] } | null;
  /** why a line on the model has no samples (it misses the model, or no layer reads the noise), else null */
  note: string | null;
}

export interface LabSeriesOptions {
  /** number of samples along the line (≥ 2); default 256 */
  samples?: number;
  /** animation clock in seconds (the noise flows by t · noiseFlow); default 0 */
  time?: number;
  /** one pixel's size in noise space, for the band-limit weights; default 0 */
  footprint?: number;
  /** the model's bounding sphere in its file's units (noiseSpace world); default the unit sphere */
  bounds?: { readonly center: readonly number[]; readonly radius: number } | null;
}

/** The Noise group's octave parameters as the mirror takes them. */
export function fractalOptions(p: Readonly<Params>): FractalOptions {
  return { frequency: p.frequency, amplitude: p.amplitude, persistence: p.persistence, lacunarity: p.lacunarity, octaves: p.octaves, seed: p.noiseSeed };
}

const AXES: Record<string, Vec3Tuple> = { x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, 1] };

/** Marble options from the parameters (field-sample.glsl marbleAxis; u_marbleFrequency, u_marbleDistortion). */
export function marbleOptions(p: Readonly<Params>): MarbleOptions {
  return { axis: AXES[p.marbleAxis] ?? AXES.x, k: p.marbleFrequency, s: p.marbleDistortion };
}

/**
 * A normalised-model-space point in noise space: mesh.frag.glsl's noiseSpacePosition (object: as is;
 * world: · radius + centre; uv: the line's x, y mapped from [−1, 1] to [0, 1] as a stand-in UV), then
 * · noiseScale + noiseOffset + time · noiseFlow.
 */
export function noiseSpacePoint(m: Vec3Tuple, p: Readonly<Params>, time = 0, bounds: LabSeriesOptions['bounds'] = null): [number, number, number] {
  let q: [number, number, number];
  if (p.noiseSpace === 'world') {
    const r = bounds?.radius ?? 1;
    const c = bounds?.center ?? [0, 0, 0];
    q = [m[0] * r + c[0], m[1] * r + c[1], m[2] * r + c[2]];
  } else if (p.noiseSpace === 'uv') {
    q = [(m[0] + 1) / 2, (m[1] + 1) / 2, 0];
  } else q = [m[0], m[1], m[2]];
  return [0, 1, 2].map((i) => q[i] * p.noiseScale + p.noiseOffset[i] + time * p.noiseFlow[i]) as [number, number, number];
}

/** An octave's cell coordinate f·p + phase, rounded like the GPU's float32 sum (math/noise.ts `cell`). */
const cell = (fp: number, phase: number): number => (phase === 0 ? fp : Math.fround(fp + phase));

/**
 * The octave terms a_i · n_i at p, n_i = cnoise(f_i p + phase, shift) on the seed's lattice: the
 * loop of math/noise.ts octaveSums with every weight 1, so Σ terms is its fBm bit for bit.
 */
export function octaveTerms(x: number, y: number, z: number, o: FractalOptions): number[] {
  const count = Math.min(Math.max(Math.trunc(o.octaves), 0), MAX_OCTAVES);
  const { shift, phase } = seedLattice(o.seed ?? 0);
  const out: number[] = [];
  let f = o.frequency;
  let a = o.amplitude;
  for (let i = 0; i < count; i++) {
    out.push(a * cnoise(cell(f * x, phase[0]), cell(f * y, phase[1]), cell(f * z, phase[2]), shift));
    f *= o.lacunarity;
    a *= o.persistence;
  }
  return out;
}

/** Frequency and amplitude of each octave (f_i = f·L^i, a_i = a·P^i, in the loop's own order). */
export function octaveLadder(o: FractalOptions): { frequencies: number[]; amplitudes: number[] } {
  const count = Math.min(Math.max(Math.trunc(o.octaves), 0), MAX_OCTAVES);
  const frequencies: number[] = [];
  const amplitudes: number[] = [];
  let f = o.frequency;
  let a = o.amplitude;
  for (let i = 0; i < count; i++) {
    frequencies.push(f);
    amplitudes.push(a);
    f *= o.lacunarity;
    a *= o.persistence;
  }
  return { frequencies, amplitudes };
}

/** The bump height h = min(threshold, f) (bump/height.glsl clampHeight), or f without the threshold. */
export function clampedHeight(f: number, p: Readonly<Params>): number {
  return p.bumpThresholdOn ? Math.min(p.bumpThreshold, f) : f;
}

/** One sample to evaluate: its noise-space point, its place along the line and its own pixel size in noise space. */
export interface LabSample {
  point: [number, number, number];
  x: number;
  footprint: number;
  pixel?: [number, number];
  gpu?: { fbm: number; turbulence: number; marble: number };
}

/** How the series was sampled (the fields labSeries and the surface probe fill in). */
export interface LabSampling {
  xUnit: LabSeries['xUnit'];
  source: LabSeries['source'];
  /** pixel size in noise space for `weights` */
  footprint: number;
  footprintAt: LabSeries['footprintAt'];
  footprintPixel: [number, number] | null;
  breaks: number[];
  length: number;
  note?: string | null;
}

/** The octave stack, sums, bump height and band-limited fBm at `samples` for the parameters `p`. */
export function seriesFromSamples(p: Readonly<Params>, samples: readonly LabSample[], sampling: LabSampling): LabSeries {
  const limit = p.bandLimit;
  const o = fractalOptions(p);
  const m = marbleOptions(p);
  const { frequencies, amplitudes } = octaveLadder(o);
  const weightsAt = (footprint: number): number[] => frequencies.map((f) => (limit && footprint > 0 ? octaveWeight(f, footprint) : 1));
  const footprint = limit ? Math.max(0, sampling.footprint) : 0;
  const withGpu = samples.length > 0 && samples.every((s) => s.gpu);
  const series: LabSeries = {
    x: [], xUnit: sampling.xUnit, octaves: frequencies.map(() => []), fbm: [], turbulence: [], marble: [], height: [], bandLimited: [],
    weights: weightsAt(footprint), frequencies, amplitudes, footprint,
    footprintAt: sampling.footprintAt, footprintPixel: sampling.footprintPixel, footprints: [],
    points: [], pixels: [], breaks: sampling.breaks, length: sampling.length, source: sampling.source,
    gpu: withGpu ? { fbm: [], turbulence: [], marble: [] } : null, note: sampling.note ?? null,
  };
  for (const sample of samples) {
    const pt = sample.point;
    const terms = octaveTerms(pt[0], pt[1], pt[2], o);
    const w = weightsAt(limit ? sample.footprint : 0);
    let fbm = 0;
    let turbulence = 0;
    let limited = 0;
    terms.forEach((v, i) => {
      series.octaves[i].push(v);
      fbm += v;
      turbulence += Math.abs(v);
      limited += w[i] * v;
    });
    const marble = marbleValue(fbm, pt[0], pt[1], pt[2], m);
    const f = p.bumpFractal === 'fbm' ? fbm : p.bumpFractal === 'marble' ? marble : turbulence;
    series.x.push(sample.x);
    series.points.push(pt);
    series.footprints.push(limit ? sample.footprint : 0);
    if (sample.pixel) series.pixels.push(sample.pixel);
    series.fbm.push(fbm);
    series.turbulence.push(turbulence);
    series.marble.push(marble);
    series.height.push(clampedHeight(f, p));
    series.bandLimited.push(limited);
    if (series.gpu && sample.gpu) {
      series.gpu.fbm.push(sample.gpu.fbm);
      series.gpu.turbulence.push(sample.gpu.turbulence);
      series.gpu.marble.push(sample.gpu.marble);
    }
  }
  return series;
}

/** The series along the central-plane segment `line` for the parameters `p`. */
export function labSeries(p: Readonly<Params>, line: PlaneLine = DEFAULT_LAB_LINE, options: LabSeriesOptions = {}): LabSeries {
  const n = Math.max(2, Math.trunc(options.samples ?? 256));
  const time = options.time ?? 0;
  const footprint = Math.max(0, options.footprint ?? 0);
  const start = noiseSpacePoint(line.a, p, time, options.bounds);
  const samples: LabSample[] = [];
  for (let j = 0; j < n; j++) {
    const t = j / (n - 1);
    const q: Vec3Tuple = [0, 1, 2].map((k) => line.a[k] + (line.b[k] - line.a[k]) * t) as unknown as Vec3Tuple;
    const point = noiseSpacePoint(q, p, time, options.bounds);
    samples.push({ point, x: Math.hypot(point[0] - start[0], point[1] - start[1], point[2] - start[2]), footprint });
  }
  return seriesFromSamples(p, samples, {
    xUnit: 'noise', source: 'plane', footprint, footprintAt: 'centre', footprintPixel: null, breaks: [], length: samples[n - 1].x,
  });
}

/**
 * One pixel's size in noise space at the camera's target (what the shader's footprint is at the
 * model centre): 2 d tan(fovY / 2) / (canvas height in device pixels), through the noise-space
 * scaling (world: × radius; then × noiseScale). The lab has no ray cast, so this stands for "the
 * pixel under the pointer" on the middle of the model.
 */
export function centreFootprint(distance: number, fovYDegrees: number, heightDevicePx: number, p: Readonly<Params>, radius = 1): number {
  if (!(heightDevicePx > 0)) return 0;
  const pixel = (2 * distance * Math.tan((fovYDegrees * Math.PI) / 360)) / heightDevicePx;
  return pixel * (p.noiseSpace === 'world' ? radius : 1) * p.noiseScale;
}

// ---- the line picker's keyboard moves ------------------------------------------------------

/** The line turned by `angle` (radians, counter-clockwise) about its middle and moved by `offset` along its left normal, on the central plane. */
export function transformLine(line: PlaneLine, angle: number, offset: number): PlaneLine {
  const mx = (line.a[0] + line.b[0]) / 2;
  const my = (line.a[1] + line.b[1]) / 2;
  const dx = (line.b[0] - line.a[0]) / 2;
  const dy = (line.b[1] - line.a[1]) / 2;
  const c = Math.cos(angle);
  const s = Math.sin(angle);
  const rx = dx * c - dy * s;
  const ry = dx * s + dy * c;
  const len = Math.hypot(rx, ry) || 1;
  const nx = (-ry / len) * offset;
  const ny = (rx / len) * offset;
  const z = line.a[2];
  return { a: [mx - rx + nx, my - ry + ny, z], b: [mx + rx + nx, my + ry + ny, z] };
}

// ---- Figure 1: 1D lattice noise, value and gradient, with a switchable fade ------------------

export type FadeKind = 'linear' | 'smoothstep' | 'quintic';

/** The interpolation weight: linear t, smoothstep 3t² − 2t³ (Perlin 1985), quintic 6t⁵ − 15t⁴ + 10t³ (Perlin 2002, "Improving noise"). */
export function fadeCurve(kind: FadeKind, t: number): number {
  if (kind === 'linear') return t;
  if (kind === 'smoothstep') return t * t * (3 - 2 * t);
  return t * t * t * (t * (t * 6 - 15) + 10);
}

const mod289 = (x: number): number => x - Math.floor(x / 289) * 289;
const permute = (x: number): number => mod289((x * 34 + 1) * x);

/** A pseudo-random value in [0, 1) for lattice point i (the glsl-noise permutation, twice; `shift` moves the lattice). */
export function latticeValue(i: number, shift = 0): number {
  return permute(permute(mod289(i + shift))) / 289;
}

/** The 1D gradient (slope) at lattice point i, in [−1, 1). */
export function latticeGradient(i: number, shift = 0): number {
  return 2 * latticeValue(i + 101, shift) - 1;
}

/** 1D value noise: the lattice values interpolated, mix(v₀, v₁, fade(t)) (thesis Figure 1). In [0, 1). */
export function valueNoise1D(x: number, fade: FadeKind, shift = 0): number {
  const i = Math.floor(x);
  const t = x - i;
  const u = fadeCurve(fade, t);
  return latticeValue(i, shift) * (1 - u) + latticeValue(i + 1, shift) * u;
}

/**
 * 1D gradient noise (Perlin's kind): each lattice point's line g·(x − i), interpolated,
 * 2 · mix(g₀ t, g₁ (t − 1), fade(t)); 0 at every lattice point, in about [−1, 1].
 */
export function gradientNoise1D(x: number, fade: FadeKind, shift = 0): number {
  const i = Math.floor(x);
  const t = x - i;
  const u = fadeCurve(fade, t);
  return 2 * (latticeGradient(i, shift) * t * (1 - u) + latticeGradient(i + 1, shift) * (t - 1) * u);
}
