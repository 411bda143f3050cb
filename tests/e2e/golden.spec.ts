import { expect, test } from '@playwright/test';
import { boot, diffFraction, expectGolden, meanLuma, screenshotPng } from './util';

// Goldens are 320×240 renders through SwiftShader; up to 1 % of pixels may differ by more than
// pixelmatch's 0.1 colour threshold (anti-aliased edges move by a pixel between builds).

test('golden: default scene', async ({ page }) => {
  await boot(page);
  expectGolden(await screenshotPng(page), 'default-scene');
});

test('golden: Phong vs PBR (thesis Figures 11–12), and they differ', async ({ page }) => {
  await boot(page, 'model=robot');
  await page.evaluate(() => window.patina.set({ materialOverride: true, shading: 'pbr' }));
  const pbr = await screenshotPng(page);
  await page.evaluate(() => window.patina.set({ shading: 'phong' }));
  const phong = await screenshotPng(page);
  expectGolden(pbr, 'robot-pbr');
  expectGolden(phong, 'robot-phong');
  expect(diffFraction(pbr, phong)).toBeGreaterThan(0.05);
});

test('lights: switching all four off leaves only the ambient term', async ({ page }) => {
  await boot(page, 'model=sphere');
  const lit = meanLuma(await screenshotPng(page));
  await page.evaluate(() => window.patina.set({ light1On: false, light2On: false, light3On: false, light4On: false }));
  const dark = meanLuma(await screenshotPng(page));
  expect(dark).toBeLessThan(lit * 0.5);
  await page.evaluate(() => window.patina.set({ light1On: true, light1Color: '#ff0000' }));
  const png = await screenshotPng(page);
  let red = 0;
  for (let i = 0; i < png.data.length; i += 4) if (png.data[i] > png.data[i + 1] + 30) red++;
  expect(red).toBeGreaterThan(200);
});
