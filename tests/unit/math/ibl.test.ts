// Physics checks for src/math/ibl.ts, the CPU mirror of the image-based light
// (src/shaders/environment/*.glsl, lighting/ibl.glsl): the white furnace with and without the
// multiple-scattering compensation, the prefiltered levels against a brute-force reference, and
// the SH9 irradiance of functions whose irradiance is known in closed form.
import { describe, expect, it } from 'vitest';
import {
  CubeMap,
  environmentWeights,
  hammersley,
  integrateSplitSum,
  prefilter,
  prefilterReference,
  shIrradiance,
  shProject,
  type Radiance,
  type Vec3,
} from '../../../src/math/ibl';
import { prefilterSampleCount, SOURCE_SIZE, SPECULAR_LEVELS } from '../../../src/render/environment/environment-maps';

const ROUGHNESS = [0.02, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1];
const N_DOT_V = [0.1, 0.3, 0.5, 0.7, 0.9, 1];
const unit = (v: Vec3): Vec3 => {
  const l = Math.hypot(...v);
  return [v[0] / l, v[1] / l, v[2] / l];
};

/** What a surface reflects under a uniform environment of radiance 1: prefiltered = 1, E/π = 1. */
function furnace(albedo: number, metallic: number, roughness: number, NdotV: number, multiScatter: boolean, uniform: { specular: number; irradiance: number }): number {
  const w = environmentWeights(albedo, metallic, roughness, NdotV, integrateSplitSum(NdotV, roughness, 1024), multiScatter);
  return w.specular * uniform.specular + w.irradiance * uniform.irradiance;
}

describe('Hammersley points', () => {
  it('are the radical inverse in base 2', () => {
    expect(hammersley(1, 8)).toEqual([0.125, 0.5]);
    expect(hammersley(2, 8)).toEqual([0.25, 0.25]);
    expect(hammersley(3, 8)).toEqual([0.375, 0.75]);
  });
});

describe('white furnace (uniform environment of radiance 1)', () => {
  // The whole pipeline on a constant environment: the prefiltered value and the SH irradiance of it.
  const cube = new CubeMap(32, () => 1);
  const sh = shProject(cube, 1);
  const uniform = { specular: prefilter(cube, [0, 0, 1], 0.7, 64), irradiance: shIrradiance(sh, unit([0.3, 0.5, 0.8])) };

  it('the constant environment prefilters and projects to 1', () => {
    expect(uniform.specular).toBeCloseTo(1, 5);
    expect(uniform.irradiance).toBeCloseTo(1, 3);
  });

  it('a white metal keeps between 0.9 and 1 of the light at every roughness, with the energy compensation', () => {
    for (const r of ROUGHNESS)
      for (const NdotV of N_DOT_V) {
        const out = furnace(1, 1, r, NdotV, true, uniform);
        expect(out, `roughness ${r}, n·v ${NdotV}`).toBeLessThanOrEqual(1.001);
        expect(out, `roughness ${r}, n·v ${NdotV}`).toBeGreaterThanOrEqual(0.9);
      }
  });

  it('the plain split sum loses energy on rough metals (about 0.3–0.7 of it left at roughness 1)', () => {
    const left = N_DOT_V.map((NdotV) => furnace(1, 1, 1, NdotV, false, uniform));
    for (const v of left) {
      expect(v).toBeGreaterThan(0.3);
      expect(v).toBeLessThan(0.75);
    }
    expect(furnace(1, 1, 0.1, 0.9, false, uniform)).toBeGreaterThan(0.95); // smooth: nearly nothing lost
  });

  it('a white dielectric stays at or below 1', () => {
    for (const r of ROUGHNESS) for (const NdotV of N_DOT_V) expect(furnace(1, 0, r, NdotV, true, uniform)).toBeLessThanOrEqual(1.001);
  });
});

describe('prefiltered specular levels', () => {
  // A studio-like test environment: a gradient, a bright soft box and a small hot spot.
  const key = unit([-0.6, 0.5, 0.6]);
  const spot = unit([0.8, 0.2, -0.3]);
  const radiance: Radiance = (d) => {
    const dk = d[0] * key[0] + d[1] * key[1] + d[2] * key[2];
    const ds = d[0] * spot[0] + d[1] * spot[1] + d[2] * spot[2];
    return 0.2 + 0.3 * Math.max(d[1], 0) + 6 * Math.exp((dk - 1) / 0.04) + 3 * Math.exp((ds - 1) / 0.01);
  };
  const source = new CubeMap(SOURCE_SIZE, radiance);
  const directions: Vec3[] = [key, spot, unit([0, 1, 0]), unit([0.3, -0.2, 1]), unit([-0.5, 0.55, 0.75]), unit([0.75, 0.15, -0.2])];

  it("the GPU's sample counts with filtered importance sampling are within 5 % of a 4096-sample reference at every level", () => {
    for (let level = 1; level < SPECULAR_LEVELS; level++) {
      const roughness = level / (SPECULAR_LEVELS - 1);
      for (const R of directions) {
        const fast = prefilter(source, R, roughness, prefilterSampleCount(level));
        const reference = prefilterReference(radiance, R, roughness, 4096);
        expect(Math.abs(fast / reference - 1), `roughness ${roughness}, R ${R.map((x) => x.toFixed(2))}`).toBeLessThan(0.05);
      }
    }
  });

  it('rougher levels are smoother: the hot spot spreads out', () => {
    const peak = [1, 3, 5].map((level) => prefilter(source, spot, level / 5, prefilterSampleCount(level)));
    expect(peak[0]).toBeGreaterThan(peak[1]);
    expect(peak[1]).toBeGreaterThan(peak[2]);
  });
});

describe('SH9 irradiance', () => {
  const normals: Vec3[] = [[0, 0, 1], [0, 0, -1], [1, 0, 0], unit([0.3, -0.5, 0.8]), unit([-0.7, 0.7, 0.1])];

  it('of L = 1 + z is E/π = 1 + (2/3) n_z', () => {
    const sh = shProject(new CubeMap(32, (d) => 1 + d[2]), 0);
    for (const n of normals) expect(shIrradiance(sh, n)).toBeCloseTo(1 + (2 / 3) * n[2], 2);
  });

  it('of L = z² is E/π = 1/3 + (3 n_z² − 1)/12 (band 2 scaled by 1/4)', () => {
    const sh = shProject(new CubeMap(32, (d) => d[2] * d[2]), 0);
    for (const n of normals) expect(shIrradiance(sh, n)).toBeCloseTo(1 / 3 + (3 * n[2] * n[2] - 1) / 12, 2);
  });

  it('of a half-lit sphere (L = 1 above the horizon) is (1 + n_y)/2 to within the band limit', () => {
    const sh = shProject(new CubeMap(32, (d) => (d[1] > 0 ? 1 : 0)), 0);
    // Exact E/π = (1 + n_y)/2; bands 0–2 reproduce it to a few per cent (Ramamoorthi and Hanrahan 2001).
    for (const n of normals) expect(Math.abs(shIrradiance(sh, n) - (1 + n[1]) / 2)).toBeLessThan(0.06);
  });
});
