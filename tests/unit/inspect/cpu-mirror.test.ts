import { describe, expect, it } from 'vitest';
import { defaults, type Params } from '../../../src/params/schema';
import { mirrorShading, type MirrorInputs } from '../../../src/inspect/cpu-mirror';
import { cookTorrance, linearToSrgb, toneMap, TONEMAP_REINHARD } from '../../../src/math/brdf';
import { hexToLinear } from '../../../src/render/uniforms';
import { fbm, octaveSums } from '../../../src/math/noise';

const params = (over: Partial<Params>): Params => ({ ...defaults(), environment: 'none', ...over }) as Params;

const inputs = (over: Partial<MirrorInputs> = {}): MirrorInputs => ({
  p: [0.31, -0.42, 0.77],
  footprint: 0,
  world: [0.31, -0.42, 0.77],
  view: [0, 0, 1],
  normal: [0.31 / 0.9362, -0.42 / 0.9362, 0.77 / 0.9362].map((v) => v / Math.hypot(0.31 / 0.9362, -0.42 / 0.9362, 0.77 / 0.9362)) as [number, number, number],
  base: { albedo: [0.6, 0.5, 0.4], roughness: 0.5, metallic: 0, ao: 1 },
  masks: { dirt: 1, roughness: 1, albedo: 1, metallic: 1, bump: 1, relief: 1 },
  procedural: true,
  deformed: false,
  emissive: { factor: [0, 0, 0], texel: [1, 1, 1] },
  gpuBumped: [0, 0, 1],
  gpuAmbient: [9, 9, 9],
  ...over,
});

describe('mirrorShading', () => {
  it('the octaves sum to the fBm of math/noise.ts, and the height is min(threshold, f)', () => {
    const p = params({ bumpOn: true, bumpThresholdOn: true, bumpThreshold: -0.05, bumpFractal: 'fbm' });
    const r = mirrorShading(p, inputs());
    const [x, y, z] = inputs().p;
    const o = { frequency: p.frequency, amplitude: p.amplitude, persistence: p.persistence, lacunarity: p.lacunarity, octaves: p.octaves };
    expect(r.noise!.fbm).toBeCloseTo(fbm(x, y, z, o), 12);
    expect(r.noise!.octaves.reduce((s, q) => s + q.amplitude * q.weight * q.value, 0)).toBeCloseTo(r.noise!.fbm, 6);
    expect(r.noise!.turbulence).toBeCloseTo(octaveSums(x, y, z, o)[1], 12);
    expect(r.height).toBe(Math.min(-0.05, r.fractal!));
    expect(r.clamped).toBe(r.fractal! >= -0.05);
  });

  it('without layers or bump the colour is ambient + Σ cookTorrance · radiance, tone-mapped and sRGB-encoded', () => {
    const p = params({ ambient: 0.05, toneMapping: 'reinhard' });
    const g = inputs({ procedural: false });
    const r = mirrorShading(p, g);
    expect(r.noise).toBeNull();
    const linear = [0, 0, 0];
    for (const n of [1, 2, 3, 4] as const) {
      const lp = p[`light${n}Position`];
      const d = [lp[0] - g.world[0], lp[1] - g.world[1], lp[2] - g.world[2]];
      const d2 = d[0] ** 2 + d[1] ** 2 + d[2] ** 2;
      const L = d.map((v) => v / Math.sqrt(d2)) as [number, number, number];
      const f = cookTorrance(g.normal, g.view, L, g.base.albedo, 0, 0.5);
      for (let i = 0; i < 3; i++) linear[i] += (f[i] * p[`light${n}Intensity`]) / d2; // white lights
    }
    for (let i = 0; i < 3; i++) linear[i] += 0.05 * g.base.albedo[i];
    r.color.linear.forEach((v, i) => expect(v).toBeCloseTo(linear[i], 10));
    const tm = toneMap(linear as [number, number, number], p.exposure, TONEMAP_REINHARD);
    r.color.srgb.forEach((v, i) => expect(v).toBeCloseTo(linearToSrgb(tm[i]) * 255, 8));
    expect(r.fromGpu).toEqual([]);
  });

  it('a metal has k_d = 0; a light that is off contributes nothing', () => {
    const r = mirrorShading(params({ light2On: false }), inputs({ base: { albedo: [0.9, 0.9, 0.9], roughness: 0.3, metallic: 1, ao: 1 } }));
    for (const l of r.lights) expect(l.kd).toEqual([0, 0, 0]);
    expect(r.lights[1].contribution).toEqual([0, 0, 0]);
    expect(r.lights.filter((l) => l.on && l.contribution[0] > 0).length).toBeGreaterThan(0);
  });

  it('the analytic bump tilts the normal; the thesis method and the environment come from the GPU', () => {
    const base = params({ bumpOn: true, bumpThresholdOn: false, bumpStrength: 0.5 });
    const flat = mirrorShading({ ...base, bumpOn: false }, inputs());
    const bumped = mirrorShading(base, inputs());
    expect(bumped.normal.bumped).not.toEqual(flat.normal.bumped);
    expect(Math.hypot(...bumped.normal.bumped)).toBeCloseTo(1, 12);
    const thesis = mirrorShading({ ...base, bumpMethod: 'thesis', environment: 'studio' }, inputs());
    expect(thesis.normal.bumped).toEqual([0, 0, 1]);
    expect(thesis.ambient).toEqual([9, 9, 9]);
    expect(thesis.fromGpu).toEqual(['normal.bumped', 'ambient']);
  });

  it('a dirt layer mixes the dirt colour in by its weight', () => {
    const p = params({ dirtOn: true, dirtAmount: 1, dirtContrast: 4, dirtBias: 0.5, dirtFractal: 'fbm', dirtColor: '#000000' });
    const r = mirrorShading(p, inputs());
    const w = Math.min(1, Math.max(0, 4 * r.noise!.fbm + 0.5));
    expect(r.layers.dirt).toBeCloseTo(w, 12);
    r.material.albedo.forEach((v, i) => expect(v).toBeCloseTo(inputs().base.albedo[i] * (1 - w), 12));
  });

  it('the emissive term is factor × texel, added to the lit colour before tone mapping', () => {
    const p = params({ toneMapping: 'reinhard' });
    const plain = mirrorShading(p, inputs());
    const glow = mirrorShading(p, inputs({ emissive: { factor: [0, 0.8, 0], texel: [1, 0.5, 1] } }));
    expect(glow.emissive).toEqual([0, 0.4, 0]);
    expect(glow.color.linear[1] - plain.color.linear[1]).toBeCloseTo(0.4, 12);
    expect(glow.color.linear[0]).toBeCloseTo(plain.color.linear[0], 12);
  });

  it('clouds: the fBm mixes sky and cloud colour, shown without lights or tone mapping', () => {
    const p = params({ study: 'clouds', cloudCover: 0.5, cloudSoftness: 0.35, skyColor: '#3f7fcf', cloudColor: '#ffffff' });
    const r = mirrorShading(p, inputs());
    const t = Math.min(1, Math.max(0, (r.noise!.fbm * 0.5 + 0.5 - (0.5 - 0.175)) / 0.35));
    const k = t * t * (3 - 2 * t);
    const sky = hexToLinear('#3f7fcf');
    r.color.linear.forEach((v, i) => expect(v).toBeCloseTo(sky[i] + (1 - sky[i]) * k, 10));
    r.color.srgb.forEach((v, i) => expect(v).toBeCloseTo(linearToSrgb(r.color.linear[i]) * 255, 8));
    expect(r.lights).toEqual([]);
    expect(r.study!.kind).toBe('clouds');
  });

  it('sun: turbulence mixes the two colours, times the limb darkening, tone-mapped', () => {
    const p = params({ study: 'sun', limbDarkening: 0.6, sunIntensity: 1.6, toneMapping: 'reinhard' });
    const g = inputs({ view: [0, 0, 1] });
    const r = mirrorShading(p, g);
    const limb = 1 - 0.6 * (1 - g.normal[2]);
    const [a, b] = [hexToLinear(p.sunColorA), hexToLinear(p.sunColorB)];
    const t = Math.min(1, Math.max(0, 2 * r.noise!.turbulence));
    r.color.linear.forEach((v, i) => expect(v).toBeCloseTo(1.6 * (a[i] + (b[i] - a[i]) * t) * limb, 10));
    const tm = toneMap(r.color.linear, p.exposure, TONEMAP_REINHARD);
    r.color.srgb.forEach((v, i) => expect(v).toBeCloseTo(linearToSrgb(tm[i]) * 255, 8));
  });

  it('marble sets the vein albedo from |sin|; water its colour, no metal, plus the sky Fresnel reflection', () => {
    const marble = mirrorShading(params({ study: 'marble', marbleSharpness: 6 }), inputs());
    const v = Math.pow(Math.min(1, Math.max(0, 1 - marble.noise!.marble)), 6);
    const [sa, vb] = [hexToLinear(defaults().marbleColorA as string), hexToLinear(defaults().marbleColorB as string)];
    marble.material.albedo.forEach((x, i) => expect(x).toBeCloseTo(sa[i] + (vb[i] - sa[i]) * v, 10));
    const g = inputs({ base: { albedo: [0.6, 0.5, 0.4], roughness: 0.5, metallic: 1, ao: 1 } });
    const water = mirrorShading(params({ study: 'water' }), g);
    expect(water.material.metallic).toBe(0);
    expect(water.material.albedo).toEqual(hexToLinear(defaults().waterColor as string));
    const m = 1 - g.normal[2];
    const sky = hexToLinear(defaults().skyColor as string);
    water.study!.reflection!.forEach((x, i) => expect(x).toBeCloseTo((0.02 + 0.98 * m ** 5) * sky[i], 10));
  });
});
