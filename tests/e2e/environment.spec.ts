// The environment light (image-based light from the procedural environments) in the browser:
// a metal sphere is lit by the studio alone and shows its soft boxes, a rough one is smoother,
// `none` leaves it dark, the maps survive a context loss, and the background can show the
// environment. Physics of the formulas: tests/unit/math/ibl.test.ts.
import { expect, test } from '@playwright/test';
import type { PNG } from 'pngjs';
import { boot, coverage, diffFraction, isObjectPixel, loseAndRestoreContext, meanLuma, screenshotPng, waitIdle } from './util';

const LIGHTS_OFF = 'light1On=0&light2On=0&light3On=0&light4On=0';
const METAL_SPHERE = `model=sphere&materialOverride=1&metallic=1&albedo=f2f2f2&${LIGHTS_OFF}`;

const luma = (d: ArrayLike<number>, i: number): number => 0.2126 * d[i] + 0.7152 * d[i + 1] + 0.0722 * d[i + 2];

/** Mean squared luma gradient inside the model (4 pixels clear of its silhouette, whose edge would dominate): the high-frequency energy. */
function gradientEnergy(png: PNG): number {
  const { width: w, height: h, data: d } = png;
  let sum = 0;
  let n = 0;
  const M = 4;
  for (let y = M; y < h - M; y++)
    for (let x = M; x < w - M; x++) {
      const i = (y * w + x) * 4;
      const around = [i - 4 * M, i + 4 * M, i - 4 * M * w, i + 4 * M * w];
      if (!isObjectPixel(d, i) || around.some((j) => !isObjectPixel(d, j))) continue;
      const gx = luma(d, i + 4) - luma(d, i - 4);
      const gy = luma(d, i + 4 * w) - luma(d, i - 4 * w);
      sum += gx * gx + gy * gy;
      n++;
    }
  return n ? sum / n : 0;
}

test.describe('environment light', () => {
  test('a mirror-like metal sphere under the studio, point lights off, is lit and shows the soft boxes; a rough one is smoother', async ({ page }) => {
    await boot(page, `${METAL_SPHERE}&roughness=0.1&environment=studio`);
    const sharp = await screenshotPng(page);
    await page.evaluate(() => window.patina.set({ roughness: 0.9 }));
    await waitIdle(page);
    const rough = await screenshotPng(page);

    expect(coverage(sharp), 'the sphere covers part of the view').toBeGreaterThan(0.1);
    expect(meanLuma(sharp), 'lit by the environment alone').toBeGreaterThan(60);
    const sharpEnergy = gradientEnergy(sharp);
    const roughEnergy = gradientEnergy(rough);
    expect(sharpEnergy, 'the soft boxes show as edges in the reflection').toBeGreaterThan(20);
    expect(roughEnergy * 3, `roughness 0.9 (${roughEnergy.toFixed(1)}) is much smoother than 0.1 (${sharpEnergy.toFixed(1)})`).toBeLessThan(sharpEnergy);
    expect(meanLuma(rough), 'the rough metal is still lit (energy compensation)').toBeGreaterThan(40);
  });

  test('with environment none and the point lights off the same sphere is dark', async ({ page }) => {
    await boot(page, `${METAL_SPHERE}&roughness=0.1&environment=studio`);
    const studio = meanLuma(await screenshotPng(page));
    await page.evaluate(() => window.patina.set({ environment: 'none' }));
    await waitIdle(page);
    const none = await screenshotPng(page);
    expect(meanLuma(none), 'only the thesis ambient term (0.03) remains').toBeLessThan(60);
    expect(meanLuma(none) * 2).toBeLessThan(studio);
  });

  test('a context loss and restore rebuilds the environment and brings the same picture back', async ({ page }) => {
    await boot(page, `${METAL_SPHERE}&roughness=0.1&environment=studio`);
    const before = await screenshotPng(page);
    await loseAndRestoreContext(page);
    await waitIdle(page);
    const after = await screenshotPng(page);
    expect(meanLuma(after)).toBeGreaterThan(60);
    expect(diffFraction(before, after)).toBeLessThan(0.001);
  });

  test('rotation is a uniform (no rebuild); another environment rebuilds; backgroundMode=environment fills the background', async ({ page }) => {
    await boot(page, `${METAL_SPHERE}&roughness=0.1&environment=studio`);
    expect(coverage(await screenshotPng(page)), 'the clear colour around the sphere').toBeLessThan(0.6);
    const built = await page.evaluate(() => window.patina.info().environmentBuildMs);
    expect(built).toBeGreaterThan(0);
    const front = await screenshotPng(page);
    await page.evaluate(() => window.patina.set({ environmentRotation: 120 }));
    await waitIdle(page);
    expect(await page.evaluate(() => window.patina.info().environmentBuildMs), 'same maps').toBe(built);
    expect(diffFraction(front, await screenshotPng(page)), 'the reflection turned').toBeGreaterThan(0.05);

    await page.evaluate(() => window.patina.set({ environment: 'sky', backgroundMode: 'environment' }));
    await waitIdle(page);
    expect(await page.evaluate(() => window.patina.info().environmentBuildMs), 'rebuilt for the sky').not.toBe(built);
    expect(await page.evaluate(() => window.patina.info().lastError)).toBeNull();
    expect(coverage(await screenshotPng(page)), 'the sky behind the sphere, everywhere').toBeGreaterThan(0.98);
  });
});
