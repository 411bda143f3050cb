// The benchmark contract's presets (CONTRACT.md §5) expressed as Patina parameters.

import type { Params } from './params/schema';
import type { Defines } from './render/program-cache';

/** The contract's four (v1.1 adds studio), plus Patina's own `water` (the 512 × 512 animated grid of the water study), `masks` and `corrosion-fast`. */
/** Grid of the water bench preset (?waterRes= overrides it, for scaling runs). */
// From the page URL, so only a cast here: store.set checks it against the schema and the bench refuses a bad one.
const BENCH_WATER_RESOLUTION = (new URLSearchParams(location.search).get('waterRes') ?? '512') as Params['waterResolution'];

export type BenchPreset = 'flat' | 'pbr' | 'corrosion' | 'corrosion-fast' | 'masks' | 'water' | 'studio';

/** The contract's plain metal: albedo 0.9 linear ≈ sRGB #f3f3f3, metallic 1, roughness 0.35. */
const CONTRACT_METAL: Partial<Params> = {
  materialOverride: true,
  albedo: '#f3f3f3',
  metallic: 1,
  roughness: 0.35,
  ao: 1,
  toneMapping: 'reinhard',
  exposure: 1,
  ambient: 0.03,
  background: '#0d0d0d',
  environment: 'none', // the contract's lighting is the four point lights and a constant ambient
  floor: false, // the contract draws the model alone
};

export function benchPresetParams(preset: BenchPreset): Partial<Params> {
  switch (preset) {
    case 'flat':
    case 'pbr':
      return CONTRACT_METAL;
    case 'studio':
      // CONTRACT.md §5 v1.1: pbr plus image-based light from the procedural studio, built at
      // start-up (its cost counts in the time to first frame); the background stays the clear colour.
      return { ...CONTRACT_METAL, environment: 'studio', environmentIntensity: 1, environmentRotation: 0, backgroundMode: 'color' };
    case 'corrosion':
      // CONTRACT.md §5: h = min(0.1, fbm), bump scale 0.05; albedo mixed towards (0.6, 0.45, 0.3)
      // linear (sRGB #cbb395) by turbulence; roughness mix(0.35, 0.8, fbm·0.5 + 0.5). The bump uses
      // Patina's analytic method: the same normal up to the thesis' finite differences.
      return {
        ...CONTRACT_METAL,
        bumpOn: true,
        bumpFractal: 'fbm',
        bumpThresholdOn: true,
        bumpThreshold: 0.1,
        bumpStrength: 0.05,
        bumpMethod: 'analytic',
        dirtOn: true,
        dirtFractal: 'turbulence',
        dirtColor: '#cbb395',
        dirtAmount: 1,
        dirtContrast: 1,
        dirtBias: 0,
        roughnessNoiseOn: true,
        roughnessFractal: 'fbm',
        roughnessTarget: 0.8,
        roughnessAmount: 1,
        roughnessContrast: 0.5,
        roughnessBias: 0.5,
      };
    case 'corrosion-fast':
      // Patina's own: `corrosion` with the fast noise (noiseQuality=fast: each octave one lookup in the
      // tiled noise volume, baked at start-up). Its ratio to pbr in one run is the fast path's cost.
      return { ...benchPresetParams('corrosion'), noiseQuality: 'fast' };
    case 'masks':
      // Patina's own: `corrosion` with a placement mask on each of its layers (pits in the
      // cavities, the dirt facing up, the worn roughness on the edges), the mask data computed
      // before the first timed frame. Its ratio to `corrosion` in one run is the masks' cost.
      return { ...benchPresetParams('corrosion'), bumpMask: 'cavity', dirtMask: 'up', roughnessMask: 'edge' };
    case 'water':
      // play: false — the page's own clock stands still; renderFrames() advances t by 1/60 per frame.
      return { materialOverride: true, metallic: 0, roughness: 0.08, study: 'water', waterResolution: BENCH_WATER_RESOLUTION, octaves: 4, frequency: 3, play: false };
    default:
      throw new Error(`unknown bench preset "${String(preset)}" (flat, pbr, corrosion, corrosion-fast, masks, studio or water)`);
  }
}

export function benchPresetDefines(preset: BenchPreset): Defines {
  return preset === 'flat' ? { UNLIT_FLAT: true } : {};
}
