// Per-vertex ambient occlusion (render/masks/vertex-ao.ts) through debugView=ao: grey 0 black
// (enclosed) … 1 white (open), no tone mapping. Known cameras on the bundled bowl and sphere.

import { expect, test, type Page } from '@playwright/test';
import type { PNG } from 'pngjs';
import { boot, diffFraction, isObjectPixel, loseAndRestoreContext, screenshotPng, waitIdle } from './util';

/** Waits until the AO is done (info().pending covers it) and checks it reports so. */
async function waitForAo(page: Page): Promise<{ aoMs: number; framesDrawn: number }> {
  await waitIdle(page);
  const info = await page.evaluate(() => window.patina.info());
  expect(info.lastError).toBeNull();
  expect(info.aoProgress).toBe(1);
  expect(info.aoMs).not.toBeNull();
  return { aoMs: info.aoMs!, framesDrawn: info.framesDrawn };
}

/** Object pixels whose whole 5 × 5 neighbourhood is object too: no anti-aliased silhouette. */
function interior(png: PNG): boolean[] {
  const { width, height, data } = png;
  const object = Array.from({ length: width * height }, (_, i) => isObjectPixel(data, i * 4));
  return object.map((o, i) => {
    if (!o) return false;
    const x = i % width;
    const y = (i - x) / width;
    for (let dy = -2; dy <= 2; dy++)
      for (let dx = -2; dx <= 2; dx++) {
        const u = x + dx;
        const v = y + dy;
        if (u < 0 || v < 0 || u >= width || v >= height || !object[v * width + u]) return false;
      }
    return true;
  });
}

/** Mean grey (0–1) and count of the interior pixels that `pick(x, y)` selects. */
function meanGrey(png: PNG, pick: (x: number, y: number) => boolean): { mean: number; n: number; min: number } {
  const inner = interior(png);
  let sum = 0;
  let n = 0;
  let min = 1;
  for (let i = 0; i < inner.length; i++) {
    const x = i % png.width;
    if (!inner[i] || !pick(x, (i - x) / png.width)) continue;
    const g = png.data[i * 4 + 1] / 255;
    sum += g;
    min = Math.min(min, g);
    n++;
  }
  return { mean: n ? sum / n : NaN, n, min };
}

/** Bounding box of the interior pixels. */
function objectBox(png: PNG): { x0: number; x1: number; y0: number; y1: number } {
  const inner = interior(png);
  const box = { x0: png.width, x1: -1, y0: png.height, y1: -1 };
  inner.forEach((v, i) => {
    if (!v) return;
    const x = i % png.width;
    const y = (i - x) / png.width;
    box.x0 = Math.min(box.x0, x);
    box.x1 = Math.max(box.x1, x);
    box.y0 = Math.min(box.y0, y);
    box.y1 = Math.max(box.y1, y);
  });
  return box;
}

/** The bowl from 50° above: the inside fills the middle of the ellipse, the rim its outline. */
async function bowlFromAbove(page: Page): Promise<void> {
  await boot(page, 'model=bowl&debugView=ao');
  await page.evaluate(() => window.patina.camera({ pitch: 50 }));
}

test('bowl: the inside is darker than the outer side and the rim', async ({ page }) => {
  await boot(page, 'model=bowl&debugView=ao');
  const { aoMs } = await waitForAo(page);
  // Side view from a little below (the home camera looks down into a low dish): only the outer wall shows.
  await page.evaluate(() => window.patina.camera({ pitch: -10 }));
  await waitIdle(page);
  const side = await screenshotPng(page);
  const outer = meanGrey(side, () => true);
  await page.evaluate(() => window.patina.camera({ pitch: 50 }));
  await waitIdle(page);
  const top = await screenshotPng(page);
  const b = objectBox(top);
  const cx = (b.x0 + b.x1) / 2;
  const cy = (b.y0 + b.y1) / 2;
  const rx = (b.x1 - b.x0) / 2;
  const ry = (b.y1 - b.y0) / 2;
  const r = (x: number, y: number): number => Math.hypot((x - cx) / rx, (y - cy) / ry);
  // The inner wall near the floor (a ring inside the ellipse) and the rim (its outermost band).
  const inside = meanGrey(top, (x, y) => r(x, y) > 0.35 && r(x, y) < 0.75);
  const rim = meanGrey(top, (x, y) => r(x, y) > 0.92);
  console.log(
    `bowl AO (debugView=ao, grey 0–1): outer side ${outer.mean.toFixed(3)} (${outer.n} px), rim ${rim.mean.toFixed(3)} (${rim.n} px), ` +
      `inner wall ${inside.mean.toFixed(3)} (${inside.n} px, min ${inside.min.toFixed(3)}); AO done in ${aoMs.toFixed(0)} ms`,
  );
  expect(outer.n).toBeGreaterThan(1000);
  expect(inside.n).toBeGreaterThan(1000);
  expect(rim.n).toBeGreaterThan(100);
  // Occluders count within 0.5 R only (DEFAULT_AO_MAX_DISTANCE): this wide bowl darkens where
  // the wall curves up from the floor, not all over (measured: outer 1.000, rim 0.984, inner
  // wall 0.967 with its darkest pixels at 0.89). Without AO every one of them is 1.
  expect(outer.mean).toBeGreaterThan(0.98);
  expect(rim.mean).toBeGreaterThan(0.95);
  expect(inside.mean).toBeLessThan(outer.mean - 0.02);
  expect(inside.mean).toBeLessThan(rim.mean - 0.01);
  expect(inside.min).toBeLessThan(0.93);
});

test('sphere: nothing occludes a convex object, AO ≥ 0.95 everywhere on it', async ({ page }) => {
  await boot(page, 'model=sphere&debugView=ao');
  await waitForAo(page);
  for (const pitch of [0, 60, -60]) {
    await page.evaluate((p) => window.patina.camera({ pitch: p }), pitch);
    await waitIdle(page);
    const png = await screenshotPng(page);
    const all = meanGrey(png, () => true);
    console.log(`sphere AO at pitch ${pitch}: mean ${all.mean.toFixed(3)}, min ${all.min.toFixed(3)} over ${all.n} px`);
    expect(all.n).toBeGreaterThan(5000);
    expect(all.min).toBeGreaterThanOrEqual(0.95);
  }
});

test('the page keeps drawing while the AO refines, and the AO view updates when it is done', async ({ page }) => {
  // The staircase (38k triangles) takes a few seconds of AO slices: enough to interact meanwhile.
  await boot(page, 'model=staircase&debugView=ao');
  expect(await page.evaluate(() => window.patina.info().aoProgress)).toBeLessThan(1);
  // Move the camera and look one animation frame later (the app's frame callback, asked for by
  // the move, runs before ours in that frame; one AO slice per frame): the move is drawn while
  // most of the AO is still to come (the staircase takes about seven slices). Two frames left a
  // loaded machine, whose boot had already used up five slices, at the last one.
  const during = await page.evaluate(async () => {
    const f0 = window.patina.info().framesDrawn;
    window.patina.camera({ yaw: 30 });
    await new Promise((resolve) => requestAnimationFrame(resolve));
    return { ...window.patina.info(), drew: window.patina.info().framesDrawn > f0 };
  });
  expect(during.drew, 'the camera move was drawn').toBe(true);
  expect(during.aoProgress, 'the camera move was drawn while the AO was still refining').toBeLessThan(1);
  expect(during.pending).toBe(true);
  const { framesDrawn } = await waitForAo(page);
  expect(framesDrawn, 'a last frame shows the finished AO').toBeGreaterThan(during.framesDrawn);
});

test('once the AO is done the page is idle: no more frames', async ({ page }) => {
  await page.clock.install(); // runFor below fires what the time would
  await boot(page, 'model=bowl&debugView=ao');
  const { framesDrawn } = await waitForAo(page);
  await page.clock.runFor(2000);
  expect(await page.evaluate(() => window.patina.info().framesDrawn)).toBe(framesDrawn);
  expect(await page.evaluate(() => window.patina.info().pending)).toBe(false);
});

test('context loss: the AO is recomputed and the picture comes back the same', async ({ page }) => {
  await bowlFromAbove(page);
  await waitForAo(page);
  const before = await screenshotPng(page);
  await loseAndRestoreContext(page);
  await expect.poll(() => page.evaluate(() => window.patina.info().aoMs)).not.toBeNull();
  await waitForAo(page);
  const after = await screenshotPng(page);
  expect(diffFraction(before, after)).toBeLessThan(0.001);
});
