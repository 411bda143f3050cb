import { describe, expect, it } from 'vitest';
import { loadShaderSources } from '../shader-sources';
import { PARAMS, defaults } from '../../src/params/schema';
import { PRESETS, presetParams } from '../../src/params/presets';
import { checkPartial } from '../../src/params/validate';
import { resolveIncludes } from '../../src/render/include';

const sources = loadShaderSources();
const entries = Object.keys(sources).filter((f) => f.startsWith('entry/'));
const assembled = entries.map((e) => resolveIncludes(e, sources).code).join('\n');

/** Uniforms the engine sets itself (camera, transforms, the glTF material, the clock). */
const ENGINE_UNIFORMS = new Set([
  'u_model', 'u_normalMatrix', 'u_viewProjection', 'u_cameraPosition', 'u_time', 'u_modelOrigin', 'u_modelRadius', 'u_gridSpacing', 'u_gridHalfSize', 'u_waterHeightMap',
  'u_baseColorFactor', 'u_metallicFactor', 'u_roughnessFactor', 'u_normalScale', 'u_occlusionStrength', 'u_emissive', 'u_alphaCutoff',
  'u_baseColorMap', 'u_metallicRoughnessMap', 'u_normalMap', 'u_occlusionMap', 'u_emissiveMap',
  'u_baseColorUvTransform', 'u_metallicRoughnessUvTransform', 'u_normalUvTransform', 'u_occlusionUvTransform', 'u_emissiveUvTransform',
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
      expect(assembled, `${p.id} → ${p.define}`).toMatch(new RegExp(`\\b${p.define}\\b`));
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

  it('every default passes its own validation unchanged', () => {
    const checked = checkPartial(defaults());
    expect(checked.errors).toEqual([]);
    expect(checked.clamped).toEqual([]);
  });

  it('validation refuses unknown ids and wrong types, and clamps out-of-range numbers', () => {
    const c = checkPartial({ nope: 1, roughness: 'high', metallic: 7, albedo: 'red', octaves: 3.6 });
    expect(c.errors.join('\n')).toMatch(/unknown parameter "nope"/);
    expect(c.errors.join('\n')).toMatch(/roughness must be a finite number/);
    expect(c.errors.join('\n')).toMatch(/albedo must be a colour/);
    expect(c.values.metallic).toBe(1);
    expect(c.values.octaves).toBe(4);
    expect(c.clamped).toContain('metallic');
  });
});

describe('presets', () => {
  it('every preset is valid against the schema, nothing clamped', () => {
    for (const p of PRESETS) {
      const c = checkPartial(p.params);
      expect(c.errors, p.id).toEqual([]);
      expect(c.clamped, p.id).toEqual([]);
    }
  });

  it('every thesis figure of chapter 3 has its presets', () => {
    const ids = new Set(PRESETS.map((p) => p.id));
    const expected = [
      'fig13-light-dirt', 'fig13-heavy-dirt', 'fig14-light-dirt', 'fig14-heavy-dirt', 'fig15a-roughness', 'fig15b-albedo',
      ...'abcde'.split('').map((l) => `fig17${l}`), ...'abcdef'.split('').map((l) => `fig18${l}`),
      ...'abcde'.split('').map((l) => `fig19${l}`), 'fig20a', 'fig20b', 'fig20c', 'fig21-rusty-staircase',
    ];
    for (const id of expected) expect(ids.has(id), id).toBe(true);
  });

  it('threshold sweeps follow the thesis: none, then decreasing thresholds', () => {
    const fig18 = PRESETS.filter((p) => /^fig18/.test(p.id)).map((p) => presetParams(p));
    expect(fig18[0].bumpThresholdOn).toBe(false);
    expect(fig18.slice(1).map((p) => p.bumpThreshold)).toEqual([0.3, 0.2, 0.1, 0.05, 0.01]);
    expect(fig18.every((p) => p.bumpFractal === 'fbm' && p.bumpOn === true)).toBe(true);
  });
});
