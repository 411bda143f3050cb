import { expect, test, type Page } from '@playwright/test';
import type { PNG } from 'pngjs';
import { boot, coverage, diffFraction, isObjectPixel, screenshotPng, waitIdle } from './util';

async function preset(page: Page, id: string, t = 2): Promise<void> {
  await page.evaluate((p) => window.patina.preset(p), id);
  await page.evaluate((s) => window.patina.time(s), t);
}

async function set(page: Page, partial: Record<string, unknown>): Promise<void> {
  expect(await page.evaluate((p) => window.patina.set(p as never).errors, partial)).toEqual([]);
}

/** Mean absolute per-channel difference of two same-size images (0–255). */
function meanAbsDiff(a: PNG, b: PNG): number {
  let sum = 0;
  for (let i = 0; i < a.data.length; i += 4) for (let c = 0; c < 3; c++) sum += Math.abs(a.data[i + c] - b.data[i + c]);
  return sum / ((a.data.length / 4) * 3);
}

/** Mean absolute Laplacian of the luminance over pixels that are not background. */
function detail(png: PNG): number {
  const { width: w, height: h, data } = png;
  const lum = (i: number) => 0.2126 * data[i] + 0.7152 * data[i + 1] + 0.0722 * data[i + 2];
  const bg = (i: number) => !isObjectPixel(data, i);
  let sum = 0;
  let n = 0;
  for (let y = 1; y < h - 1; y++)
    for (let x = 1; x < w - 1; x++) {
      const i = (y * w + x) * 4;
      const nb = [i - 4, i + 4, i - w * 4, i + w * 4];
      if (bg(i) || nb.some(bg)) continue;
      sum += Math.abs(4 * lum(i) - nb.reduce((s, j) => s + lum(j), 0));
      n++;
    }
  return n ? sum / n : 0;
}

test('every nature study draws its scene', async ({ page }) => {
  await boot(page);
  for (const id of ['clouds-sky', 'clouds-sphere', 'sun-surface', 'marble-vase', 'water-4-octaves']) {
    await preset(page, id);
    const png = await screenshotPng(page);
    expect(coverage(png), id).toBeGreaterThan(0.05);
    expect(await page.evaluate(() => window.patina.info().lastError), id).toBeNull();
  }
  // Clouds mix blue and white; the sun orange and yellow.
  await preset(page, 'clouds-sphere');
  let png = await screenshotPng(page);
  let blue = 0;
  let white = 0;
  for (let i = 0; i < png.data.length; i += 4) {
    const [r, g, b] = [png.data[i], png.data[i + 1], png.data[i + 2]];
    if (b > r + 60) blue++;
    if (r > 220 && g > 220 && b > 220) white++;
  }
  expect(blue).toBeGreaterThan(1000);
  expect(white).toBeGreaterThan(300);
  await preset(page, 'sun-surface');
  png = await screenshotPng(page);
  let warm = 0;
  for (let i = 0; i < png.data.length; i += 4) if (png.data[i] > 150 && png.data[i + 2] < png.data[i] - 80) warm++;
  expect(warm).toBeGreaterThan(5000);
});

test('water: different t differ, the same t repeats, and the 512 × 512 grid draws', async ({ page }) => {
  await boot(page);
  await preset(page, 'water-4-octaves', 1);
  const a = await screenshotPng(page);
  await page.evaluate(() => window.patina.time(3));
  const b = await screenshotPng(page);
  await page.evaluate(() => window.patina.time(1));
  const again = await screenshotPng(page);
  expect(diffFraction(a, b, 0.05)).toBeGreaterThan(0.02); // ~5 % of the frame (the water covers ~30 %)
  expect(diffFraction(a, again)).toBe(0);
  await set(page, { waterResolution: '512' });
  await screenshotPng(page);
  expect((await page.evaluate(() => window.patina.info())).triangles).toBe(512 * 512 * 2);
});

test('water: more octaves add high-frequency detail (3 → 6)', async ({ page }) => {
  await boot(page);
  const measured: number[] = [];
  for (const octaves of [3, 4, 5, 6]) {
    await preset(page, `water-${octaves}-octaves`);
    measured.push(detail(await screenshotPng(page)));
  }
  expect(measured[3], `detail 3..6 octaves: ${measured.map((m) => m.toFixed(2)).join(', ')}`).toBeGreaterThan(measured[0] * 1.1);
  expect(measured[2]).toBeGreaterThan(measured[0]);
});

test("water: the thesis' neighbour normals and the analytic normals light the waves alike", async ({ page }) => {
  await boot(page);
  await preset(page, 'water-4-octaves');
  // Compare the normals themselves (the pipeline view), not the sparkling highlights they make.
  await set(page, { waterNormals: 'analytic', debugView: 'normal' });
  const analytic = await screenshotPng(page);
  await set(page, { waterNormals: 'thesis' });
  const thesis = await screenshotPng(page);
  await page.evaluate(() => window.patina.time(4));
  const otherMoment = await screenshotPng(page);
  const methods = meanAbsDiff(analytic, thesis);
  const moments = meanAbsDiff(thesis, otherMoment);
  expect(methods, `mean |Δ| between methods ${methods.toFixed(2)}, between moments ${moments.toFixed(2)}`).toBeLessThan(moments / 3);
  expect(methods).toBeLessThan(4); // of 255, per channel, averaged over the frame
});

test('animation draws frames while playing and none once paused', async ({ page }) => {
  // Playwright's clock fakes requestAnimationFrame: runFor(800) runs the frames 0.8 s would.
  await page.clock.install();
  await boot(page);
  await page.evaluate(() => window.patina.preset('sun-surface'));
  const frames = (): Promise<number> => page.evaluate(() => window.patina.info().framesDrawn);
  const f0 = await frames();
  await page.clock.runFor(800);
  expect((await frames()) - f0).toBeGreaterThan(2);
  await set(page, { play: false });
  await waitIdle(page); // the frame already scheduled is drawn, and no other is asked for
  const f2 = await frames();
  await page.clock.runFor(800);
  expect(await frames()).toBe(f2);
});

test('?t= freezes the clock: the link reproduces the same moment', async ({ page }) => {
  await boot(page, 'preset=water-4-octaves&t=1.5');
  expect(await page.evaluate(() => window.patina.get().play)).toBe(false);
  expect(await page.evaluate(() => window.patina.time())).toBe(1.5);
  const fromLink = await screenshotPng(page);
  await page.evaluate(() => window.patina.time(0));
  const other = await screenshotPng(page);
  await page.evaluate(() => window.patina.time(1.5));
  expect(diffFraction(fromLink, await screenshotPng(page))).toBe(0);
  expect(diffFraction(fromLink, other, 0.05)).toBeGreaterThan(0.02);
});
