import { test, expect } from '@playwright/test';
import { boot, screenshotPng, diffFraction } from './util';

// A GLSL compile error must reach the page (naming file:line), keep the last good picture, and
// go away once a later variant compiles. To break exactly one shader variant, the served bundle
// is patched: the definition of layerWeight() is renamed, so only variants that call it (the
// dirt layer) fail, while the default scene still compiles.
test('a shader compile error is shown in the page with file:line and cleared when a later compile succeeds', async ({ page }) => {
  let patched = 0;
  await page.route(/assets\/main-[\w-]+\.js$/, async (route) => {
    const response = await route.fetch();
    const body = (await response.text()).replace(/float layerWeight\(/, () => {
      patched++;
      return 'float layerWeightRenamed(';
    });
    await route.fulfill({ response, body });
  });
  await boot(page, 'model=sphere');
  expect(patched, 'the bundle holds the layerWeight() definition').toBe(1);
  const alert = page.locator('.message.error');
  await expect(alert).toHaveCount(0);
  const before = await screenshotPng(page);

  await page.evaluate(() => window.patina.set({ dirtOn: true }));
  await expect(alert).toHaveCount(1);
  // The message names the chunk and line of the failing call, not a line of the expanded source.
  await expect(alert).toContainText(/A shader failed to compile/);
  await expect(alert).toContainText(/[\w/-]+\.glsl:\d+: .*layerWeight/);
  const info = await page.evaluate(() => window.patina.info());
  expect(info.lastError).toMatch(/\.glsl:\d+:/);
  // The last variant that compiled keeps drawing: the picture is the one before the change.
  expect(diffFraction(await screenshotPng(page), before)).toBe(0);

  await page.evaluate(() => window.patina.set({ dirtOn: false }));
  await expect(alert).toHaveCount(0);
  expect((await page.evaluate(() => window.patina.info())).lastError).toBeNull();
});
