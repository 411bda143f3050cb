// render/noise-volume/tiled-noise.ts: the fast noise's volume layout on the CPU side — the size a
// model gets, the per-octave offsets a seed gives, and the packing ranges, which must hold every
// value the bake stores (pnoiseGrad at each texel centre) without clipping.
import { describe, expect, it } from 'vitest';
import { cnoiseGrad, pnoiseGrad } from '../../../../src/math/noise';
import {
  GRADIENT_RANGE, TEXELS_PER_CELL, VALUE_RANGE, octaveOffset, packTiledNoise, tileCellsFor, tileOffsets, unpackTiledNoise, type TileCells,
} from '../../../../src/render/noise-volume/tiled-noise';
import { loadShaderSources } from '../../../shader-sources';

const box = (size: [number, number, number]) => ({ min: size.map((s) => -s / 2) as [number, number, number], max: size.map((s) => s / 2) as [number, number, number] });

describe('tileCellsFor', () => {
  it('gives a round or boxy model the 64³ volume and a flat one, or the UV noise space, the 128³', () => {
    expect(tileCellsFor(box([2, 2, 2]), 'object')).toBe(8);
    expect(tileCellsFor(box([1.2, 1.6, 0.5]), 'object')).toBe(8);
    expect(tileCellsFor(box([2, 0.05, 1.8]), 'object')).toBe(16);
    expect(tileCellsFor(box([2, 2, 2]), 'uv')).toBe(16);
    expect(tileCellsFor(null, 'object')).toBe(8);
  });
});

describe('tileOffsets', () => {
  it('gives every octave its own offset in [0, 1), moved by the seed', () => {
    for (const cells of [8, 16] as TileCells[]) {
      const a = tileOffsets(0, cells);
      expect(a.length).toBe(24);
      for (const v of a) expect(v >= 0 && v < 1).toBe(true);
      const octaves = new Set(Array.from({ length: 8 }, (_, i) => `${a[3 * i].toFixed(4)},${a[3 * i + 1].toFixed(4)}`));
      expect(octaves.size, 'no two octaves share an offset').toBe(8);
      const b = tileOffsets(1, cells);
      expect(Array.from(a).some((v, i) => Math.abs(v - b[i]) > 1e-3), 'another seed, another window').toBe(true);
      expect(Array.from(tileOffsets(0, cells))).toEqual(Array.from(a));
    }
  });

  it('matches the octave offsets the shader comment describes (R3 sequence, lattice cells in [0, 8))', () => {
    const o = octaveOffset(0);
    expect(o[0]).toBeCloseTo(8 * ((0.5 + 0.8191725134) % 1), 6);
    for (let i = 0; i < 8; i++) for (const v of octaveOffset(i)) expect(v >= 0 && v < 8).toBe(true);
  });
});

describe('pnoiseGrad (the volume\'s content)', () => {
  it('is periodic with its period and equals cnoiseGrad inside the first period', () => {
    for (let k = 0; k < 200; k++) {
      const p = [Math.random() * 6.9, Math.random() * 6.9, Math.random() * 6.9];
      const n = pnoiseGrad(p[0], p[1], p[2], 8);
      expect(pnoiseGrad(p[0] + 8, p[1] - 16, p[2] + 24, 8).map((v, i) => v - n[i]).every((d) => Math.abs(d) < 1e-5)).toBe(true);
      if (p.every((v) => Math.floor(v) + 1 < 8)) expect(n).toEqual(cnoiseGrad(p[0], p[1], p[2]));
    }
  });

  it('stays inside the packing ranges at every texel centre of both volumes (nothing clips, little is wasted)', () => {
    let widest = 0;
    for (const cells of [8, 16]) {
      const size = cells * TEXELS_PER_CELL;
      let value = 0;
      let gradient = 0;
      for (let i = 0; i < size; i++)
        for (let j = 0; j < size; j++)
          for (let k = 0; k < size; k++) {
            const n = pnoiseGrad((i + 0.5) / TEXELS_PER_CELL, (j + 0.5) / TEXELS_PER_CELL, (k + 0.5) / TEXELS_PER_CELL, cells);
            value = Math.max(value, Math.abs(n[0]));
            gradient = Math.max(gradient, Math.abs(n[1]), Math.abs(n[2]), Math.abs(n[3]));
          }
      // Measured: 8 cells 1.029 / 3.163, 16 cells 1.081 / 3.691.
      expect(value, `max |value|, ${cells} cells`).toBeLessThan(VALUE_RANGE);
      expect(gradient, `max |gradient component|, ${cells} cells`).toBeLessThan(GRADIENT_RANGE);
      widest = Math.max(widest, gradient);
    }
    expect(widest, 'the gradient range is not wastefully wide (8 bits over it)').toBeGreaterThan(0.95 * GRADIENT_RANGE);
  }, 20_000);

  it('packs into bytes and back within half a step', () => {
    const n = [0.73, -2.5, 3.1, -0.01];
    const back = unpackTiledNoise(packTiledNoise(n));
    expect(Math.abs(back[0] - n[0])).toBeLessThanOrEqual(VALUE_RANGE / 255 + 1e-9);
    for (let i = 1; i < 4; i++) expect(Math.abs(back[i] - n[i])).toBeLessThanOrEqual(GRADIENT_RANGE / 255 + 1e-9);
    expect(packTiledNoise([5, -9, 0, 0]).slice(0, 2), 'clamped, as RGBA8 stores it').toEqual([255, 0]);
  });

  it('shares its constants with noise/tiled.glsl', () => {
    const glsl = loadShaderSources()['noise/tiled.glsl'];
    expect(glsl).toContain(`#define TILED_TEXELS_PER_CELL ${TEXELS_PER_CELL.toFixed(1)}`);
    expect(glsl).toContain(`#define TILED_VALUE_RANGE ${VALUE_RANGE}`);
    expect(glsl).toContain(`#define TILED_GRADIENT_RANGE ${GRADIENT_RANGE}`);
  });
});
