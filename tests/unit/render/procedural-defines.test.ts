import { describe, expect, it } from 'vitest';
import { LAYER_DEFINES, PROCEDURAL_KEYS, withDerivedDefines } from '../../../src/render/procedural-defines';

describe('procedural defines', () => {
  it('the lists derived from the schema equal the hand-kept lists they replaced', () => {
    expect(LAYER_DEFINES).toEqual(['DIRT_LAYER', 'ROUGHNESS_LAYER', 'ALBEDO_LAYER', 'METALLIC_LAYER', 'BUMP_LAYER', 'RELIEF_LAYER']);
    expect([...PROCEDURAL_KEYS].sort()).toEqual([
      'NOISE_SPACE', 'NOISE_OCTAVES', 'BAND_LIMIT', 'MARBLE_AXIS', 'DIRT_FRACTAL', 'ROUGHNESS_FRACTAL', 'ALBEDO_FRACTAL', 'METALLIC_FRACTAL',
      'BUMP_FRACTAL', 'BUMP_THRESHOLD', 'BUMP_INVERT', 'BUMP_METHOD', 'DEBUG_VIEW', 'STUDY', 'WATER_NORMALS',
    ].sort());
  });

  it('with nothing reading the noise, every procedural switch is dropped', () => {
    const d = withDerivedDefines({ NOISE_OCTAVES: 6, DIRT_FRACTAL: 1, DIRT_LAYER: false, DEBUG_VIEW: 0, STUDY: 0, SHADING: 0 });
    expect(d).toEqual({ DIRT_LAYER: false, SHADING: 0 });
  });

  it('a layer, a study or a pipeline view compiles the procedural block in', () => {
    expect(withDerivedDefines({ DIRT_LAYER: true, NOISE_OCTAVES: 6 })).toEqual({ DIRT_LAYER: true, NOISE_OCTAVES: 6, PROCEDURAL: true });
    expect(withDerivedDefines({ STUDY: 2 }).PROCEDURAL).toBe(true);
    expect(withDerivedDefines({ DEBUG_VIEW: 4 }).PROCEDURAL).toBe(true);
  });

  it('the gradient loop only for the analytic bump', () => {
    expect(withDerivedDefines({ BUMP_LAYER: true, BUMP_METHOD: 0 }).NOISE_GRADIENT).toBe(true);
    expect(withDerivedDefines({ BUMP_LAYER: true, BUMP_METHOD: 1 }).NOISE_GRADIENT).toBeUndefined();
  });
});
