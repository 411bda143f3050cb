import { expect, test } from '@playwright/test';
import { boot, collectErrors, coverage, screenshotPng, waitIdle } from './util';

test('boots with the default model, no console errors, and a complete info()', async ({ page }) => {
  const errors = collectErrors(page);
  await boot(page);
  await expect(page.locator('body')).toHaveAttribute('data-state', 'ready');
  const info = await page.evaluate(() => window.patina.info());
  expect(info.model).toContain('teapot');
  expect(info.triangles).toBeGreaterThan(1000);
  expect(info.drawCalls).toBeGreaterThanOrEqual(1);
  expect(info.width).toBe(320);
  expect(info.height).toBe(240);
  expect(info.renderer).toMatch(/SwiftShader|ANGLE/i);
  expect(info.lastError).toBeNull();
  expect(coverage(await screenshotPng(page))).toBeGreaterThan(0.1);
  expect(errors).toEqual([]);
});

test('every bundled model renders (covers at least 3 % of the view)', async ({ page }) => {
  const errors = collectErrors(page);
  await boot(page);
  const models = await page.evaluate(() => window.patina.models());
  expect(models.map((m) => m.id)).toEqual(['teapot', 'vase', 'staircase', 'robot', 'earring', 'sphere', 'grid', 'rounded-cube', 'bowl', 'sphere-grid']);
  for (const m of models) {
    await page.evaluate((id) => window.patina.load(id), m.id);
    const info = await page.evaluate(() => window.patina.info());
    expect(info.model, m.id).toContain(m.id);
    expect(info.triangles, m.id).toBeGreaterThan(0);
    const cov = coverage(await screenshotPng(page));
    // The flat grid is seen edge-on from the default camera, so it gets a lower bar.
    expect(cov, `${m.id} coverage`).toBeGreaterThan(m.id === 'grid' ? 0.005 : 0.03);
  }
  expect(errors).toEqual([]);
});

test('?model= loads a bundled model by id and by relative URL', async ({ page }) => {
  await boot(page, 'model=robot');
  expect((await page.evaluate(() => window.patina.info())).model).toContain('robot');
  await boot(page, 'model=models/vase.glb');
  expect((await page.evaluate(() => window.patina.info())).model).toContain('vase');
});

test('a ?model= that is not http(s) or relative is refused with a message', async ({ page }) => {
  await boot(page, 'model=javascript:alert(1)');
  await expect(page.locator('body')).toHaveAttribute('data-state', 'error');
  await expect(page.locator('.message.error')).toContainText(/http/i);
});

test('render on demand: an idle page draws no frames', async ({ page }) => {
  await page.clock.install(); // fakes requestAnimationFrame and timers: runFor fires what a second would
  await boot(page);
  await waitIdle(page);
  const before = await page.evaluate(() => window.patina.info().framesDrawn);
  await page.clock.runFor(1000);
  const after = await page.evaluate(() => window.patina.info().framesDrawn);
  expect(after).toBe(before);
  await page.evaluate(() => window.patina.set({ roughness: 0.8 }));
  await expect.poll(() => page.evaluate(() => window.patina.info().framesDrawn)).toBeGreaterThan(after);
});

test('keyboard orbit changes the view', async ({ page }) => {
  await boot(page);
  const a = await screenshotPng(page);
  await page.locator('#view').focus();
  await page.keyboard.press('ArrowLeft');
  await page.keyboard.press('ArrowLeft');
  const b = await screenshotPng(page);
  expect(Buffer.compare(a.data, b.data)).not.toBe(0);
});

test('screenshot() returns a PNG at the canvas size, and at 2× twice the pixels per side', async ({ page }) => {
  await boot(page);
  const one = await screenshotPng(page, 1);
  const two = await screenshotPng(page, 2);
  expect([one.width, one.height]).toEqual([320, 240]);
  expect([two.width, two.height]).toEqual([640, 480]);
});
