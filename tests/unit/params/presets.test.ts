import { describe, expect, it } from 'vitest';
import { PRESETS, presetParams } from '../../../src/params/presets';
import { checkPartial } from '../../../src/params/validate';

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
