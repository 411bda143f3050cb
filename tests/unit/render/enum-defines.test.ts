import { describe, expect, it } from 'vitest';
import { loadShaderSources } from '../../shader-sources';
import { activeLines, type MacroValue } from '../helpers/glsl-preprocessor';
import { PARAMS as SCHEMA_PARAMS, enumIndex, type EnumParam, type ParamDef } from '../../../src/params/schema';
import {
  ALPHA_MODES, ENUM_CONSTANTS, alphaModeConstants, constantName, constantPrefix, enumConstants,
} from '../../../src/render/enum-defines';
import { resolveIncludes } from '../../../src/render/include';

type DefinedEnum = EnumParam & { define: string };

/** The schema as plain parameter definitions (ids as strings), so tests can build variants of it. */
const PARAMS: readonly ParamDef[] = SCHEMA_PARAMS;

const ENUMS = PARAMS.filter((p): p is DefinedEnum => p.type === 'enum' && p.define !== undefined);
/** Every define that carries an enum index: the schema's and the renderer's ALPHA_MODE. */
const ENUM_DEFINES = new Map<string, string>([...ENUMS.map((e): [string, string] => [e.define, constantPrefix(e)]), ['ALPHA_MODE', 'ALPHA_MODE']]);
const PREFIXES = new Set(ENUM_DEFINES.values());

const sources = loadShaderSources();
const stripComments = (text: string): string => text.replace(/\/\*[\s\S]*?\*\//g, '').replace(/\/\/.*$/gm, '');
const code = Object.entries(sources).map(([file, text]) => ({ file, text: stripComments(text) }));
const entries = Object.keys(sources).filter((f) => f.startsWith('entry/'));

describe('the generated constants', () => {
  it('are well-formed names, one per option, with the option index as value', () => {
    expect(ENUMS.length).toBeGreaterThanOrEqual(10);
    for (const e of ENUMS) {
      e.options.forEach((o, i) => {
        const name = constantName(constantPrefix(e), o.value);
        expect(name, `${e.id}.${o.value}`).toMatch(/^[A-Z][A-Z0-9]*(_[A-Z0-9]+)+$/);
        expect(ENUM_CONSTANTS[name], name).toBe(i);
      });
    }
    expect(ENUM_CONSTANTS).toMatchObject({ STUDY_WATER: 4, DEBUG_VIEW_HEIGHT: 4, FRACTAL_MARBLE: 2, TONEMAP_NONE: 0, ALPHA_MODE_BLEND: 2 });
    expect(Object.isFrozen(ENUM_CONSTANTS)).toBe(true);
  });

  it('are unique: no two options share a name unless they are the same option of a shared prefix', () => {
    const owners = new Map<string, Set<string>>();
    for (const e of ENUMS) {
      for (const o of e.options) {
        const name = constantName(constantPrefix(e), o.value);
        owners.set(name, (owners.get(name) ?? new Set()).add(`${constantPrefix(e)}:${o.value}`));
      }
    }
    for (const [name, who] of owners) expect([...who], name).toHaveLength(1);
    const count = ENUMS.reduce((n, e) => n + (e.defineConstants ? 0 : e.options.length), 0);
    const shared = new Set(ENUMS.filter((e) => e.defineConstants).flatMap((e) => e.options.map((o) => constantName(e.defineConstants!, o.value))));
    expect(Object.keys(ENUM_CONSTANTS)).toHaveLength(count + shared.size + Object.keys(ALPHA_MODES).length);
  });

  it('do not collide with a define of the schema', () => {
    const defines = new Set(PARAMS.map((p) => p.define).filter(Boolean));
    for (const name of Object.keys(ENUM_CONSTANTS)) expect(defines.has(name), name).toBe(false);
  });

  it('every shared-prefix enum has identical options; the five fractal enums share FRACTAL', () => {
    const byPrefix = new Map<string, DefinedEnum[]>();
    for (const e of ENUMS) byPrefix.set(constantPrefix(e), [...(byPrefix.get(constantPrefix(e)) ?? []), e]);
    for (const [prefix, group] of byPrefix) {
      const values = group.map((e) => e.options.map((o) => o.value));
      for (const v of values) expect(v, prefix).toEqual(values[0]);
    }
    expect(byPrefix.get('FRACTAL')?.map((e) => e.id).sort()).toEqual(['albedoFractal', 'bumpFractal', 'dirtFractal', 'metallicFractal', 'roughnessFractal']);
  });

  it('the generator refuses shared-prefix enums whose options differ', () => {
    const a: ParamDef = { id: 'a', group: 'g', label: 'a', doc: '', type: 'enum', default: 'x', define: 'A', defineConstants: 'K', options: [{ value: 'x', label: 'x' }, { value: 'y', label: 'y' }] };
    const b: ParamDef = { ...a, id: 'b', define: 'B', options: [{ value: 'y', label: 'y' }, { value: 'x', label: 'x' }] };
    expect(() => enumConstants([a, b])).toThrow(/K_\* .*a has \[x, y\], b has \[y, x\]/);
    expect(() => enumConstants([a, { ...b, options: a.options.slice(0, 1) }])).toThrow(/identical options/);
    expect(enumConstants([a, { ...b, options: a.options }])).toEqual({ K_X: 0, K_Y: 1 });
  });

  it('option values become upper case with non-alphanumerics as _', () => {
    expect(constantName('WATER_GRID', '512')).toBe('WATER_GRID_512');
    expect(constantName('P', 'pbr-neutral v2')).toBe('P_PBR_NEUTRAL_V2');
  });
});

describe('the shaders compare enum defines only with generated names', () => {
  const OPERAND = String.raw`([A-Za-z_]\w*|\d[\w.]*)`;
  const OP = String.raw`(==|!=|<=|>=|<|>)`;

  it('every comparison of an enum define is == or != against a constant of its prefix (no `STUDY == 4`)', () => {
    let comparisons = 0;
    for (const { file, text } of code) {
      for (const [define, prefix] of ENUM_DEFINES) {
        const left = new RegExp(String.raw`\b${define}\s*${OP}\s*${OPERAND}`, 'g');
        const right = new RegExp(String.raw`${OPERAND}\s*${OP}\s*${define}\b`, 'g');
        for (const m of [...text.matchAll(left), ...text.matchAll(right)]) {
          const [op, other] = m[0].startsWith(define) ? [m[1], m[2]] : [m[2], m[1]];
          comparisons++;
          expect(op, `${file}: ${m[0]}`).toMatch(/^[!=]=$/);
          expect(other.startsWith(`${prefix}_`) && other in ENUM_CONSTANTS, `${file}: ${m[0]}`).toBe(true);
        }
      }
    }
    expect(comparisons).toBeGreaterThan(30);
  });

  it('fieldFractal compares its kind only with FRACTAL_ constants, and gets a *_FRACTAL define', () => {
    const field = code.find((c) => c.file === 'noise/field.glsl')!.text;
    const fn = /vec4\s+fieldFractal\s*\(\s*NoiseField\s+\w+\s*,\s*int\s+(\w+)\s*\)\s*\{([\s\S]*?)\n\}/.exec(field);
    expect(fn).not.toBeNull();
    const [, kind, body] = fn!;
    const uses = [...body.matchAll(new RegExp(String.raw`\b${kind}\s*${OP}\s*${OPERAND}`, 'g'))];
    expect(uses.length).toBeGreaterThanOrEqual(2);
    for (const m of uses) expect(m[2], m[0]).toMatch(/^FRACTAL_[A-Z]+$/);
    for (const { file, text } of code) {
      for (const m of text.matchAll(/\bfieldFractal\s*\((?:[^()]|\([^()]*\))*,\s*(\w+)\s*\)/g)) {
        expect(m[1], `${file}: ${m[0]}`).toMatch(/^[A-Z]+_FRACTAL$/);
      }
    }
  });

  it('fall-back definitions of enum defines name a constant (`#define TONEMAP TONEMAP_REINHARD`)', () => {
    let fallbacks = 0;
    for (const { file, text } of code) {
      for (const m of text.matchAll(/^\s*#define\s+(\w+)\s+(\S+)/gm)) {
        const prefix = ENUM_DEFINES.get(m[1]);
        if (!prefix) continue;
        fallbacks++;
        expect(m[2].startsWith(`${prefix}_`) && m[2] in ENUM_CONSTANTS, `${file}: ${m[0].trim()}`).toBe(true);
      }
    }
    expect(fallbacks).toBeGreaterThanOrEqual(1);
  });

  it('every constant name a shader uses exists', () => {
    let names = 0;
    for (const { file, text } of code) {
      for (const prefix of PREFIXES) {
        for (const m of text.matchAll(new RegExp(String.raw`\b${prefix}_[A-Z0-9_]+\b`, 'g'))) {
          if (ENUM_DEFINES.has(m[0])) continue; // another define that merely starts with the prefix
          names++;
          expect(m[0] in ENUM_CONSTANTS, `${file}: ${m[0]}`).toBe(true);
        }
      }
    }
    expect(names).toBeGreaterThan(30);
  });
});

describe('reordering an enum changes no code', () => {
  /** Switches that open every procedural branch, so the enums' #if chains are all reached. */
  const SWITCHES: Record<string, MacroValue> = {
    PROCEDURAL: true, NOISE_GRADIENT: true, NOISE_OCTAVES: 4, BAND_LIMIT: true, DIRT_LAYER: true, ROUGHNESS_LAYER: true,
    ALBEDO_LAYER: true, METALLIC_LAYER: true, BUMP_LAYER: true, BUMP_THRESHOLD: true, RELIEF_LAYER: true, HAS_UV0: true,
  };
  const resolved = entries.map((e) => ({ entry: e, code: resolveIncludes(e, sources).code }));

  function definesFor(params: readonly ParamDef[], alphaModes: Readonly<Record<string, number>>, pick: Record<string, string>): Record<string, MacroValue> {
    const d: Record<string, MacroValue> = { ...SWITCHES, ...enumConstants(params), ...alphaModeConstants(alphaModes) };
    for (const p of params) {
      if (p.type === 'enum' && p.define) d[p.define] = enumIndex(p, pick[p.id] ?? p.default);
    }
    d.ALPHA_MODE = alphaModes[pick.alphaMode ?? 'OPAQUE'];
    return d;
  }

  /** The compiled lines of every entry point for one choice of options. */
  const compiled = (params: readonly ParamDef[], alphaModes: Readonly<Record<string, number>>, pick: Record<string, string>): string[][] =>
    resolved.map((r) => activeLines(r.code, definesFor(params, alphaModes, pick)));

  /** PARAMS with every enum of `prefix` listed in reverse order (and their defaults kept). */
  const reversed = (prefix: string): ParamDef[] =>
    PARAMS.map((p) => (p.type === 'enum' && p.define && constantPrefix(p as DefinedEnum) === prefix ? { ...p, options: [...p.options].reverse() } : p));

  for (const prefix of [...new Set(ENUMS.map(constantPrefix))]) {
    it(`${prefix}: every option selects the same lines with its options reversed`, () => {
      const group = ENUMS.filter((e) => constantPrefix(e) === prefix);
      const flipped = reversed(prefix);
      expect(enumConstants(flipped)).not.toEqual(enumConstants(PARAMS));
      for (const option of group[0].options) {
        const pick = Object.fromEntries(group.map((e) => [e.id, option.value]));
        expect(compiled(flipped, ALPHA_MODES, pick), `${prefix}=${option.value}`).toEqual(compiled(PARAMS, ALPHA_MODES, pick));
      }
    });
  }

  it('ALPHA_MODE: every mode selects the same lines with the modes renumbered', () => {
    const renumbered = { OPAQUE: 2, MASK: 0, BLEND: 1 };
    for (const mode of Object.keys(ALPHA_MODES)) {
      expect(compiled(PARAMS, renumbered, { alphaMode: mode }), mode).toEqual(compiled(PARAMS, ALPHA_MODES, { alphaMode: mode }));
    }
  });

  it('the options do select different code (the comparison above is not vacuous)', () => {
    for (const [id, a, b] of [['study', 'clouds', 'water'], ['debugView', 'height', 'normal'], ['toneMapping', 'aces', 'neutral'], ['noiseSpace', 'uv', 'world']]) {
      expect(compiled(PARAMS, ALPHA_MODES, { [id]: a }), id).not.toEqual(compiled(PARAMS, ALPHA_MODES, { [id]: b }));
    }
    expect(compiled(PARAMS, ALPHA_MODES, { alphaMode: 'MASK' })).not.toEqual(compiled(PARAMS, ALPHA_MODES, { alphaMode: 'BLEND' }));
  });

  it('a digit comparison would fail this check', () => {
    const shader = '#if STUDY == 4\nwater();\n#else\nmodel();\n#endif';
    const study = ENUMS.find((e) => e.id === 'study')!;
    const flipped = { ...study, options: [...study.options].reverse() };
    const lines = (def: EnumParam) => activeLines(shader, { STUDY: enumIndex(def, 'water') });
    expect(lines(study)).toEqual(['water();']);
    expect(lines(flipped)).toEqual(['model();']);
  });

  it('a misspelt constant in an #if is an error, as in GLSL ES', () => {
    expect(() => activeLines('#if STUDY == STUDY_WATR\n#endif', { STUDY: 4, STUDY_WATER: 4 })).toThrow(/STUDY_WATR/);
  });
});
