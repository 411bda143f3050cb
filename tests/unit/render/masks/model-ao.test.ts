import { describe, expect, it } from 'vitest';
import { AO_TRIANGLES_PER_FRAME, DENSE_PRIMITIVE_TRIANGLES, aoDirectionsFor, aoDirectionsPerFrame, shadingReadsVertexAo } from '../../../../src/render/masks/model-ao';
import { defaults } from '../../../../src/params/schema';
import { DEFAULT_AO_DIRECTIONS, aoMapWidth } from '../../../../src/render/masks/vertex-ao';

describe('the vertex AO budget', () => {
  it('gives every model at least one direction per frame and small ones a few, at most 8', () => {
    expect(aoDirectionsPerFrame(1_000_000)).toBe(1);
    expect(aoDirectionsPerFrame(65_536)).toBe(3);
    expect(aoDirectionsPerFrame(8_848)).toBe(8);
    expect(aoDirectionsPerFrame(12)).toBe(8);
    expect(aoDirectionsPerFrame(0)).toBe(8);
    for (const t of [1000, 20_000, 65_536, 200_000]) expect(aoDirectionsPerFrame(t) * t).toBeLessThanOrEqual(Math.max(AO_TRIANGLES_PER_FRAME, t));
  });

  it('halves the directions only above the dense threshold', () => {
    expect(aoDirectionsFor(DENSE_PRIMITIVE_TRIANGLES)).toBe(DEFAULT_AO_DIRECTIONS);
    expect(aoDirectionsFor(1_048_576)).toBe(DEFAULT_AO_DIRECTIONS / 2);
  });
});

describe('aoMapWidth', () => {
  it('lays vertices out about square, every vertex inside the texture', () => {
    for (const n of [1, 3, 24, 1000, 4225, 1_050_625]) {
      const w = aoMapWidth(n);
      const h = Math.ceil(n / w);
      expect(w * h).toBeGreaterThanOrEqual(n);
      expect(Math.abs(w - h)).toBeLessThanOrEqual(1);
    }
  });
});

describe('shadingReadsVertexAo', () => {
  it('is true for the AO view only, so the default shading compiles no AO fetch', () => {
    expect(shadingReadsVertexAo({ ...defaults(), debugView: 'ao' })).toBe(true);
    expect(shadingReadsVertexAo(defaults())).toBe(false);
    expect(shadingReadsVertexAo({ ...defaults(), debugView: 'normal' })).toBe(false);
  });
});
