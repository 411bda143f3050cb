import { describe, expect, it } from 'vitest';
import { differenceHeatBytes, hotColour, HEAT_GAIN } from '../../../src/compare/heat';

const image = (pixels: number[][]) => ({ data: pixels.flat(), width: pixels.length, height: 1 });

describe('differenceHeatBytes', () => {
  it('is black where the images agree and rises with the largest channel difference', () => {
    const a = image([[10, 20, 30, 255], [10, 20, 30, 255], [0, 0, 0, 255], [0, 0, 0, 255]]);
    const b = image([[10, 20, 30, 255], [10, 20, 30 + 10, 255], [0, 40, 5, 255], [255, 255, 255, 255]]);
    const out = differenceHeatBytes(a, b);
    expect([...out.slice(0, 4)]).toEqual([0, 0, 0, 255]);
    expect([...out.slice(4, 8)]).toEqual([...hotColour((10 * HEAT_GAIN) / 255), 255]);
    expect([...out.slice(8, 12)]).toEqual([...hotColour((40 * HEAT_GAIN) / 255), 255]);
    expect([...out.slice(12, 16)]).toEqual([255, 255, 255, 255]);
    // Symmetric: |A − B| = |B − A|.
    expect([...differenceHeatBytes(b, a)]).toEqual([...out]);
  });

  it('refuses images of different sizes', () => {
    expect(() => differenceHeatBytes(image([[0, 0, 0, 255]]), image([[0, 0, 0, 255], [0, 0, 0, 255]]))).toThrow(/1×1 image with a 2×1/);
  });
});

describe('hotColour', () => {
  it('runs black → red → yellow → white, clamped', () => {
    expect(hotColour(0)).toEqual([0, 0, 0]);
    expect(hotColour(1 / 3)).toEqual([255, 0, 0]);
    expect(hotColour(2 / 3)).toEqual([255, 255, 0]);
    expect(hotColour(1)).toEqual([255, 255, 255]);
    expect(hotColour(5)).toEqual([255, 255, 255]);
    expect(hotColour(-1)).toEqual([0, 0, 0]);
  });
});
