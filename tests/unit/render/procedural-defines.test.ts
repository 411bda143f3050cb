import { ENUM_CONSTANTS } from '../../../src/render/enum-defines';
import { describe, expect, it } from 'vitest';
import { LAYER_DEFINES, PROCEDURAL_KEYS, withDerivedDefines } from '../../../src/render/procedural-defines';

describe('procedural defines', () => {
  it('the lists derived from the schema equal the hand-kept lists they replaced', () => {
    expect(LAYER_DEFINES).toEqual(['DIRT_LAYER', 'ROUGHNESS_LAYER', 'ALBEDO_LAYER', 'METALLIC_LAYER', 'BUMP_LAYER', 'RELIEF_LAYER']);
    expect([...PROCEDURAL_KEYS].sort()).toEqual([
      'NOISE_SPACE', 'NOISE_OCTAVES', 'BAND_LIMIT', 'NOISE_QUALITY', 'MARBLE_AXIS', 'DIRT_FRACTAL', 'ROUGHNESS_FRACTAL', 'ALBEDO_FRACTAL', 'METALLIC_FRACTAL',
      'BUMP_FRACTAL', 'BUMP_THRESHOLD', 'BUMP_INVERT', 'BUMP_METHOD', 'DEBUG_VIEW', 'STUDY', 'WATER_NORMALS',
      'DIRT_MASK', 'ROUGHNESS_MASK', 'ALBEDO_MASK', 'METALLIC_MASK', 'BUMP_MASK', 'RELIEF_MASK', 'MASK_HEIGHT_FROM',
      'NOISE_ANCHOR',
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

  it('placement masks only where a layer that is on picks one, or a mask view shows', () => {
    const C = ENUM_CONSTANTS;
    const on = withDerivedDefines({ DIRT_LAYER: true, DIRT_MASK: C.MASK_EDGE, BUMP_MASK: C.MASK_CAVITY, HAS_MESH_MASKS: true, MASK_HEIGHT_FROM: 0 });
    expect(on.PLACEMENT_MASKS).toBe(true);
    expect(on.HAS_MESH_MASKS).toBe(true);
    expect(on.BUMP_MASK_OF, 'the bump is off: its mask changes no code').toBeUndefined();
    expect([on.DIRT_MASK_OF, on.DIRT_MASK_NOT, on.DIRT_MASK]).toEqual(['edge', 0, undefined]);
    expect(on.PLACEMENT_EDGE, 'only the masks a layer reads are computed').toBe(true);
    expect(on.PLACEMENT_CAVITY).toBeUndefined();
    expect(on.MASK_HEIGHT_FROM, 'no height mask: its end changes no code').toBeUndefined();
    const inverse = withDerivedDefines({ RELIEF_LAYER: true, RELIEF_MASK: C.MASK_NOT_CAVITY });
    expect([inverse.RELIEF_MASK_OF, inverse.RELIEF_MASK_NOT, inverse.PLACEMENT_CAVITY]).toEqual(['cavity', 1, true]);
    const view = withDerivedDefines({ DIRT_LAYER: true, DIRT_MASK: C.MASK_UP, BUMP_LAYER: true, BUMP_MASK: C.MASK_EDGE, DEBUG_VIEW: C.DEBUG_VIEW_MASK_BUMP });
    expect([view.BUMP_MASK_OF, view.DIRT_MASK_OF, view.PLACEMENT_EDGE, view.PLACEMENT_UP], 'a layer view computes that layer only').toEqual(['edge', undefined, true, undefined]);
    const everywhere = withDerivedDefines({ DIRT_LAYER: true, DIRT_MASK: C.MASK_EVERYWHERE, HAS_MESH_MASKS: true, MASK_HEIGHT_FROM: 1 });
    expect(everywhere.PLACEMENT_MASKS).toBeUndefined();
    expect(everywhere.HAS_MESH_MASKS, 'mask data unused: the same program as without it').toBeUndefined();
    expect(everywhere.MASK_HEIGHT_FROM).toBeUndefined();
    expect(withDerivedDefines({ DEBUG_VIEW: C.DEBUG_VIEW_MASK_EDGE }).PLACEMENT_MASKS).toBe(true);
    expect(withDerivedDefines({ DEBUG_VIEW: C.DEBUG_VIEW_CURVATURE }).PLACEMENT_MASKS).toBe(true);
    expect(withDerivedDefines({ DEBUG_VIEW: C.DEBUG_VIEW_FBM }).PLACEMENT_MASKS).toBeUndefined();
    expect(withDerivedDefines({ HAS_MESH_MASKS: true }).HAS_MESH_MASKS, 'no procedural block').toBeUndefined();
  });
});

describe('noise quality defines', () => {
  const layer = { DIRT_LAYER: true, NOISE_OCTAVES: 4 };
  it('exact compiles no tiled code; fast reads the volume; tiled-exact computes the same pattern', () => {
    const exact = withDerivedDefines({ ...layer, NOISE_QUALITY: ENUM_CONSTANTS.NOISE_QUALITY_EXACT });
    expect(exact.NOISE_TILED).toBeUndefined();
    expect(exact.NOISE_QUALITY, 'rewritten: the exact variant of every quality is one program').toBeUndefined();
    const fast = withDerivedDefines({ ...layer, NOISE_QUALITY: ENUM_CONSTANTS.NOISE_QUALITY_FAST });
    expect(fast).toMatchObject({ NOISE_TILED: true });
    expect(fast.TILED_REFERENCE).toBeUndefined();
    expect(withDerivedDefines({ ...layer, NOISE_QUALITY: ENUM_CONSTANTS.NOISE_QUALITY_TILED_EXACT })).toMatchObject({ NOISE_TILED: true, TILED_REFERENCE: true });
    expect(withDerivedDefines({ DIRT_LAYER: false, NOISE_QUALITY: ENUM_CONSTANTS.NOISE_QUALITY_FAST }).NOISE_TILED, 'nothing reads the noise').toBeUndefined();
  });
});
