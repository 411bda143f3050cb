// src/shaders/common/*.glsl: the chunk conventions, and the constants and tone-map matrices the
// CPU mirror (src/math/brdf.ts) must share with them.
import { describe, expect, it } from 'vitest';
import { ACES_INPUT_COLUMNS, ACES_OUTPUT_COLUMNS, EPSILON, INV_PI, PI } from '../../../src/math/brdf';
import { expectChunk, readChunk } from '../helpers/glsl-chunks';

const CHUNKS: Record<string, string[]> = {
  'common/constants.glsl': [],
  'common/color.glsl': ['vec3 linearToSrgb(vec3)'],
  'common/tonemap.glsl': ['vec3 toneMapReinhard(vec3)', 'vec3 toneMapACES(vec3)', 'vec3 toneMapPbrNeutral(vec3)', 'vec3 toneMap(vec3, float)'],
};

describe('GLSL chunks: common/', () => {
  it.each(Object.entries(CHUNKS))('%s: header comment, include guard, expected functions', (rel, functions) => {
    expectChunk(rel, functions);
  });

  it('constants.glsl defines PI, INV_PI, EPSILON with the values the TS mirror uses', () => {
    const src = readChunk('common/constants.glsl');
    const def = (name: string): number => Number(new RegExp(`#define ${name} (\\S+)`).exec(src)![1]);
    expect(def('PI')).toBe(PI);
    expect(def('INV_PI')).toBe(INV_PI);
    expect(def('EPSILON')).toBe(EPSILON);
    expect(Math.abs(PI - Math.PI)).toBeLessThan(1e-11);
    expect(Math.abs(INV_PI - 1 / Math.PI)).toBeLessThan(1e-11);
  });

  it('tonemap.glsl: TONEMAP defaults to Reinhard, each operator is selected by its mode, ACES matrices match the TS mirror', () => {
    const src = readChunk('common/tonemap.glsl');
    // The mode may be written as its index or as the generated constant (TONEMAP_REINHARD, enums.md).
    const mode = (index: number, name: string): string => `(${index}|TONEMAP_${name})`;
    expect(src).toMatch(new RegExp(`#ifndef TONEMAP\\s*\\n#define TONEMAP ${mode(1, 'REINHARD')}\\s*\\n#endif`));
    for (const [index, name, fn] of [[1, 'REINHARD', 'toneMapReinhard'], [2, 'ACES', 'toneMapACES'], [3, '(PBR_)?NEUTRAL', 'toneMapPbrNeutral']] as const) {
      expect(src).toMatch(new RegExp(`#(el)?if TONEMAP == ${mode(index, name)}\\s*\\n\\s*c = ${fn}\\(c\\);`));
    }
    expect(src).toContain('startCompression = 0.8 - 0.04');
    expect(src).toContain('desaturation = 0.15');
    const mats = [...src.matchAll(/const mat3 (\w+) = mat3\(([^)]*)\)/g)];
    expect(mats.map((m) => m[1])).toEqual(['ACESInputMat', 'ACESOutputMat']);
    const nums = (m: RegExpMatchArray): number[] => m[2]!.split(',').map((s) => Number(s.trim()));
    expect(nums(mats[0]!)).toEqual(ACES_INPUT_COLUMNS.flat());
    expect(nums(mats[1]!)).toEqual(ACES_OUTPUT_COLUMNS.flat());
  });
});
