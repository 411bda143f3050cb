import { describe, expect, it } from 'vitest';
import { loadShaderSources } from '../../shader-sources';
import { INSPECT_PAGES, INSPECT_SLOTS, SLOT, SLOTS_PER_PAGE } from '../../../src/inspect/layout';

const glsl = loadShaderSources()['inspect/inspect-pass.glsl'];
const defined = (name: string): number => {
  const m = new RegExp(`^#define ${name} (\\d+)`, 'm').exec(glsl);
  if (!m) throw new Error(`${name} is not defined in inspect/inspect-pass.glsl`);
  return Number(m[1]);
};

describe('inspector slot layout', () => {
  it('every slot of the TypeScript table has the number the shader writes it at', () => {
    for (const [name, slot] of Object.entries(SLOT)) expect(defined(`INSPECT_SLOT_${name}`), name).toBe(slot);
    const glslSlots = [...glsl.matchAll(/^#define INSPECT_SLOT_(\w+) /gm)].map((m) => m[1]);
    expect(glslSlots.sort()).toEqual(Object.keys(SLOT).sort());
  });

  it('slot and page counts agree, and the pages cover every slot', () => {
    expect(defined('INSPECT_SLOTS')).toBe(INSPECT_SLOTS);
    expect(defined('INSPECT_PAGES')).toBe(INSPECT_PAGES);
    expect(INSPECT_PAGES * SLOTS_PER_PAGE).toBeGreaterThanOrEqual(INSPECT_SLOTS);
    expect(SLOT.LIGHTS + 4 * 4).toBe(SLOT.LAYERS);
    expect(SLOT.LAYERS + 1).toBe(SLOT.DEPTH);
    expect(SLOT.EMISSIVE_TEXEL + 1).toBe(INSPECT_SLOTS);
    expect(SLOT.OCTAVES + 8).toBe(SLOT.LIGHTS);
  });
});
