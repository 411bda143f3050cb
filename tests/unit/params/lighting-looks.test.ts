import { describe, expect, it } from 'vitest';
import { defaults, PARAM_BY_ID } from '../../../src/params/schema';
import { LIGHTING_LOOK_IDS, STUDIO_LIGHTING, THESIS_LIGHTING } from '../../../src/params/lighting-looks';
import { PRESETS, STUDIO_LOOKS } from '../../../src/params/presets';

describe('lighting looks', () => {
  it('the defaults are the studio look; both looks set the same parameters, all in the schema', () => {
    const d = defaults();
    for (const id of LIGHTING_LOOK_IDS) {
      expect(PARAM_BY_ID.has(id), id).toBe(true);
      expect(d[id], id).toEqual(STUDIO_LIGHTING[id]);
      expect(THESIS_LIGHTING[id], id).not.toBeUndefined();
      expect(THESIS_LIGHTING[id], id).not.toEqual(STUDIO_LIGHTING[id]);
    }
    expect(Object.keys(THESIS_LIGHTING).sort()).toEqual([...LIGHTING_LOOK_IDS].sort());
  });

  it("the studio look maps with PBR Neutral, the thesis' with Reinhard and no floor", () => {
    expect(STUDIO_LIGHTING).toMatchObject({ toneMapping: 'neutral', floor: true, environment: 'studio' });
    expect(THESIS_LIGHTING).toMatchObject({ toneMapping: 'reinhard', floor: false, environment: 'none' });
  });

  it('every preset but our own looks keeps the thesis lighting, unless it names its own value', () => {
    expect(STUDIO_LOOKS.size).toBeGreaterThanOrEqual(7);
    for (const p of PRESETS) {
      if (STUDIO_LOOKS.has(p.id)) continue;
      expect(p.params.toneMapping, p.id).toBeDefined();
      expect(p.params.floor, p.id).toBe(false);
    }
  });
});
