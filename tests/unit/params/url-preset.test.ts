import { describe, expect, it } from 'vitest';
import { defaults } from '../../../src/params/schema';
import { PRESETS, presetParams } from '../../../src/params/presets';
import { presetBase, presetModel, readPreset } from '../../../src/params/url-preset';

describe('preset from a link', () => {
  const withModel = PRESETS.find((p) => p.model)!;

  it('a known preset is read; an unknown one is ignored with a warning that lists the known ones', () => {
    const warnings: string[] = [];
    expect(readPreset(new URLSearchParams(`preset=${withModel.id}`), warnings)).toBe(withModel.id);
    expect(readPreset(new URLSearchParams(), warnings)).toBeNull();
    expect(warnings).toEqual([]);
    expect(readPreset(new URLSearchParams('preset=nope'), warnings)).toBeNull();
    expect(warnings).toHaveLength(1);
    expect(warnings[0]).toContain(withModel.id);
  });

  it('the base values and the implied model', () => {
    expect(presetBase(withModel.id)).toEqual(presetParams(withModel));
    expect(presetBase(null)).toEqual(defaults());
    expect(presetBase('nope')).toEqual(defaults());
    expect(presetModel(withModel.id)).toBe(withModel.model);
    expect(presetModel(null)).toBeUndefined();
  });
});
