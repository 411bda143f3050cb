import { describe, expect, it } from 'vitest';
import { PARAM_BY_ID, type EnumParam } from '../../../src/params/schema';
import { legendFor } from '../../../src/ui/view-legend';

const DEBUG_VIEW = PARAM_BY_ID.get('debugView') as EnumParam;

describe('legendFor', () => {
  it('no legend for the lit image; every other view has a title from its option and a reading', () => {
    expect(legendFor(DEBUG_VIEW, 'final')).toBeNull();
    for (const o of DEBUG_VIEW.options) {
      if (o.value === 'final') continue;
      const l = legendFor(DEBUG_VIEW, o.value)!;
      expect(l.title, o.value).toBe(o.label);
      expect(l.meaning.length, o.value).toBeGreaterThan(5);
    }
  });

  it('scalar views get a 0–1 grey scale, colour views none', () => {
    expect(legendFor(DEBUG_VIEW, 'mask-edge')!.scale).toEqual(['0', '1 worn']);
    expect(legendFor(DEBUG_VIEW, 'mask-dirt')!.scale).not.toBeNull();
    expect(legendFor(DEBUG_VIEW, 'ao')!.scale).toEqual(['0 enclosed', '1 open']);
    expect(legendFor(DEBUG_VIEW, 'normal')!.scale).toBeNull();
    expect(legendFor(DEBUG_VIEW, 'albedo')!.scale).toBeNull();
  });

  it('the BRDF and bump views: grey terms get their 0–1 scale, radiance and F views read as colours', () => {
    for (const v of ['brdf-d', 'brdf-g', 'brdf-kd', 'octaves']) expect(legendFor(DEBUG_VIEW, v)!.scale, v).not.toBeNull();
    expect(legendFor(DEBUG_VIEW, 'brdf-d')!.scale).toEqual(['0', '1 peak']);
    for (const v of ['brdf-f', 'diffuse', 'specular', 'light-contribution', 'height-contour']) expect(legendFor(DEBUG_VIEW, v)!.scale, v).toBeNull();
    expect(legendFor(DEBUG_VIEW, 'height-contour')!.meaning).toMatch(/threshold/);
  });
});
