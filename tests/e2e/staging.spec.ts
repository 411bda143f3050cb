// Staging: the model is framed in the part of the canvas the panel and toolbar leave free (a lens shift in
// the projection, not a smaller canvas), the toolbar's model label follows what is on screen, and
// the lighting indicator.
import { expect, test, type Page } from '@playwright/test';
import AxeBuilder from '@axe-core/playwright';
import type { PNG } from 'pngjs';
import { boot, isObjectPixel, screenshotPng, waitIdle } from './util';
import { PARAMS } from '../../src/params/schema';
import { ENVIRONMENT_ID, environmentParam } from '../../src/ui/lighting';

const DESKTOP = { width: 1100, height: 640 };

/** Centre of the bounding box of the object's pixels, in image pixels. */
function objectCentre(png: PNG): { x: number; y: number } {
  let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
  for (let y = 0; y < png.height; y++)
    for (let x = 0; x < png.width; x++) {
      if (!isObjectPixel(png.data, (y * png.width + x) * 4)) continue;
      x0 = Math.min(x0, x); x1 = Math.max(x1, x); y0 = Math.min(y0, y); y1 = Math.max(y1, y);
    }
  expect(x1, 'the model is on screen').toBeGreaterThan(x0);
  return { x: (x0 + x1 + 1) / 2, y: (y0 + y1 + 1) / 2 };
}

/** The screenshot's object centre once the framing has settled (the panel's size is observed). */
async function settledCentre(page: Page): Promise<{ x: number; y: number; width: number; height: number }> {
  await waitIdle(page);
  const png = await screenshotPng(page);
  return { ...objectCentre(png), width: png.width, height: png.height };
}

/** Centre of the canvas part left of the panel, in CSS pixels (DPR 1: image pixels). */
async function freeCentreX(page: Page): Promise<number> {
  return page.evaluate(() => {
    const canvas = document.getElementById('view')!.getBoundingClientRect();
    const panel = document.getElementById('panel')!.getBoundingClientRect();
    return (canvas.left + panel.left) / 2;
  });
}

/** Centre of the canvas part below the toolbar (beside the panel it covers the top too), in CSS pixels. */
async function freeCentreY(page: Page): Promise<number> {
  return page.evaluate(() => {
    const canvas = document.getElementById('view')!.getBoundingClientRect();
    const toolbar = document.getElementById('toolbar')!.getBoundingClientRect();
    return (toolbar.bottom + canvas.bottom) / 2;
  });
}

test.describe('framing on a desktop', () => {
  test.use({ viewport: DESKTOP });

  test('with the panel open the model is centred in the free part; collapsed or hidden (H), in the canvas', async ({ page }) => {
    await boot(page, 'model=sphere');
    const free = await freeCentreX(page);
    expect(free, 'the panel covers the right of the canvas').toBeLessThan(DESKTOP.width / 2 - 100);
    await expect.poll(async () => Math.abs((await settledCentre(page)).x - free)).toBeLessThanOrEqual(2);
    const open = await settledCentre(page);
    // The canvas still fills the page: screenshots keep their size, only the projection moved.
    expect([open.width, open.height]).toEqual([DESKTOP.width, DESKTOP.height]);
    const freeY = await freeCentreY(page);
    expect(freeY, 'the toolbar covers the top').toBeGreaterThan(DESKTOP.height / 2 + 10);
    expect(Math.abs(open.y - freeY), 'centred below the toolbar too').toBeLessThanOrEqual(2);

    await page.locator('#view').focus();
    await page.keyboard.press('h');
    await expect(page.locator('#panel')).toBeHidden();
    await expect.poll(async () => Math.abs((await settledCentre(page)).x - DESKTOP.width / 2)).toBeLessThanOrEqual(2);
    expect(Math.abs((await settledCentre(page)).y - DESKTOP.height / 2), 'no toolbar: the canvas centre').toBeLessThanOrEqual(2);
    await page.keyboard.press('h');
    await expect(page.locator('#panel')).toBeVisible();
    await expect.poll(async () => Math.abs((await settledCentre(page)).x - free)).toBeLessThanOrEqual(2);

    // Collapsing the panel to its title bar recentres too.
    await page.locator('#controls > button.lil-title').click();
    await expect(page.locator('#controls > button.lil-title')).toHaveAttribute('aria-expanded', 'false');
    await expect.poll(async () => Math.abs((await settledCentre(page)).x - DESKTOP.width / 2)).toBeLessThanOrEqual(2);
  });

  test('a screenshot at 2× frames the model like the screen', async ({ page }) => {
    await boot(page, 'model=sphere');
    const free = await freeCentreX(page);
    await expect.poll(async () => Math.abs((await settledCentre(page)).x - free)).toBeLessThanOrEqual(2);
    const png = await screenshotPng(page, 2);
    expect(png.width).toBe(DESKTOP.width * 2);
    expect(Math.abs(objectCentre(png).x - 2 * free)).toBeLessThanOrEqual(3);
  });

  test('an embed (embed=1) and controls=0 use the whole canvas', async ({ page }) => {
    for (const query of ['embed=1&model=sphere', 'controls=0&model=sphere']) {
      await boot(page, query);
      const c = await settledCentre(page);
      expect(Math.abs(c.x - DESKTOP.width / 2), query).toBeLessThanOrEqual(2);
    }
  });
});

test('on a phone the panel is a bottom sheet: open or not, the model is centred in the canvas', async ({ page }) => {
  await page.setViewportSize({ width: 375, height: 667 });
  await boot(page, 'model=sphere');
  await page.locator('#controls > button.lil-title').click();
  await expect(page.locator('#controls > button.lil-title')).toHaveAttribute('aria-expanded', 'true');
  const c = await settledCentre(page);
  expect(Math.abs(c.x - 375 / 2)).toBeLessThanOrEqual(2);
});

test('the toolbar names what is on screen: the water study says "Water grid", leaving it shows the model again', async ({ page }) => {
  await boot(page);
  const model = page.getByRole('combobox', { name: 'Model' });
  const shown = model.locator('option:checked');
  await expect(shown).toHaveText('Utah teapot');
  await page.evaluate(() => window.patina.preset('water-4-octaves'));
  await page.evaluate(() => window.patina.time(2)); // a still moment: no frames keep coming
  await expect(shown).toHaveText('Water grid');
  await expect(shown, 'shown, not a choice').toBeDisabled();
  const axe = await new AxeBuilder({ page }).include('#toolbar').analyze();
  expect(axe.violations.filter((v) => v.impact === 'serious' || v.impact === 'critical').map((v) => v.id)).toEqual([]);
  await page.evaluate(() => window.patina.set({ study: 'none' }));
  await expect(shown).toHaveText('Utah teapot');
  await expect(model.locator('option', { hasText: 'Water grid' })).toHaveCount(0);

  // Picking a model while the water shows leaves the study, so the model is what is seen.
  await page.evaluate(() => window.patina.preset('water-4-octaves'));
  await expect(shown).toHaveText('Water grid');
  await model.selectOption('vase');
  await expect.poll(() => page.evaluate(() => window.patina.info().model)).toContain('vase');
  expect(await page.evaluate(() => window.patina.get().study)).toBe('none');
  await expect(shown).toHaveText('Vase');
});

test('the lighting indicator says which lighting is in use; one switch flips between thesis and studio lighting', async ({ page }) => {
  await page.setViewportSize(DESKTOP);
  await boot(page, 'preset=fig18c'); // a thesis preset: the thesis' lighting
  const status = page.locator('#lighting-status');
  await expect(status).toHaveText('Thesis lighting: four point lights');
  await expect(status).toHaveAttribute('role', 'status');
  const button = page.locator('#lighting-switch');
  expect(environmentParam(PARAMS), 'the schema has the environment parameter').not.toBeNull();
  // One button flips thesis ↔ studio.
  await expect(button).toHaveText('Use studio lighting');
  await button.click();
  await expect.poll(() => page.evaluate((id) => (window.patina.get() as Record<string, unknown>)[id], ENVIRONMENT_ID)).toBe('studio');
  await expect(status).toHaveText('Studio lighting and the point lights');
  await expect(button).toHaveText('Use thesis lighting');
  await button.click();
  await expect.poll(() => page.evaluate((id) => (window.patina.get() as Record<string, unknown>)[id], ENVIRONMENT_ID)).toBe('none');
  await expect(status).toHaveText('Thesis lighting: four point lights');
});
