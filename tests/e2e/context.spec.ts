import { expect, test } from '@playwright/test';
import { boot, coverage, diffFraction, screenshotPng } from './util';

test('WEBGL_lose_context: loss then restore brings the same picture back', async ({ page }) => {
  await boot(page, 'model=robot');
  const before = await screenshotPng(page);
  await page.evaluate(() => {
    const gl = (document.getElementById('view') as HTMLCanvasElement).getContext('webgl2')!;
    (window as any).__lose = gl.getExtension('WEBGL_lose_context');
    (window as any).__lose.loseContext();
  });
  await expect.poll(() => page.evaluate(() => window.patina.info().contextLost)).toBe(true);
  await page.evaluate(() => (window as any).__lose.restoreContext());
  await expect.poll(() => page.evaluate(() => window.patina.info().contextLost)).toBe(false);
  const after = await screenshotPng(page);
  expect(coverage(after)).toBeGreaterThan(0.03);
  expect(diffFraction(before, after)).toBeLessThan(0.001);
});
