// Unit tests of src/math/noise.ts, the CPU mirror of the GLSL noise (its GPU parity is
// tests/e2e/noise-parity.spec.ts; the GLSL text checks are beside each chunk, in
// tests/unit/shaders/noise/ and tests/unit/glsl/noise/).
//
// Oracles, independent of the code under test:
// - a literal transcription of glsl-noise's cnoise and snoise (tests/unit/helpers/glsl-noise-reference.ts),
//   statement by statement, in float64 or float32 arithmetic (what a GPU computes);
// - central differences for the analytic gradients;
// - the period 289 of the lattice, for the seed's lattice shift.
import { mulberry32 } from '../../random';
import { describe, expect, it } from 'vitest';
import {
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
  octaveSums,
  octaveSumsGrad,
  octaveWeight,
  seedLattice,
  snoise,
  snoiseGrad,
  turbulence,
  turbulenceBL,
  turbulenceGrad,
  turbulenceGradBL,
  type FractalOptions,
  type MarbleOptions,
  type NoiseGrad,
} from '../../../src/math/noise';

import { F32, F64, cnoiseRef, snoiseRef, type Round } from '../helpers/glsl-noise-reference';

// ---- deterministic random points -----------------------------------------------------------------

type P3 = [number, number, number];
const f32 = Math.fround;

function randomPoints(n: number, seed: number, lo: number, hi: number, float32 = false): P3[] {
  const r = mulberry32(seed);
  const c = (): number => {
    const v = lo + (hi - lo) * r();
    return float32 ? Math.fround(v) : v;
  };
  return Array.from({ length: n }, (): P3 => [c(), c(), c()]);
}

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
  const { shift, phase } = seedLattice(o.seed ?? 0);
  let f = o.frequency;
  for (let i = 0; i < Math.min(o.octaves, MAX_OCTAVES); i++) {
    const s = stencil(p).map(([x, y, z]) => Math.sign(cnoise(f * x + phase[0], f * y + phase[1], f * z + phase[2], shift)));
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

describe('seed: a lattice shift inside the hash and a sub-cell phase', () => {
  const T = THESIS_TURBULENCE;

  it('seedLattice: none for seed 0; whole cells in [0, 289) and a phase in [1/4, 3/4); distinct for seeds 0..20000', () => {
    expect(seedLattice(0)).toEqual({ shift: [0, 0, 0], phase: [0, 0, 0] });
    expect(seedLattice(-3)).toEqual(seedLattice(0));
    const seen = new Set<string>();
    for (let s = 0; s <= 20_000; s++) {
      const { shift, phase } = seedLattice(s);
      for (const c of shift) expect(Number.isInteger(c) && c >= 0 && c < 289, `seed ${s}: ${shift}`).toBe(true);
      if (s > 0) for (const c of phase) expect(c >= 0.25 && c < 0.75 && Number.isInteger(c * 4096), `seed ${s}: ${phase}`).toBe(true);
      seen.add(shift.join());
    }
    expect(seen.size).toBe(20_001); // the whole-cell shift alone tells the seeds apart
    expect(seedLattice(1).shift).not.toEqual(seedLattice(290).shift); // not periodic in 289
  });

  it('cnoise(p, k) = cnoise(p + k): the shift is a translation by whole cells (period 289)', () => {
    for (const s of [1, 7, 999]) {
      const k = seedLattice(s).shift;
      for (const [x, y, z] of randomPoints(500, 60 + s, -5, 5)) {
        const shifted = cnoiseGrad(x, y, z, k);
        const moved = cnoiseGrad(x + k[0], y + k[1], z + k[2]);
        for (let c = 0; c < 4; c++) expect(shifted[c]).toBeCloseTo(moved[c], 9);
      }
    }
  });

  it('seed 0 (or none) is the unshifted lattice exactly; another seed changes every fractal', () => {
    for (const [x, y, z] of randomPoints(300, 61, -1, 1)) {
      expect(fbm(x, y, z, { ...T, seed: 0 })).toBe(fbm(x, y, z, T));
      expect(octaveSumsGrad(x, y, z, { ...T, seed: 0 }, 0.01)).toEqual(octaveSumsGrad(x, y, z, T, 0.01));
      expect(cnoise(x, y, z, [0, 0, 0])).toBe(cnoise(x, y, z));
    }
    const [x, y, z] = [0.31, -0.22, 0.57];
    expect(fbm(x, y, z, { ...T, seed: 999 })).not.toBe(fbm(x, y, z, T));
    expect(turbulence(x, y, z, { ...T, seed: 1 })).not.toBe(turbulence(x, y, z, T));
  });

  it('the phase moves the points where every octave is 0: turbulence vanishes on the coarse lattice for seed 0 only', () => {
    // With lacunarity 2 the points m / frequency are lattice points of every octave.
    for (let k = 0; k < 200; k++) {
      const [x, y, z] = [k % 7, (3 * k) % 11, (5 * k) % 13].map((m) => (m - 5) / T.frequency);
      expect(turbulence(x, y, z, T)).toBe(0);
      for (const seed of [1, 999]) expect(turbulence(x, y, z, { ...T, seed })).toBeGreaterThan(1e-3);
    }
  });

  it('seeds 0, 1 and 999 give unrelated patterns with the same statistics (mean, variance)', () => {
    const pts = randomPoints(20_000, 62, -4, 4);
    const stats = (v: number[]): { mean: number; variance: number } => {
      const mean = v.reduce((a, b) => a + b, 0) / v.length;
      return { mean, variance: v.reduce((a, b) => a + (b - mean) ** 2, 0) / v.length };
    };
    const correlation = (a: number[], b: number[]): number => {
      const sa = stats(a);
      const sb = stats(b);
      let c = 0;
      for (let i = 0; i < a.length; i++) c += (a[i] - sa.mean) * (b[i] - sb.mean);
      return c / a.length / Math.sqrt(sa.variance * sb.variance);
    };
    for (const k of [0, 1] as const) {
      const name = k === 0 ? 'fbm' : 'turbulence';
      const field = (seed: number): number[] => pts.map(([x, y, z]) => octaveSums(x, y, z, { ...T, seed })[k]);
      const [f0, f1, f999] = [field(0), field(1), field(999)];
      const [s0, s1, s999] = [stats(f0), stats(f1), stats(f999)];
      for (const s of [s1, s999]) {
        expect(Math.abs(s.mean - s0.mean), `${name} mean`).toBeLessThan(0.01);
        expect(s.variance / s0.variance, `${name} variance ratio`).toBeGreaterThan(0.9);
        expect(s.variance / s0.variance, `${name} variance ratio`).toBeLessThan(1.1);
      }
      expect(s0.variance).toBeGreaterThan(0.005);
      for (const [a, b, pair] of [[f0, f1, '0/1'], [f0, f999, '0/999'], [f1, f999, '1/999']] as const) {
        expect(Math.abs(correlation(a, b)), `${name} correlation of seeds ${pair}`).toBeLessThan(0.05);
      }
      // The measure can fail: a pattern correlates with itself moved by a tenth of a cell.
      const nudged = pts.map(([x, y, z]) => octaveSums(x + 0.025, y, z, T)[k]);
      expect(correlation(f0, nudged)).toBeGreaterThan(0.5);
    }
  });

  it('a seeded fractal is the octave sum on the moved lattice; its gradient is that sum\'s central difference', () => {
    // The definition, in float64: fbm_seed(p) = Σ a_i cnoise(f_i p + phase, shift). The mirror
    // rounds f_i p + phase to float32 like the GPU, which only adds noise of ~1e-7 (too coarse
    // for central differences at h = 1e-4), so the gradient is checked against the definition.
    const o = { ...OTHER_FRACTAL, seed: 999 };
    const { shift, phase } = seedLattice(999);
    const definition = (x: number, y: number, z: number, absolute: boolean): number => {
      let sum = 0;
      for (let i = 0, f = o.frequency, a = o.amplitude; i < o.octaves; i++, f *= o.lacunarity, a *= o.persistence) {
        const n = cnoise(f * x + phase[0], f * y + phase[1], f * z + phase[2], shift);
        sum += a * (absolute ? Math.abs(n) : n);
      }
      return sum;
    };
    const pts = randomPoints(500, 63, -2, 2);
    let rounding = 0;
    for (const [x, y, z] of pts) rounding = Math.max(rounding, Math.abs(fbm(x, y, z, o) - definition(x, y, z, false)));
    expect(rounding).toBeGreaterThan(0); // the float32 rounding is there ...
    expect(rounding).toBeLessThan(1e-5); // ... and small
    const r1 = gradientError((x, y, z) => definition(x, y, z, false), (x, y, z) => fbmGrad(x, y, z, o), pts);
    const r2 = gradientError(
      (x, y, z) => definition(x, y, z, true),
      (x, y, z) => turbulenceGrad(x, y, z, o),
      pts,
      (q) => octavesKeepSign(q, o),
    );
    expect(r1.compared).toBe(500);
    expect(r2.compared).toBeGreaterThan(300);
    for (const r of [r1, r2]) expect(r.maxError).toBeLessThan(1e-3);
  });

  it('why not an offset of p: in float32, p + 999·(17.31, −29.17, 41.73) leaves 4 cell fractions at frequency 64', () => {
    // The GPU's view: the octave's cell coordinate in float32; fract of it is what the noise
    // interpolates with. The old offset quantises it; the lattice (shift + phase) keeps it.
    const offset = f32(999 * f32(41.73));
    const phase = seedLattice(999).phase[2];
    const oldFractions = new Set<number>();
    const newFractions = new Set<number>();
    for (const [x] of randomPoints(1000, 64, -1, 1, true)) {
      const q = f32(64 * f32(x + offset));
      oldFractions.add(q - Math.floor(q));
      const p = f32(f32(64 * x) + phase);
      newFractions.add(p - Math.floor(p));
    }
    expect(oldFractions.size).toBeLessThanOrEqual(4);
    expect(newFractions.size).toBeGreaterThan(990);
  });
});
