import { describe, expect, it } from 'vitest';
import { constName, EXPORT_ENTRY, EXPORT_SOURCES, exportDefines, exportShader, FILE_NOTES, floatLiteral } from '../../../src/export/shader-export';
import { defaults, PARAMS, type Params } from '../../../src/params/schema';
import { SHADER_SOURCES } from '../../../src/render/shader-sources';
import { hexToLinear } from '../../../src/render/uniforms';
import { loadShaderSources, SHADER_ROOT } from '../../shader-sources';
import { mulberry32 } from '../../random';

const look = (p: Partial<Params> = {}): Params => ({ ...defaults(), ...p });
/** The code after the header and the consts (every line that is not a comment). */
const codeOf = (text: string): string => text.split('\n').filter((l) => !l.startsWith('//')).join('\n');
/** The value of a PATINA_* const as written. */
const constValue = (text: string, name: string): string | undefined => new RegExp(`^const \\w+ ${name} = ([^;]+);`, 'm').exec(text)?.[1];
/** The body of the (first) function `name`. */
const body = (text: string, name: string): string => {
  const start = text.search(new RegExp(`^\\w+ ${name}\\(`, 'm'));
  expect(start, name).toBeGreaterThanOrEqual(0);
  const open = text.indexOf('{', start);
  let depth = 0;
  for (let i = open; i < text.length; i++) {
    if (text[i] === '{') depth++;
    else if (text[i] === '}' && --depth === 0) return text.slice(open + 1, i);
  }
  throw new Error(`unterminated ${name}`);
};

const ALL_ON = look({ dirtOn: true, roughnessNoiseOn: true, albedoNoiseOn: true, metallicNoiseOn: true, bumpOn: true, reliefOn: true });

describe('exportShader: a self-contained chunk', () => {
  const text = exportShader(ALL_ON, { model: 'teapot', preset: 'fig21-rusty-staircase', bounds: { center: [0.5, 1, -2], radius: 3.25 } });

  it('has no include, no directive, no #version, no main, no uniform, in or out', () => {
    expect(text).not.toMatch(/#include/);
    expect(text).not.toMatch(/^\s*#/m);
    expect(codeOf(text)).not.toMatch(/\b(main|uniform|attribute|varying|precision)\b/);
    expect(codeOf(text)).not.toMatch(/^\s*(in|out)\s+\w+\s+\w+\s*;/m);
  });

  it('leaks none of the app\'s defines into the host shader', () => {
    const names = [...Object.keys(exportDefines(ALL_ON)), 'NOISE_MAX_OCTAVES', 'TILED_NOISE_PARAMS', 'PATINA_POSITION_PARAMETER'];
    const code = codeOf(text);
    for (const n of names) expect(code, n).not.toMatch(new RegExp(`\\b${n}\\b`));
  });

  it('holds only what the entry functions reach: no fast noise, no periodic noise, no thesis bump', () => {
    for (const dead of ['sampler3D', 'pnoiseGrad', 'tiledTexel', 'bumpNormalThesis', 'bumpedNormal', 'GLSL_NOISE_LATTICE', 'float fbm(', 'debugViewColor'])
      expect(text, dead).not.toContain(dead);
    for (const needed of ['float cnoise(vec3 P, vec3 shift)', 'vec4 cnoiseGrad(', 'vec2 octaveSums(', 'OctaveSums octaveSumsGrad(', 'vec3 bumpNormalAnalytic('])
      expect(text, needed).toContain(needed);
  });

  it('has the documented entry functions', () => {
    const signatures = [
      'void patinaSurface(vec3 p, float time, inout vec3 albedo, inout float roughness, inout float metallic,',
      'void patinaSurface(vec3 p, inout vec3 albedo, inout float roughness, inout float metallic, inout vec3 normal) {',
      'float patinaHeight(vec3 p, float time) {',
      'float patinaHeight(vec3 p) {',
    ];
    for (const s of signatures) expect(text, s).toContain(s);
  });

  it('cites the thesis, Gustavson and the other sources of the chunks it inlines, with the MIT notice', () => {
    const head = text.split('\n').filter((l) => l.startsWith('//')).join('\n');
    for (const cite of [
      'B. F. D. Fragoso', '"Aplicação de textura e bump procedural em superfícies"', 'PUC-Rio, 2019',
      'Stefan Gustavson', '"Simplex noise demystified"', 'webgl-noise', 'glsl-noise', 'Copyright (C) 2011 by Stefan Gustavson (Classic noise)',
      'Permission is hereby granted', 'Musgrave', 'An image synthesizer', 'Norton, Rockwood & Skolmoski', 'psrdnoise', 'Mikkelsen',
    ]) expect(head, cite).toContain(cite);
  });

  it('says where it came from and how to call it', () => {
    expect(text).toContain('Made by Patina 0.1.0 from model teapot, preset fig21-rusty-staircase.');
    expect(text).toMatch(/^\/\/ Non-default parameters: dirtOn=1&roughnessNoiseOn=1&albedoNoiseOn=1&metallicNoiseOn=1&bumpOn=1&reliefOn=1$/m);
    expect(text).toContain('This model: centre (0.5, 1.0, -2.0), radius 3.25.');
    expect(text).toContain('(position - centre) / radius');
    expect(exportShader(look())).toContain('Non-default parameters: none (the defaults)');
  });

  it('marks each inlined file and has a note for every file the export can inline', () => {
    const sources = { ...SHADER_SOURCES, ...EXPORT_SOURCES };
    const uv = exportShader(look({ ...ALL_ON, noiseSpace: 'uv' }));
    for (const t of [text, uv]) {
      for (const m of t.matchAll(/^\/\/ ---- (\S+) \(Patina src\/shaders\): (.*)$/gm)) {
        expect(sources[m[1]], m[1]).toBeDefined();
        expect(m[2]).toBe(FILE_NOTES[m[1]]);
      }
    }
    expect(text).toContain('// ---- noise/perlin.glsl (Patina src/shaders)');
    expect(text).toContain('// ---- export/patina-surface.glsl (Patina src/shaders)');
  });

  it('is deterministic', () => {
    expect(exportShader(ALL_ON, { model: 'teapot' })).toBe(exportShader(ALL_ON, { model: 'teapot' }));
  });
});

describe('exportShader: the look it carries', () => {
  it('writes a layer parameter\'s new value, and the text changes with it', () => {
    const a = exportShader(look({ dirtOn: true, dirtAmount: 0.5 }));
    const b = exportShader(look({ dirtOn: true, dirtAmount: 0.37 }));
    expect(constValue(a, 'PATINA_DIRT_AMOUNT')).toBe('0.5');
    expect(constValue(b, 'PATINA_DIRT_AMOUNT')).toBe('0.37');
    expect(b).not.toBe(a);
    expect(b).toContain('dirtAmount=0.37');
  });

  it('colours are linear, as Patina uploads them', () => {
    const grey = floatLiteral(hexToLinear('#808080')[0]); // 0.2158605: sRGB 128 is 21.6 % linear
    expect(Math.abs(Number(grey) - 0.21586)).toBeLessThan(1e-5);
    expect(constValue(exportShader(look({ dirtOn: true, dirtColor: '#808080' })), 'PATINA_DIRT_COLOR')).toBe(`vec3(${grey}, ${grey}, ${grey})`);
  });

  it('contains only the layers that are on', () => {
    const only = (p: Partial<Params>) => exportShader(look(p));
    const dirt = only({ dirtOn: true });
    expect(dirt).toContain('PATINA_DIRT_AMOUNT');
    expect(body(dirt, 'applyMaterialLayers').trim()).toBe('s.albedo = mix(s.albedo, l.dirtColor, masks.dirt * layerWeight(fieldFractal(field, 0).x, l.dirt));');
    for (const other of ['PATINA_ROUGHNESS_', 'PATINA_ALBEDO_', 'PATINA_METALLIC_', 'PATINA_RELIEF_', 'PATINA_BUMP_STRENGTH', 'bumpNormalAnalytic', 'applyRelief', 'albedoNoise'])
      expect(codeOf(dirt), other).not.toContain(other);

    const rough = only({ roughnessNoiseOn: true, roughnessFractal: 'fbm' });
    expect(body(rough, 'applyMaterialLayers').trim()).toBe('s.roughness = mix(s.roughness, l.roughnessTarget, masks.roughness * layerWeight(fieldFractal(field, 1).x, l.roughness));');
    expect(rough).not.toContain('PATINA_DIRT_');

    const none = only({});
    expect(body(none, 'applyMaterialLayers').trim()).toBe('');
    expect(codeOf(none)).not.toMatch(/PATINA_(DIRT|ROUGHNESS|ALBEDO|METALLIC|RELIEF)_/);
    expect(none).toContain('Layers on: none');

    const bump = only({ bumpOn: true, reliefOn: true });
    expect(body(bump, 'patinaSurface')).toContain('bumpNormalAnalytic(s.N, height.yzw, PATINA_BUMP_STRENGTH)');
    expect(body(bump, 'patinaSurface')).toContain('applyRelief(');
    expect(body(bump, 'patinaField').trim()).toBe('return noiseField(q, np, footprint);'); // with the gradient
    expect(body(none, 'patinaField').trim()).toBe('return noiseFieldValue(q, np, footprint);');
  });

  it('compiles the octave count, the fractals, the threshold and band-limiting in as the app does', () => {
    const t = exportShader(look({ octaves: 7, bumpFractal: 'marble', bumpThresholdOn: false, bumpInvert: true, bandLimit: false, marbleAxis: 'z' }));
    expect(body(t, 'noiseFieldValue')).toMatch(/np\.lacunarity, 7,/);
    expect(body(t, 'patinaHeight')).toContain('fieldFractal(field, 2)');
    expect(body(t, 'bumpThreshold').trim()).toBe('return 1e9;');
    expect(body(t, 'bumpHeight')).toContain('height = -height;');
    expect(body(t, 'noiseFootprint').trim()).toBe('return 0.0;');
    expect(body(t, 'marbleAxis').trim()).toBe('return vec3(0.0, 0.0, 1.0);');
    expect(body(exportShader(look()), 'noiseFootprint')).toContain('dFdx(p)');
  });

  it('exports the exact noise, the analytic bump and no masks whatever the app drew, and says so', () => {
    const base = look({ bumpOn: true, dirtOn: true });
    const variant = look({ bumpOn: true, dirtOn: true, noiseQuality: 'fast', bumpMethod: 'thesis', dirtMask: 'cavity', study: 'marble', debugView: 'height' });
    expect(codeOf(exportShader(variant))).toBe(codeOf(exportShader(base)));
    const t = exportShader(variant);
    expect(t).toContain('noiseQuality=fast');
    expect(t).toContain('bumpMethod=thesis');
    expect(t).toContain('dirtMask=cavity');
    expect(t).toContain('study=marble is not exported');
  });

  it('in uv noise space the surface functions take the position and bump through screen derivatives', () => {
    const t = exportShader(look({ noiseSpace: 'uv', bumpOn: true }));
    expect(t).toContain('void patinaSurface(vec3 p, vec3 position, inout vec3 albedo, inout float roughness, inout float metallic, inout vec3 normal) {');
    expect(t).toContain('patinaSurface(p, 0.0, position, albedo, roughness, metallic, normal);');
    expect(body(t, 'patinaSurface')).toContain('bumpNormalSurfaceGradient(s.N, position, dot(height.yzw, dFdx(q)), dot(height.yzw, dFdy(q)), PATINA_BUMP_STRENGTH)');
    expect(t).toContain('p (noiseSpace=uv)');
  });

  it('names each const after its schema uniform, with its group, label and id', () => {
    expect(constName('u_dirtAmount')).toBe('PATINA_DIRT_AMOUNT');
    expect(constName('u_marbleFrequency')).toBe('PATINA_MARBLE_FREQUENCY');
    const t = exportShader(look({ noiseSeed: 12, noiseOffset: [1, -2.5, 0] }));
    expect(t).toContain('const int PATINA_NOISE_SEED = 12; // Noise › Seed (noiseSeed)');
    expect(t).toContain('const vec3 PATINA_NOISE_OFFSET = vec3(1.0, -2.5, 0.0); // Noise › Offset (noiseOffset)');
    for (const m of t.matchAll(/^const \w+ (PATINA_\w+) = .*\((\w+)\)$/gm)) expect(PARAMS.find((p) => p.id === m[2])?.uniform && constName(PARAMS.find((p) => p.id === m[2])!.uniform!)).toBe(m[1]);
  });
});

describe('floatLiteral', () => {
  it('is the shortest decimal that reads back as the same float32, always with a point or exponent', () => {
    expect(floatLiteral(0.1)).toBe('0.1');
    expect(floatLiteral(4)).toBe('4.0');
    expect(floatLiteral(-2.5)).toBe('-2.5');
    expect(floatLiteral(1e-9)).toBe('1e-9');
    const rnd = mulberry32(7);
    for (let i = 0; i < 2000; i++) {
      const x = (rnd() - 0.5) * 10 ** Math.floor(rnd() * 12 - 6);
      const lit = floatLiteral(x);
      expect(lit).toMatch(/^-?\d+(\.\d+)?(e-?\d+)?$/);
      expect(lit).toMatch(/[.e]/);
      expect(Math.fround(Number(lit))).toBe(Math.fround(x));
    }
  });
});

describe('exportShader: the live height function', () => {
  const source = 'float height(vec3 p) {\n  // ridges\n  return 1.0 - abs(cnoise(p * 2.0)) + 0.25 * turbulence(p);\n}';
  const look2 = look({ bumpOn: true, reliefOn: true, bumpThreshold: 0.3 });
  const text = exportShader(look2, { userHeight: source });
  const code = codeOf(text);

  it("carries the user's function verbatim, and its scope", () => {
    expect(code).toContain('  return 1.0 - abs(cnoise(p * 2.0)) + 0.25 * turbulence(p);');
    expect(code).toMatch(/^float height\(vec3 p\) \{$/m);
    expect(text).toContain('// ---- user/height.glsl (Patina src/shaders)');
    expect(text).toContain('// ---- bump/user-height.glsl (Patina src/shaders)');
    expect(code).toMatch(/^float cnoise\(vec3 q\)/m);
    expect(text).toContain('Bump height f: the live height function written in Patina');
    expect(text).toContain('bump (the live height function, threshold 0.3');
  });

  it('the bump, the relief and patinaHeight read it instead of the built-in fractal', () => {
    expect(body(code, 'patinaHeight')).toContain('userHeightValue(');
    expect(body(code, 'patinaHeight')).not.toContain('fieldFractal(');
    expect(body(code, 'patinaSurface')).toContain('userHeightField(');
    expect(body(code, 'patinaSurface')).not.toContain('fieldFractal(');
  });

  it('stays free of directives and of the USER_HEIGHT define', () => {
    expect(code).not.toMatch(/^\s*#/m);
    expect(code).not.toContain('USER_HEIGHT');
  });

  it('without one (null) is the built-in export, and another source is another file', () => {
    expect(exportShader(look2, { userHeight: null })).toBe(exportShader(look2));
    expect(codeOf(exportShader(look2))).not.toContain('float height(vec3 p)');
    expect(exportShader(look2, { userHeight: source.replace('2.0', '3.0') })).not.toBe(text);
  });
});

describe('the export chunk (src/shaders/export)', () => {
  it('is not in the renderer\'s shader table (it ships with the lazy export module)', () => {
    expect(Object.keys(SHADER_SOURCES).filter((k) => k.startsWith('export/'))).toEqual([]);
    expect(Object.keys(EXPORT_SOURCES)).toEqual([EXPORT_ENTRY]);
    expect(loadShaderSources([SHADER_ROOT])[EXPORT_ENTRY]).toBe(EXPORT_SOURCES[EXPORT_ENTRY]);
  });

  it('every function it defines reaches some export (none is dead)', () => {
    const own = [...EXPORT_SOURCES[EXPORT_ENTRY].replace(/\/\/.*$/gm, '').matchAll(/^[A-Za-z_]\w*\s+([A-Za-z_]\w*)\s*\(/gm)].map((m) => m[1]);
    const exported = [exportShader(ALL_ON), exportShader(look({ ...ALL_ON, noiseSpace: 'uv' }))].join('\n');
    for (const name of new Set(own)) expect(exported, name).toMatch(new RegExp(`^\\w+ ${name}\\(`, 'm'));
  });
});
