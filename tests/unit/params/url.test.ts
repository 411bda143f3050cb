import { describe, expect, it } from 'vitest';
import { PARAMS, PARAM_BY_ID, defaults } from '../../../src/params/schema';
import { decodeValue, encodeValue, parseNumber, readParamValues, writeParamValues } from '../../../src/params/url';
import { otherValue, setValue } from '../helpers/params';

describe('value codec', () => {
  it('every value round-trips through its string form', () => {
    PARAMS.forEach((def, k) => {
      const v = otherValue(def, k);
      expect(decodeValue(def, encodeValue(def, v)), def.id).toEqual({ ok: true, value: v, clamped: false });
    });
  });

  it('encodes booleans as 1/0, colours without #, vec3 as x,y,z', () => {
    const bool = PARAMS.find((p) => p.type === 'boolean')!;
    const color = PARAMS.find((p) => p.type === 'color')!;
    const vec = PARAMS.find((p) => p.type === 'vec3')!;
    const p = defaults();
    setValue(p, bool.id, !bool.default);
    setValue(p, color.id, '#a1b2c3');
    setValue(p, vec.id, [1, -2.5, 3]);
    const q = new URLSearchParams();
    writeParamValues(q, p, [defaults()]);
    expect(q.get(bool.id)).toBe(bool.default ? '0' : '1');
    expect(q.get(color.id)).toBe('a1b2c3');
    expect(q.get(vec.id)).toBe('1,-2.5,3');
  });

  it('numbers: decimal only (no hex, no empty text, no Infinity)', () => {
    expect(parseNumber('1.5e3')).toBe(1500);
    for (const bad of ['0x10', '', 'Infinity', '1,2', 'abc']) expect(parseNumber(bad), bad).toBeNull();
    const num = PARAMS.find((p) => p.type === 'number')!;
    expect(readParamValues(new URLSearchParams(`${num.id}=0x10`)).explicit).toEqual({});
    expect(readParamValues(new URLSearchParams(`${num.id}=`)).warnings).toHaveLength(1);
  });

  it('out-of-range numbers are clamped and say so; wrong forms are refused', () => {
    const roughness = PARAM_BY_ID.get('roughness')!;
    expect(decodeValue(roughness, '7')).toEqual({ ok: true, value: 1, clamped: true });
    expect(decodeValue(PARAM_BY_ID.get('materialOverride')!, 'maybe').ok).toBe(false);
    expect(decodeValue(PARAM_BY_ID.get('albedo')!, 'red').ok).toBe(false);
    expect(decodeValue(PARAM_BY_ID.get('noiseOffset')!, '1,2').ok).toBe(false);
  });

  it('bg=<hex> sets the background colour, bg=transparent does not', () => {
    expect(readParamValues(new URLSearchParams('bg=204060')).explicit.background).toBe('#204060');
    expect(readParamValues(new URLSearchParams('bg=fff')).explicit.background).toBe('#ffffff');
    expect(readParamValues(new URLSearchParams('bg=transparent')).explicit.background).toBeUndefined();
    expect(readParamValues(new URLSearchParams('bg=zzz')).warnings).toHaveLength(1);
    expect(readParamValues(new URLSearchParams('bg=fff&background=000000')).explicit.background).toBe('#000000');
  });
});
