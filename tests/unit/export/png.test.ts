import { describe, expect, it } from 'vitest';
import { PNG } from 'pngjs';
import { crc32, dropAlpha, encodePng, filterRows } from '../../../src/export/png';

function pattern(w: number, h: number, channels: number): Uint8Array {
  const p = new Uint8Array(w * h * channels);
  for (let i = 0; i < p.length; i++) p[i] = (i * 37 + ((i / channels) | 0) * 11) & 0xff;
  return p;
}

describe('encodePng', () => {
  it('writes RGBA that a PNG decoder reads back byte for byte, faint alpha included', async () => {
    const w = 37;
    const h = 23;
    const rgba = pattern(w, h, 4);
    rgba[3] = 1; // a nearly transparent texel keeps its colour (a canvas would premultiply it away)
    const png = PNG.sync.read(Buffer.from(await encodePng(rgba, w, h, 4)));
    expect([png.width, png.height]).toEqual([w, h]);
    expect(Buffer.from(png.data).equals(Buffer.from(rgba))).toBe(true);
  });

  it('writes RGB without an alpha channel', async () => {
    const rgb = pattern(16, 9, 3);
    const png = PNG.sync.read(Buffer.from(await encodePng(rgb, 16, 9, 3)));
    for (let i = 0; i < 16 * 9; i++) {
      expect([png.data[i * 4], png.data[i * 4 + 1], png.data[i * 4 + 2], png.data[i * 4 + 3]]).toEqual([rgb[i * 3], rgb[i * 3 + 1], rgb[i * 3 + 2], 255]);
    }
  });

  it('refuses a buffer of the wrong length', async () => {
    await expect(encodePng(new Uint8Array(10), 2, 2, 3)).rejects.toThrow(/10 bytes/);
  });
});

describe('filterRows', () => {
  it('picks Sub for a horizontal ramp and Up for rows that repeat', () => {
    const w = 64;
    const ramp = new Uint8Array(w * 2 * 3);
    for (let y = 0; y < 2; y++) for (let x = 0; x < w; x++) ramp.fill(x * 4, (y * w + x) * 3, (y * w + x) * 3 + 3);
    const out = filterRows(ramp, w, 2, 3);
    expect(out[0]).toBe(1); // Sub: every byte becomes 4
    expect(out[w * 3 + 1]).toBe(2); // Up: the second row repeats the first, all zeros
  });
});

describe('crc32', () => {
  it('matches the check value of the PNG specification\'s CRC', () => {
    expect((crc32(new TextEncoder().encode('123456789')) ^ 0xffffffff) >>> 0).toBe(0xcbf43926);
  });
});

describe('dropAlpha', () => {
  it('keeps RGB in order', () => {
    expect([...dropAlpha(new Uint8Array([1, 2, 3, 4, 5, 6, 7, 8]))]).toEqual([1, 2, 3, 5, 6, 7]);
  });
});
