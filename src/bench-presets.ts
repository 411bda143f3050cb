// The benchmark contract's presets (CONTRACT.md §5) expressed as Patina parameters.

import type { Params } from './params/schema';
import type { Defines } from './render/program-cache';

export type BenchPreset = 'flat' | 'pbr' | 'corrosion';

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
};

export function benchPresetParams(preset: BenchPreset): Partial<Params> {
  switch (preset) {
    case 'flat':
    case 'pbr':
      return CONTRACT_METAL;
    case 'corrosion':
      return { ...CONTRACT_METAL };
    default:
      throw new Error(`unknown bench preset "${String(preset)}" (flat, pbr or corrosion)`);
  }
}

export function benchPresetDefines(preset: BenchPreset): Defines {
  return preset === 'flat' ? { UNLIT_FLAT: true } : {};
}
