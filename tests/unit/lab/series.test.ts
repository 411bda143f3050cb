// Unit tests of src/lab/series.ts, the noise lab's series: the octave stack sums to the mirror's
// fBm and turbulence (math/noise.ts, the oracle, computed independently here), the line goes
// through the shader's noise-space mapping, and the 1D teaching noises have the lattice
// properties Figure 1 shows.
import { describe, expect, it } from 'vitest';
import { fbm, marble, turbulence, octaveWeight } from '../../../src/math/noise';
import { defaults, type Params } from '../../../src/params/schema';
import {
  DEFAULT_LAB_LINE,
  centreFootprint,
  transformLine,
  fadeCurve,
  fractalOptions,
  gradientNoise1D,
  labSeries,
  marbleOptions,
  noiseSpacePoint,
  octaveTerms,
  seriesFromSamples,
  valueNoise1D,
  type LabSample,
} from '../../../src/lab/series';

const params = (over: Partial<Params> = {}): Params => ({ ...defaults(), ...over });

describe('labSeries', () => {
  it('has one octave row per octave and sums to the fBm and turbulence of the CPU mirror at every sample', () => {
    for (const over of [{}, { octaves: 7, persistence: 0.7, lacunarity: 2.3 }, { noiseSeed: 17, frequency: 3.3 }] as Partial<Params>[]) {
      const p = params(over);
      const s = labSeries(p, DEFAULT_LAB_LINE, { samples: 64 });
      expect(s.octaves).toHaveLength(p.octaves);
      for (let j = 0; j < s.x.length; j++) {
        const [x, y, z] = s.points[j];
        const sum = s.octaves.reduce((acc, row) => acc + row[j], 0);
        const abs = s.octaves.reduce((acc, row) => acc + Math.abs(row[j]), 0);
        expect(s.fbm[j]).toBeCloseTo(sum, 12);
        expect(s.turbulence[j]).toBeCloseTo(abs, 12);
        expect(s.fbm[j]).toBeCloseTo(fbm(x, y, z, fractalOptions(p)), 12);
        expect(s.turbulence[j]).toBeCloseTo(turbulence(x, y, z, fractalOptions(p)), 12);
        expect(s.marble[j]).toBeCloseTo(marble(x, y, z, fractalOptions(p), marbleOptions(p)), 12);
      }
    }
  });

  it('scales octave i by amplitude · persistence^i: persistence 0 leaves only the first octave', () => {
    const s = labSeries(params({ persistence: 0, octaves: 5 }), DEFAULT_LAB_LINE, { samples: 32 });
    for (let i = 1; i < 5; i++) expect(s.octaves[i].every((v) => v === 0)).toBe(true);
    expect(s.fbm).toEqual(s.octaves[0]);
    expect(s.amplitudes).toEqual([0.5, 0, 0, 0, 0]);
  });

  it('samples the default line through the model centre along x, in noise space after scale and offset', () => {
    const p = params({ noiseScale: 2, noiseOffset: [0.5, 0, -1] });
    const s = labSeries(p, DEFAULT_LAB_LINE, { samples: 5 });
    expect(s.points[0]).toEqual([-1.5, 0, -1]);
    expect(s.points[4]).toEqual([2.5, 0, -1]);
    expect(s.x[4]).toBeCloseTo(4, 12);
    expect(noiseSpacePoint([1, 0, 0], params({ noiseSpace: 'world' }), 0, { center: [10, 0, 0], radius: 3 })).toEqual([13, 0, 0]);
    expect(noiseSpacePoint([0, 0, 0], params({ noiseFlow: [1, 2, 3] }), 2)).toEqual([2, 4, 6]);
  });

  it('clamps the bump height at the threshold: h = min(threshold, f) of the bump fractal', () => {
    const p = params({ bumpFractal: 'turbulence', bumpThresholdOn: true, bumpThreshold: 0.1 });
    const s = labSeries(p, DEFAULT_LAB_LINE, { samples: 128 });
    s.height.forEach((h, j) => expect(h).toBe(Math.min(0.1, s.turbulence[j])));
    expect(s.height.some((h) => h < 0.1)).toBe(true);
    const off = labSeries(params({ bumpFractal: 'fbm', bumpThresholdOn: false }), DEFAULT_LAB_LINE, { samples: 16 });
    expect(off.height).toEqual(off.fbm);
  });

  it('weights octaves by the band limit at the footprint, and not at all with band-limiting off', () => {
    const s = labSeries(params({ octaves: 8 }), DEFAULT_LAB_LINE, { samples: 2, footprint: 0.01 });
    s.frequencies.forEach((f, i) => expect(s.weights[i]).toBe(octaveWeight(f, 0.01)));
    expect(s.weights[0]).toBe(1);
    expect(s.weights[7]).toBe(0); // 4 · 2^7 · 0.01 = 5.12 cells per pixel
    expect(labSeries(params({ octaves: 8, bandLimit: false }), DEFAULT_LAB_LINE, { samples: 2, footprint: 0.01 }).weights.every((w) => w === 1)).toBe(true);
  });

  it('octaveTerms follows the seed lattice like the mirror', () => {
    const o = fractalOptions(params({ noiseSeed: 5 }));
    const t = octaveTerms(0.3, -0.2, 0.7, o);
    expect(t.reduce((a, b) => a + b, 0)).toBeCloseTo(fbm(0.3, -0.2, 0.7, o), 12);
    expect(t.reduce((a, b) => a + b, 0)).not.toBeCloseTo(fbm(0.3, -0.2, 0.7, fractalOptions(params())), 3);
  });
});

describe('seriesFromSamples (a line on the model)', () => {
  const sampling = { xUnit: 'px' as const, source: 'surface' as const, footprint: 0.004, footprintAt: 'pointer' as const, footprintPixel: [10, 20] as [number, number], breaks: [2], length: 1 };
  const samples: LabSample[] = [
    { point: [0.1, 0.2, 0.3], x: 0, footprint: 0.001, pixel: [0, 20] },
    { point: [0.12, 0.2, 0.31], x: 3, footprint: 0.01, pixel: [3, 20] },
    { point: [0.5, -0.2, 0.1], x: 30, footprint: 0.05, pixel: [30, 20] },
  ];

  it('band-limits each sample at its own footprint, and takes the weights at the pointer’s footprint', () => {
    const p = params({ octaves: 6, bandLimit: true });
    const s = seriesFromSamples(p, samples, sampling);
    const o = fractalOptions(p);
    samples.forEach((sample, j) => {
      const [x, y, z] = sample.point;
      expect(s.fbm[j]).toBeCloseTo(fbm(x, y, z, o), 12);
      const limited = s.frequencies.reduce((sum, f, i) => sum + octaveWeight(f, sample.footprint) * s.octaves[i][j], 0);
      expect(s.bandLimited[j]).toBeCloseTo(limited, 12);
    });
    // A coarse pixel (0.05) drops fine octaves that a fine one (0.001) keeps.
    expect(Math.abs(s.bandLimited[2] - s.fbm[2])).toBeGreaterThan(Math.abs(s.bandLimited[0] - s.fbm[0]));
    s.frequencies.forEach((f, i) => expect(s.weights[i]).toBe(octaveWeight(f, 0.004)));
    expect(s).toMatchObject({ xUnit: 'px', source: 'surface', footprintAt: 'pointer', footprintPixel: [10, 20], breaks: [2], x: [0, 3, 30] });
    expect(s.pixels).toEqual([[0, 20], [3, 20], [30, 20]]);
  });

  it('ignores the footprints with band-limiting off: the band-limited fBm is the fBm', () => {
    const s = seriesFromSamples(params({ bandLimit: false }), samples, sampling);
    expect(s.bandLimited).toEqual(s.fbm);
    expect(s.weights.every((w) => w === 1)).toBe(true);
    expect(s.footprints).toEqual([0, 0, 0]);
  });

  it('carries the GPU values only when every sample has them', () => {
    expect(seriesFromSamples(params(), samples, sampling).gpu).toBeNull();
    const gpu = samples.map((s, j) => ({ ...s, gpu: { fbm: j, turbulence: 2 * j, marble: 3 * j } }));
    expect(seriesFromSamples(params(), gpu, sampling).gpu).toEqual({ fbm: [0, 1, 2], turbulence: [0, 2, 4], marble: [0, 3, 6] });
  });
});

describe('centreFootprint', () => {
  it('is the pixel size at the target distance, times the noise scale', () => {
    expect(centreFootprint(3, 90, 600, params({ noiseScale: 2 }))).toBeCloseTo((2 * 3 * 1) / 600 * 2, 12);
    expect(centreFootprint(3, 90, 600, params({ noiseSpace: 'world' }), 10)).toBeCloseTo(0.1, 12);
    expect(centreFootprint(3, 90, 0, params())).toBe(0);
  });
});

describe('Figure 1: 1D lattice noise', () => {
  it('fades go from 0 to 1; smoothstep and quintic are flat at the ends, linear is not', () => {
    for (const k of ['linear', 'smoothstep', 'quintic'] as const) {
      expect(fadeCurve(k, 0)).toBe(0);
      expect(fadeCurve(k, 1)).toBe(1);
      expect(fadeCurve(k, 0.5)).toBeCloseTo(0.5, 12);
    }
    const slope = (k: 'linear' | 'smoothstep' | 'quintic') => (fadeCurve(k, 1e-4) - fadeCurve(k, 0)) / 1e-4;
    expect(slope('linear')).toBeCloseTo(1, 6);
    expect(slope('smoothstep')).toBeLessThan(1e-3);
    expect(slope('quintic')).toBeLessThan(1e-6);
  });

  it('value noise passes through its lattice values in [0, 1); gradient noise is 0 at lattice points', () => {
    for (let i = -5; i < 20; i++) {
      const v = valueNoise1D(i, 'quintic');
      expect(v).toBeGreaterThanOrEqual(0);
      expect(v).toBeLessThan(1);
      expect(Math.abs(gradientNoise1D(i, 'smoothstep'))).toBe(0);
      expect(gradientNoise1D(i + 0.5, 'quintic')).not.toBe(0);
    }
    // deterministic, and not constant
    const samples = Array.from({ length: 20 }, (_, i) => valueNoise1D(i + 0.37, 'linear'));
    expect(new Set(samples.map((s) => s.toFixed(6))).size).toBeGreaterThan(10);
  });
});

describe('transformLine (the line picker keys)', () => {
  it('turns the line about its middle, keeping its length, and moves it along its normal', () => {
    const turned = transformLine(DEFAULT_LAB_LINE, Math.PI / 2, 0);
    expect(turned.a[0]).toBeCloseTo(0, 12);
    expect(turned.a[1]).toBeCloseTo(-1, 12);
    expect(turned.b[1]).toBeCloseTo(1, 12);
    const moved = transformLine(DEFAULT_LAB_LINE, 0, 0.25);
    expect(moved.a).toEqual([-1, 0.25, 0]);
    expect(moved.b).toEqual([1, 0.25, 0]);
  });
});
