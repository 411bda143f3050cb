import { REWRITTEN_DEFINES } from '../../../src/render/procedural-defines';
import { describe, expect, it } from 'vitest';
import { loadShaderSources } from '../../shader-sources';
import { LAYER_PARAMS, PARAMS, PARAM_BY_ID, WATER_PASS_PARAMS, defaults, isParamId, num, type EnumParam } from '../../../src/params/schema';
import { resolveIncludes } from '../../../src/render/include';

const sources = loadShaderSources();
const entries = Object.keys(sources).filter((f) => f.startsWith('entry/'));
const assembled = entries.map((e) => resolveIncludes(e, sources).code).join('\n');

/** Uniforms the engine sets itself (camera, transforms, the glTF material, the clock). */
const ENGINE_UNIFORMS = new Set([
  'u_model', 'u_normalMatrix', 'u_viewProjection', 'u_cameraPosition', 'u_time', 'u_inspectPage', 'u_inspectPeel', 'u_modelOrigin', 'u_modelRadius', 'u_gridSpacing', 'u_gridHalfSize', 'u_waterHeightMap',
  'u_baseColorFactor', 'u_metallicFactor', 'u_roughnessFactor', 'u_normalScale', 'u_occlusionStrength', 'u_emissive', 'u_alphaCutoff',
  'u_baseColorMap', 'u_metallicRoughnessMap', 'u_normalMap', 'u_occlusionMap', 'u_emissiveMap',
  'u_baseColorUvTransform', 'u_metallicRoughnessUvTransform', 'u_normalUvTransform', 'u_occlusionUvTransform', 'u_emissiveUvTransform',
  // the environment light (render/environment/): its maps in the mesh, its build passes, its background
  'u_environmentSpecular', 'u_environmentMaxLod', 'u_brdfLut', 'u_environmentSh', 'u_environmentRotation',
  'u_face', 'u_size', 'u_source', 'u_sourceSize', 'u_levelRoughness', 'u_sampleCount', 'u_lod',
  'u_inverseViewProjection', 'u_viewport', 'u_backgroundLod',
  // the fast noise (render/noise-volume/): its volume and offsets in the mesh, its bake pass
  'u_noiseVolume', 'u_noiseTileOffsets', 'u_layer', 'u_cells',
  // the floor (render/floor/): its contact-shadow bake and blur, and its quad
  'u_modelHeightRange',
  'u_floor', 'u_shadowHeight', 'u_direction', 'u_radius', 'u_contactShadow',
  // the vertex AO (render/masks/): its map in the mesh, its depth and gather passes
  'u_vertexAoMap', 'u_vertexAoWidth', 'u_lightViewProjection', 'u_targetSize', 'u_direction', 'u_depthMap', 'u_normalOffset', 'u_depthBias', 'u_maxGap',
  // animation (render/deform/): the node matrix, joint and morph textures, morph weights; point and line sets
  'u_deformMatrix', 'u_deformMirror', 'u_jointMatrices', 'u_morphTargets', 'u_morphWidth', 'u_morphVertices', 'u_morphWeights',
  'u_lineMatrix', 'u_pointSize', 'u_roundPoints',
  // the texture bake of the GLB export (src/export/bake/): its frame, dilation and read-out passes
  'u_worldNormal', 'u_tangentMatrix', 'u_offsets', 'u_background', 'u_seed',
]);

function declaredUniforms(code: string): Set<string> {
  const out = new Set<string>();
  const stripped = code.replace(/\/\/.*$/gm, '');
  for (const m of stripped.matchAll(/^\s*uniform\s+(?:(?:highp|mediump|lowp)\s+)?\w+\s+([^;]+);/gm)) {
    for (const name of m[1].split(',')) out.add(name.trim().replace(/\[.*\]$/, ''));
  }
  return out;
}

describe('schema ↔ shaders', () => {
  const declared = declaredUniforms(assembled);

  it('every uniform in the schema is declared in the assembled shaders', () => {
    for (const p of PARAMS) {
      if (!p.uniform) continue;
      expect(declared.has(p.uniform.replace(/\[\d+\]$/, '')), `${p.id} → ${p.uniform}`).toBe(true);
    }
  });

  it('every u_ uniform in the shaders is in the schema or the short engine list', () => {
    const fromSchema = new Set(PARAMS.filter((p) => p.uniform).map((p) => p.uniform!.replace(/\[\d+\]$/, '')));
    for (const u of declared) expect(fromSchema.has(u) || ENGINE_UNIFORMS.has(u), u).toBe(true);
  });

  it('every define in the schema is tested by some shader', () => {
    for (const p of PARAMS) {
      if (!p.define) continue;
      const read = REWRITTEN_DEFINES.get(p.define) ?? p.define; // a layer's *_MASK reaches the shader as *_MASK_OF
      expect(assembled, `${p.id} → ${read}`).toMatch(new RegExp(`\\b${read}\\b`));
    }
  });
});

describe('schema', () => {
  it('ids are unique and every parameter has a label and an explanation', () => {
    const ids = PARAMS.map((p) => p.id);
    expect(new Set(ids).size).toBe(ids.length);
    for (const p of PARAMS) {
      expect(p.label.length, p.id).toBeGreaterThan(0);
      expect(p.doc.length, p.id).toBeGreaterThan(15);
    }
  });
});

describe('schema fields and the lists derived from them', () => {
  it('the layer switches are the lists animation.ts and procedural-defines.ts kept by hand', () => {
    expect(LAYER_PARAMS).toEqual(['dirtOn', 'roughnessNoiseOn', 'albedoNoiseOn', 'metallicNoiseOn', 'bumpOn', 'reliefOn']);
    for (const id of LAYER_PARAMS) expect(PARAM_BY_ID.get(id)?.type, id).toBe('boolean');
  });

  it('the water pass reads what water-pass.ts listed by hand', () => {
    expect([...WATER_PASS_PARAMS].sort()).toEqual(
      ['waterHeight', 'waterFlow', 'waterSpeed', 'waterNormals', 'frequency', 'amplitude', 'persistence', 'lacunarity', 'octaves'].sort(),
    );
  });

  it('only define parameters are marked procedural-only', () => {
    for (const p of PARAMS) if (p.proceduralOnly) expect(p.define, p.id).toBeTruthy();
  });

  it('the five fractal enums share one option list and the FRACTAL constants, the six layer masks the MASK ones', () => {
    const fractals = ['dirtFractal', 'roughnessFractal', 'albedoFractal', 'metallicFractal', 'bumpFractal'].map((id) => PARAM_BY_ID.get(id) as EnumParam);
    for (const f of fractals) {
      expect(f.defineConstants, f.id).toBe('FRACTAL');
      expect(f.options, f.id).toEqual(fractals[0].options);
    }
    const masks = ['dirtMask', 'roughnessMask', 'albedoMask', 'metallicMask', 'bumpMask', 'reliefMask'].map((id) => PARAM_BY_ID.get(id) as EnumParam);
    for (const m of masks) {
      expect(m.defineConstants, m.id).toBe('MASK');
      expect(m.options, m.id).toEqual(masks[0].options);
    }
    expect(PARAMS.filter((p) => p.type === 'enum' && p.defineConstants).map((p) => p.id).sort()).toEqual([...fractals, ...masks].map((f) => f.id).sort());
  });

  it('ids from outside are checked at run time', () => {
    expect(isParamId('roughness')).toBe(true);
    expect(isParamId('roughnes')).toBe(false);
    expect(isParamId('__proto__')).toBe(false);
  });

  it('the four lights are generated with literal ids', () => {
    for (const n of [1, 2, 3, 4]) {
      for (const part of ['On', 'Position', 'Color', 'Intensity']) expect(isParamId(`light${n}${part}`), `light${n}${part}`).toBe(true);
    }
    expect(num(defaults(), 'light3Intensity')).toBe(300);
  });
});
