import { expect, test } from '@playwright/test';
import { boot, coverage, diffFraction, loseAndRestoreContext, screenshotPng } from './util';

test('WEBGL_lose_context: loss then restore brings the same picture back', async ({ page }) => {
  await boot(page, 'model=robot');
  const before = await screenshotPng(page);
  await loseAndRestoreContext(page);
  const after = await screenshotPng(page);
  expect(coverage(after)).toBeGreaterThan(0.03);
  expect(diffFraction(before, after)).toBeLessThan(0.001);
});

test('context restore rebuilds the water study and a transparent background from the frame description', async ({ page }) => {
  await boot(page, 'preset=water-4-octaves&t=2&bg=transparent');
  const before = await screenshotPng(page);
  expect(before.data[3], 'the corner is transparent').toBe(0);
  await loseAndRestoreContext(page);
  const after = await screenshotPng(page);
  expect(after.data[3], 'still transparent after the restore').toBe(0);
  expect(diffFraction(before, after)).toBeLessThan(0.001);
  expect(coverage(after, [0, 0, 0]), "the water sheet is drawn").toBeGreaterThan(0.1);
});
