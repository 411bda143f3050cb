import { describe, expect, it } from 'vitest';
import { PARAM_BY_ID, defaults } from '../../../src/params/schema';
import { checkPartial, checkValue } from '../../../src/params/validate';

describe('validation', () => {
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

  it('enums accept only their option values; vec3 clamps each axis', () => {
    expect(checkValue(PARAM_BY_ID.get('study')!, 'water')).toEqual({ ok: true, value: 'water', clamped: false });
    expect(checkValue(PARAM_BY_ID.get('study')!, 'WATER').ok).toBe(false);
    expect(checkValue(PARAM_BY_ID.get('noiseOffset')!, [0, 500, 0])).toEqual({ ok: true, value: [0, 100, 0], clamped: true });
  });
});
