// Unit tests of src/lab/lab-line-spec.ts: patina.setLabLine()'s argument turned into the lab's
// line, its errors, and lab().line read back in the same form.
import { describe, expect, it } from 'vitest';
import { describeLabLine, parseLabLine } from '../../../src/lab/lab-line-spec';
import { DEFAULT_LAB_LINE, isSurfaceLine } from '../../../src/lab/lab-line';

describe('parseLabLine', () => {
  it('reads a scanline (with or without the pointer), a drawn line, a plane segment and null', () => {
    expect(parseLabLine({ scanline: 120 })).toEqual({ kind: 'scanline', y: 120 });
    expect(parseLabLine({ scanline: 120, x: 33 })).toEqual({ kind: 'scanline', y: 120, x: 33 });
    expect(parseLabLine({ from: [1, 2], to: [3, 4] })).toEqual({ kind: 'screen', from: [1, 2], to: [3, 4] });
    expect(parseLabLine({ a: [0, 0, 0], b: [1, 0, 0] })).toEqual({ a: [0, 0, 0], b: [1, 0, 0] });
    expect(parseLabLine(null)).toBeNull();
  });

  it('names what is wrong', () => {
    expect(() => parseLabLine({ scanline: 'middle' })).toThrow(/canvas row/);
    expect(() => parseLabLine({ scanline: 3, x: Number.NaN })).toThrow(/x is a canvas column/);
    expect(() => parseLabLine({ from: [1, 2] })).toThrow(/two canvas points/);
    expect(() => parseLabLine({ a: [0, 0], b: [1, 0, 0] })).toThrow(/normalised model space/);
    expect(() => parseLabLine(42)).toThrow(/setLabLine takes/);
  });

  it('reads back what describeLabLine writes', () => {
    for (const spec of [{ scanline: 5, x: 6 }, { from: [1, 2], to: [3, 4] }, { a: [0, 0, 0], b: [1, 1, 0] }]) {
      const line = parseLabLine(spec)!;
      expect(parseLabLine(describeLabLine(line))).toEqual(line);
    }
    expect(describeLabLine(DEFAULT_LAB_LINE)).toEqual({ kind: 'plane', a: [-1, 0, 0], b: [1, 0, 0] });
  });

  it('tells lines on the model from the plane line', () => {
    expect(isSurfaceLine(parseLabLine({ scanline: 1 })!)).toBe(true);
    expect(isSurfaceLine(parseLabLine({ from: [0, 0], to: [9, 9] })!)).toBe(true);
    expect(isSurfaceLine(DEFAULT_LAB_LINE)).toBe(false);
  });
});
