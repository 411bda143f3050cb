import { describe, expect, it } from 'vitest';
import { compareParams, parseCompareSpec, parseSweepSpec, sweepCells, sweepGrid, sweepTitle, MAX_SWEEP_VALUES } from '../../../src/params/compare-spec';
import { defaults } from '../../../src/params/schema';
import { presetBase } from '../../../src/params/url-preset';

function ok<T>(r: { ok: true; spec: T } | { ok: false; error: string }): T {
  if (!r.ok) throw new Error(r.error);
  return r.spec;
}
function error(r: { ok: boolean; error?: string }): string {
  expect(r.ok).toBe(false);
  return r.error ?? '';
}

describe('parseCompareSpec', () => {
  it('reads a preset id: side B is that preset on the defaults, whatever A is', () => {
    const spec = ok(parseCompareSpec('fig12-phong'));
    expect(spec).toMatchObject({ kind: 'preset', preset: 'fig12-phong', label: 'Robot, Phong' });
    const current = { ...defaults(), metallic: 0.123 };
    expect(compareParams(spec, current)).toEqual(presetBase('fig12-phong'));
  });

  it('reads one parameter change: side B is A with that one value changed', () => {
    const spec = ok(parseCompareSpec('shading:phong'));
    expect(spec).toMatchObject({ kind: 'param', id: 'shading', value: 'phong', label: 'shading = phong' });
    const current = { ...defaults(), metallic: 0.25 };
    const b = compareParams(spec, current);
    expect(b.shading).toBe('phong');
    expect(b.metallic).toBe(0.25);
    expect({ ...b, shading: current.shading }).toEqual(current);
  });

  it('decodes values with the link codec (booleans 1/0, enums, numbers)', () => {
    expect(ok(parseCompareSpec('bandLimit:0'))).toMatchObject({ id: 'bandLimit', value: false });
    expect(ok(parseCompareSpec('bumpMethod:thesis'))).toMatchObject({ id: 'bumpMethod', value: 'thesis' });
    expect(ok(parseCompareSpec('roughness:0.75'))).toMatchObject({ id: 'roughness', value: 0.75 });
  });

  it('refuses unknown presets and parameters, bad values and out-of-range numbers with the reason', () => {
    expect(error(parseCompareSpec('no-such-preset'))).toMatch(/unknown preset "no-such-preset"/);
    expect(error(parseCompareSpec('nope:1'))).toMatch(/unknown parameter "nope"/);
    expect(error(parseCompareSpec('shading:toon'))).toMatch(/shading must be one of pbr, phong/);
    expect(error(parseCompareSpec('roughness:2'))).toMatch(/roughness=2 is out of range \(0.02 to 1\)/);
    expect(error(parseCompareSpec(''))).toMatch(/needs a preset id/);
  });
});

describe('parseSweepSpec', () => {
  it('reads one axis, keeping the values as written for the labels', () => {
    const spec = ok(parseSweepSpec('bumpThreshold:0.3,0.2,0.1,0.05'));
    expect(spec.axes).toEqual([{ id: 'bumpThreshold', values: [0.3, 0.2, 0.1, 0.05], labels: ['0.3', '0.2', '0.1', '0.05'] }]);
    expect(sweepTitle(spec)).toBe('bumpThreshold');
  });

  it('reads two axes: the first across, the second down', () => {
    const spec = ok(parseSweepSpec('metallic:0,0.5,1;roughness:0.1,0.5,0.9'));
    expect(spec.axes.map((a) => a.id)).toEqual(['metallic', 'roughness']);
    expect(sweepGrid(spec)).toEqual({ columns: 3, rows: 3 });
    const cells = sweepCells(spec);
    expect(cells).toHaveLength(9);
    expect(cells[1]).toMatchObject({ column: 1, row: 0, values: { metallic: 0.5, roughness: 0.1 }, label: 'metallic 0.5 · roughness 0.1', short: '0.5 · 0.1' });
    expect(cells[5]).toMatchObject({ column: 2, row: 1, values: { metallic: 1, roughness: 0.5 } });
    expect(sweepTitle(spec)).toBe('metallic (across) × roughness (down)');
  });

  it('lays one axis out over the columns it is given, in reading order', () => {
    const spec = ok(parseSweepSpec('octaves:1,2,3,4,5'));
    expect(sweepGrid(spec, 2)).toEqual({ columns: 2, rows: 3 });
    expect(sweepCells(spec, 2).map((c) => [c.column, c.row, c.values.octaves])).toEqual([[0, 0, 1], [1, 0, 2], [0, 1, 3], [1, 1, 4], [0, 2, 5]]);
    expect(sweepGrid(spec)).toEqual({ columns: 5, rows: 1 });
  });

  it('sweeps switches, choices and colours too', () => {
    expect(ok(parseSweepSpec('bandLimit:1,0')).axes[0].values).toEqual([true, false]);
    expect(ok(parseSweepSpec('shading:pbr,phong')).axes[0].values).toEqual(['pbr', 'phong']);
    expect(ok(parseSweepSpec('albedo:ff0000,00ff00')).axes[0].values).toEqual(['#ff0000', '#00ff00']);
  });

  it('refuses what it cannot show honestly, naming the problem', () => {
    expect(error(parseSweepSpec('nope:1,2'))).toMatch(/unknown parameter "nope"/);
    expect(error(parseSweepSpec('metallic:0,1.5'))).toMatch(/metallic=1.5 is out of range \(0 to 1\)/);
    expect(error(parseSweepSpec('octaves:1,2.5'))).toMatch(/octaves=2.5 is out of range .*whole numbers/);
    expect(error(parseSweepSpec('metallic:0,x'))).toMatch(/metallic must be a number/);
    expect(error(parseSweepSpec('metallic'))).toMatch(/needs its values after a colon/);
    expect(error(parseSweepSpec('metallic:0,,1'))).toMatch(/comma-separated list/);
    expect(error(parseSweepSpec('metallic:0,1;metallic:0,1'))).toMatch(/on both axes/);
    expect(error(parseSweepSpec('a:1;b:2;c:3'))).toMatch(/one or two axes, not 3/);
    expect(error(parseSweepSpec('light1Position:0,0,0'))).toMatch(/vector/);
    expect(error(parseSweepSpec(`roughness:${Array.from({ length: MAX_SWEEP_VALUES + 1 }, () => 0.5).join(',')}`))).toMatch(/at most 8 per axis/);
    expect(error(parseSweepSpec('metallic:0,0.2,0.4,0.6,0.8,1,0.1;roughness:0.1,0.2,0.4,0.6,0.8,1'))).toMatch(/42 tiles; at most 36/);
    expect(error(parseSweepSpec(' '))).toMatch(/needs one or two parameters/);
  });
});
