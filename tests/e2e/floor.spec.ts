// The floor and its contact shadow, and the studio look's exposure: the floor right under the
// model is darker than the floor far from it, the shadow is baked once per model (not per frame),
// and a white albedo reads white under the studio defaults (PBR Neutral) but not under the
// thesis' Reinhard. The lighting switch flips the whole look.
import { expect, test } from '@playwright/test';
import type { PNG } from 'pngjs';
import { boot, screenshotPng, waitIdle } from './util';

const BACKDROP: [number, number, number] = [128, 128, 128];
const luma = (d: ArrayLike<number>, i: number): number => 0.2126 * d[i] + 0.7152 * d[i + 1] + 0.0722 * d[i + 2];
const isModel = (d: ArrayLike<number>, i: number): boolean => BACKDROP.some((c, k) => Math.abs(d[i + k] - c) > 2);

/** Mean luma over the pixels of `png` in [x0, x1) × [y0, y1) that `keep` accepts. */
function meanIn(png: PNG, x0: number, x1: number, y0: number, y1: number, keep: (i: number) => boolean = () => true): { mean: number; n: number } {
  let sum = 0;
  let n = 0;
  for (let y = Math.max(0, Math.round(y0)); y < Math.min(png.height, Math.round(y1)); y++)
    for (let x = Math.max(0, Math.round(x0)); x < Math.min(png.width, Math.round(x1)); x++) {
      const i = (y * png.width + x) * 4;
      if (!keep(i)) continue;
      sum += luma(png.data, i);
      n++;
    }
  return { mean: n ? sum / n : NaN, n };
}

test.describe('floor', () => {
  test('the floor right under the model is darker than the floor far from it; far away it is the backdrop', async ({ page }) => {
    await boot(page, 'model=teapot&background=808080&floor=0');
    const off = await screenshotPng(page);
    await page.evaluate(() => window.patina.set({ floor: true }));
    await waitIdle(page);
    const on = await screenshotPng(page);

    // The model's lowest silhouette row and its width there, from the picture without a floor.
    let bottom = -1;
    for (let i = 0; i < off.data.length; i += 4) if (isModel(off.data, i)) bottom = Math.max(bottom, Math.floor(i / 4 / off.width));
    expect(bottom, 'the model is on screen').toBeGreaterThan(off.height / 2);
    let left = off.width;
    let right = -1;
    for (let y = bottom - 3; y <= bottom; y++)
      for (let x = 0; x < off.width; x++) if (isModel(off.data, (y * off.width + x) * 4)) [left, right] = [Math.min(left, x), Math.max(right, x)];
    const mid = (left + right) / 2;
    const half = Math.max(4, (right - left) / 4);
    const notModel = (i: number): boolean => !isModel(off.data, i);

    const under = meanIn(on, mid - half, mid + half, bottom + 1, bottom + 5, notModel);
    const far = meanIn(on, 0, 24, 0, 24);
    const farOff = meanIn(off, 0, 24, 0, 24);
    console.log(`floor under the model ${under.mean.toFixed(1)} (${under.n} px), far ${far.mean.toFixed(1)}`);
    expect(under.n, 'floor pixels right under the model').toBeGreaterThan(8);
    expect(under.mean, 'the contact shadow darkens the floor under the model').toBeLessThan(0.7 * far.mean);
    expect(Math.abs(far.mean - farOff.mean), 'far from the model the floor is the backdrop itself').toBeLessThan(1);
    const info = await page.evaluate(() => window.patina.info());
    expect(info.floorBakeMs, 'the shadow was baked').not.toBeNull();
  });

  test('the contact shadow is baked once per model, not per frame, and again for the next model', async ({ page }) => {
    await boot(page, 'model=teapot&floor=1');
    const first = await page.evaluate(() => window.patina.info().floorBakeMs);
    await page.evaluate(() => window.patina.set({ roughness: 0.8, floorShadow: 0.4 }));
    await waitIdle(page);
    const same = await page.evaluate(() => window.patina.info().floorBakeMs);
    expect(same, 'a parameter change draws the baked shadow again (same bake)').toBe(first);
    await page.evaluate(() => window.patina.load('sphere'));
    await waitIdle(page);
    const next = await page.evaluate(() => window.patina.info().floorBakeMs);
    expect(next, 'a new model bakes its own shadow').not.toBeNull();
    const shadowFor = async (opacity: number): Promise<number> => {
      await page.evaluate((o) => window.patina.set({ floorShadow: o }), opacity);
      await waitIdle(page);
      const png = await screenshotPng(page);
      return meanIn(png, 0, png.width, Math.floor(png.height * 0.75), png.height).mean;
    };
    expect(await shadowFor(1), 'a darker shadow at opacity 1 than at 0').toBeLessThan((await shadowFor(0)) - 1);
  });
});

test.describe('studio exposure', () => {
  /** The brightest object pixels' luma (95th percentile), on a white rough sphere. */
  async function whiteLevel(page: import('@playwright/test').Page, toneMapping: 'neutral' | 'reinhard'): Promise<number> {
    await page.evaluate((t) => window.patina.set({ toneMapping: t }), toneMapping);
    await waitIdle(page);
    const png = await screenshotPng(page);
    const values: number[] = [];
    for (let i = 0; i < png.data.length; i += 4) if (isModel(png.data, i)) values.push(luma(png.data, i));
    values.sort((a, b) => a - b);
    return values[Math.floor(values.length * 0.95)];
  }

  test('a white albedo reads white under the studio defaults (PBR Neutral), grey under the thesis Reinhard', async ({ page }) => {
    await boot(page, 'model=sphere&materialOverride=1&albedo=ffffff&metallic=0&roughness=1&background=808080');
    const neutral = await whiteLevel(page, 'neutral');
    const reinhard = await whiteLevel(page, 'reinhard');
    console.log(`white sphere, 95th percentile luma: neutral ${neutral.toFixed(0)}, reinhard ${reinhard.toFixed(0)}`);
    expect(neutral, 'white under the studio look').toBeGreaterThan(235);
    expect(reinhard, "the thesis' Reinhard greys it").toBeLessThan(neutral - 15);
  });

  test('the lighting switch flips the whole look: environment, tone mapping, backdrop and floor', async ({ page }) => {
    await boot(page, 'model=sphere');
    const pick = (): Promise<Record<string, unknown>> =>
      page.evaluate(() => {
        const p = window.patina.get() as Record<string, unknown>;
        return { environment: p.environment, toneMapping: p.toneMapping, background: p.background, floor: p.floor };
      });
    await page.getByRole('button', { name: 'Use thesis lighting' }).click();
    await waitIdle(page);
    expect(await pick()).toEqual({ environment: 'none', toneMapping: 'reinhard', background: '#0d0d0d', floor: false });
    await page.getByRole('button', { name: 'Use studio lighting' }).click();
    await waitIdle(page);
    expect(await pick()).toEqual({ environment: 'studio', toneMapping: 'neutral', background: '#45484d', floor: true });
  });
});
