import { expect, test } from '@playwright/test';
import { boot, collectErrors, coverage, screenshotPng } from './util';
import { badFiles, dropFiles, multiFileGltf } from './fixtures';

test('a multi-file .gltf (json + .bin + png) dropped on the page loads', async ({ page }) => {
  const errors = collectErrors(page);
  await boot(page);
  const files = await multiFileGltf('dropped');
  expect(files.map((f) => f.name).sort()).toEqual(['dropped.gltf', 'quad.bin', 'textures/checker.png']);
  await dropFiles(page, files);
  await expect.poll(() => page.evaluate(() => window.patina.info().model)).toContain('dropped');
  await expect(page.locator('body')).toHaveAttribute('data-state', 'ready');
  const info = await page.evaluate(() => window.patina.info());
  expect(info.triangles).toBe(2);
  const png = await screenshotPng(page);
  expect(coverage(png)).toBeGreaterThan(0.05);
  // The checker texture's orange and blue both show up.
  let orange = 0;
  let blue = 0;
  for (let i = 0; i < png.data.length; i += 4) {
    const r = png.data[i];
    const b = png.data[i + 2];
    if (r > b + 40) orange++;
    if (b > r + 40) blue++;
  }
  expect(orange).toBeGreaterThan(100);
  expect(blue).toBeGreaterThan(100);
  expect(errors).toEqual([]);
});

test('each class of bad file shows its message and keeps the previous model', async ({ page }) => {
  await boot(page, 'model=robot');
  const before = await screenshotPng(page);
  for (const bad of await badFiles()) {
    await dropFiles(page, bad.files);
    await expect(page.locator('body'), bad.label).toHaveAttribute('data-state', 'error');
    await expect(page.locator('.message.error').last(), bad.label).toContainText(bad.message);
    const info = await page.evaluate(() => window.patina.info());
    expect(info.model, bad.label).toContain('robot');
    expect(info.lastError, bad.label).toMatch(bad.message);
    const after = await screenshotPng(page);
    expect(Buffer.compare(before.data, after.data), `${bad.label}: picture unchanged`).toBe(0);
  }
});

test('patina.load() rejects with the same error the page shows', async ({ page }) => {
  await boot(page);
  const message = await page.evaluate(() => window.patina.load('models/does-not-exist.glb').then(() => 'resolved', (e: Error) => e.message));
  expect(message).toMatch(/does-not-exist\.glb.*404/);
  await expect(page.locator('.message.error')).toContainText(message);
});
