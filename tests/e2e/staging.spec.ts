// Staging: the model is framed in the part of the canvas the panel leaves free (a lens shift in
// the projection, not a smaller canvas), the toolbar's model label follows what is on screen, and
// the lighting indicator.
import { expect, test, type Page } from '@playwright/test';
import type { PNG } from 'pngjs';
import { boot, isObjectPixel, screenshotPng, waitIdle } from './util';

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
    expect(Math.abs(open.y - DESKTOP.height / 2)).toBeLessThanOrEqual(2);

    await page.locator('#view').focus();
    await page.keyboard.press('h');
    await expect(page.locator('#panel')).toBeHidden();
    await expect.poll(async () => Math.abs((await settledCentre(page)).x - DESKTOP.width / 2)).toBeLessThanOrEqual(2);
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
