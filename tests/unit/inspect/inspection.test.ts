import { describe, expect, it } from 'vitest';
import { defaults, type Params } from '../../../src/params/schema';
import { buildInspection } from '../../../src/inspect/inspection';
import { INSPECT_SLOTS, SLOT } from '../../../src/inspect/layout';
import type { InspectPixels } from '../../../src/inspect/read-back';

const params = { ...defaults(), environment: 'none', bumpThresholdOn: true, bumpThreshold: 0.1 } as Params;

/** A 3×3 read-back: every pixel covered, heights by position (GL rows bottom-up), world positions on a grid. */
function readBack(covered = true): InspectPixels {
  const slots = Array.from({ length: 9 }, (_, k) => {
    const s = new Float32Array(INSPECT_SLOTS * 4);
    const put = (slot: number, v: number[]) => s.set(v, slot * 4);
    const i = k % 3;
    const j = Math.floor(k / 3);
    if (!covered) return s;
    put(SLOT.COVER, [1, 1, 1, 0]);
    put(SLOT.FRAG, [0.5, 0.25, 1, 1]);
    put(SLOT.WORLD, [i * 0.01, j * 0.01, 0]);
    put(SLOT.NOISE_P, [i * 0.01, j * 0.01, 0, 0.01]);
    put(SLOT.HEIGHT, [0.01 * i + 0.02 * j, 0.1, 0, 0]);
    put(SLOT.SHADING, [0, 0, 1, 0]);
    put(SLOT.BUMPED, [0, 0, 1, 0]);
    put(SLOT.VIEW, [0, 0, 1, 0]);
    put(SLOT.LINEAR, [0.2, 0.2, 0.2, 1]);
    return s;
  });
  return { slots, layers: [], behind: null, x: 10, y: 20, ms: 5, pages: 12, shaderError: null };
}

describe('buildInspection', () => {
  it('the background gives null values and a null sRGB colour', () => {
    const r = buildInspection(readBack(false), params, { x: 3, y: 4 }, 7, 12);
    expect(r.covered).toBe(false);
    expect(r.color.srgb).toBeNull();
    expect(r.noise).toBeNull();
    expect(r.cpu).toBeNull();
  });

  it('sRGB is the fragment colour × 255; the magnifier lays the heights out top row first', () => {
    const r = buildInspection(readBack(), params, { x: 3, y: 4 }, 7, 12);
    expect(r.color.srgb).toEqual([127.5, 63.75, 255]);
    expect(r.pixel).toEqual({ x: 10, y: 7 });
    const h = r.bump!.heights.map((row) => row.map((v) => Math.round(v! * 1000)));
    expect(h).toEqual([[40, 50, 60], [20, 30, 40], [0, 10, 20]]); // GL row j = 2 (up) is the screen's top row
    // v1 = (2|Δp_x|, 0, s(h_right − h_left)) with Δp_x half the left-right difference
    expect(r.bump!.v1[0]).toBeCloseTo(0.02, 6);
    expect(r.bump!.v1[2]).toBeCloseTo(params.bumpStrength * 0.02, 6);
    expect(r.bump!.v2[2]).toBeCloseTo(params.bumpStrength * 0.04, 6);
    expect(r.bump!.angle).toBeGreaterThan(0);
  });

  it('blended layers: the front one is described, and srgb is the layers composited over what is behind', () => {
    const layer = (rgba: number[], depth: number) => readBack().slots.map((slots) => {
      const s = new Float32Array(slots);
      s.set(rgba, SLOT.FRAG * 4);
      s.set([depth, 1, 0, 0], SLOT.DEPTH * 4);
      s.set([0.3, 0.1, 0.1, 1], SLOT.LINEAR * 4);
      return s;
    });
    const read = { ...readBack(), layers: [layer([0.4, 0, 0, 0.5], 0.2), layer([0, 0.25, 0, 0.25], 0.3)], behind: [0, 0, 1, 1] as [number, number, number, number] };
    const r = buildInspection(read, params, { x: 3, y: 4 }, 7, 12);
    expect(r.covered).toBe(true);
    expect(r.blend!.layers.map((l) => l.depth)).toEqual([expect.closeTo(0.2, 6), expect.closeTo(0.3, 6)]);
    expect(r.blend!.alpha).toBe(0.5);
    expect(r.blend!.coverage).toBeCloseTo(1 - 0.5 * 0.75, 9);
    // L0 + (1 − a0)(L1 + (1 − a1) behind), per channel, 0–255
    expect(r.color.srgb![0]).toBeCloseTo(0.4 * 255, 4);
    expect(r.color.srgb![1]).toBeCloseTo(0.5 * 0.25 * 255, 4);
    expect(r.color.srgb![2]).toBeCloseTo(0.5 * 0.75 * 255, 4);
    expect(r.blend!.layers[0].srgb[0]).toBeCloseTo(0.8 * 255, 4); // its own colour, un-premultiplied
    expect(r.color.linear![0]).toBeCloseTo(0.3, 6); // the front surface's
    expect(r.blend!.behind.opaque!.color.srgb).toEqual([127.5, 63.75, 255]); // the opaque surface behind, inspected
    expect(buildInspection(readBack(), params, { x: 3, y: 4 }, 7, 12).blend).toBeNull();
  });
});
