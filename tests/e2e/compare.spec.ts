// The split view (src/compare/split-view.ts, ?compare=, patina.compare): each half equals the full
// render of its side with the same camera; the divider is a slider the keyboard and the mouse move;
// bad specs are refused with the reason; the heat map shows |A − B|; axe finds nothing serious.
import { expect, test, type Page } from '@playwright/test';
import AxeBuilder from '@axe-core/playwright';
import { PNG } from 'pngjs';
import { expectRefused } from './spec-errors';
import { seriousViolationsIn } from './axe-util';
import { boot, collectErrors, objectDiff, openLearnMenu, screenshotPng, waitIdle, GOLDEN_TOLERANCE } from './util';

/** Columns [x0, x1) of an image. */
function columns(png: PNG, x0: number, x1: number): PNG {
  const out = new PNG({ width: x1 - x0, height: png.height });
  PNG.bitblt(png, out, x0, 0, x1 - x0, png.height, 0, 0);
  return out;
}

/** Pixels near the divider are left out: the canvas' multisampling blends the two sides there. */
const SEAM = 2;

interface Sides {
  split: PNG;
  a: PNG;
  b: PNG;
  /** The divider's column in the images. */
  x: number;
}

/**
 * Renders the split view of `spec`, then side A alone and side B alone (B's parameters set in the
 * store, the camera put back where it was), all three with the page's own screenshot path.
 */
async function renderSides(page: Page, spec: string, setB: (page: Page) => Promise<void>): Promise<Sides> {
  const state = await page.evaluate((s) => window.patina.compare(s), spec);
  expect(state).toMatchObject({ divider: 0.5 });
  await waitIdle(page);
  const split = await screenshotPng(page);
  const camera = await page.evaluate(() => window.patina.camera());
  await page.evaluate(() => window.patina.compare(null));
  await waitIdle(page);
  const a = await screenshotPng(page);
  await setB(page);
  await page.evaluate((c) => window.patina.camera(c), camera);
  await waitIdle(page);
  const b = await screenshotPng(page);
  return { split, a, b, x: Math.round(split.width * state!.divider) };
}

function expectHalvesMatch({ split, a, b, x }: Sides): { aVsB: number } {
  const w = split.width;
  const left = objectDiff(columns(split, 0, x - SEAM), columns(a, 0, x - SEAM));
  const right = objectDiff(columns(split, x + SEAM, w), columns(b, x + SEAM, w));
  expect(left.objectPixels, 'the model is on the left half').toBeGreaterThan(200);
  expect(right.objectPixels, 'the model is on the right half').toBeGreaterThan(200);
  expect(left.fraction, 'left half = the full render of A').toBeLessThanOrEqual(GOLDEN_TOLERANCE);
  expect(right.fraction, 'right half = the full render of B').toBeLessThanOrEqual(GOLDEN_TOLERANCE);
  // The two settings do look different on the right (so the comparison above could fail).
  return { aVsB: objectDiff(columns(split, x + SEAM, w), columns(a, x + SEAM, w)).fraction };
}

test('compare=shading:phong: A (PBR) left of the divider, B (Phong) right, each half its own full render', async ({ page }) => {
  const errors = collectErrors(page);
  await boot(page, 'controls=0');
  const sides = await renderSides(page, 'shading:phong', (p) => p.evaluate(() => void window.patina.set({ shading: 'phong' })));
  expect(expectHalvesMatch(sides).aVsB).toBeGreaterThan(0.05);
  expect(errors).toEqual([]);
});

test('Figures 11–12: a preset against another (fig12-pbr | fig12-phong), same camera', async ({ page }) => {
  await boot(page, 'controls=0&preset=fig12-pbr');
  await page.evaluate(() => window.patina.camera({ yaw: 20 }));
  const sides = await renderSides(page, 'fig12-phong', (p) => p.evaluate(() => window.patina.preset('fig12-phong')));
  expect(expectHalvesMatch(sides).aVsB).toBeGreaterThan(0.05);
  const labels = await page.evaluate(async () => {
    await window.patina.compare('fig12-phong');
    return [...document.querySelectorAll('.split-label')].map((e) => e.textContent);
  });
  expect(labels).toEqual(['A · current settings', 'B · Robot, Phong']);
});

test('thesis | analytic bump (bumpMethod), band-limit on | off (bandLimit): halves equal their sides', async ({ page }) => {
  await boot(page, 'controls=0&preset=fig18c');
  const bump = await renderSides(page, 'bumpMethod:analytic', (p) => p.evaluate(() => void window.patina.set({ bumpMethod: 'analytic' })));
  expect(expectHalvesMatch(bump).aVsB).toBeGreaterThan(0);
  await page.evaluate(() => window.patina.set({ bumpMethod: 'thesis' }));
  const band = await renderSides(page, 'bandLimit:0', (p) => p.evaluate(() => void window.patina.set({ bandLimit: false })));
  expectHalvesMatch(band);
});

test('the divider: a slider the arrow keys, Home/End and a drag move; the picture follows', async ({ page }) => {
  await boot(page, 'controls=0&compare=shading:phong');
  const divider = page.locator('.split-divider');
  await expect(divider).toHaveAttribute('role', 'slider');
  await expect(divider).toHaveAttribute('aria-valuenow', '50');
  const yaw = await page.evaluate(() => window.patina.camera().yaw);
  await divider.focus();
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowRight');
  await expect(divider).toHaveAttribute('aria-valuenow', '52');
  await page.keyboard.press('Shift+ArrowLeft');
  await expect(divider).toHaveAttribute('aria-valuenow', '42');
  // The camera's own arrow keys did not turn the view.
  expect(await page.evaluate(() => window.patina.camera().yaw)).toBe(yaw);
  await divider.focus();
  // Home: B everywhere, so the canvas is the full Phong render.
  await page.keyboard.press('Home');
  await expect(divider).toHaveAttribute('aria-valuenow', '0');
  await waitIdle(page);
  const allB = await screenshotPng(page);
  await page.keyboard.press('End');
  await expect(divider).toHaveAttribute('aria-valuenow', '100');
  await waitIdle(page);
  const allA = await screenshotPng(page);
  expect(objectDiff(allA, allB).fraction).toBeGreaterThan(0.05);
  await page.evaluate(() => window.patina.compare(null));
  await waitIdle(page);
  expect(objectDiff(allA, await screenshotPng(page)).fraction).toBeLessThanOrEqual(GOLDEN_TOLERANCE);
  await page.evaluate(() => window.patina.set({ shading: 'phong' }));
  await waitIdle(page);
  expect(objectDiff(allB, await screenshotPng(page)).fraction).toBeLessThanOrEqual(GOLDEN_TOLERANCE);

  // A drag from the middle to a quarter of the width.
  await page.evaluate(() => window.patina.set({ shading: 'pbr' }));
  await page.evaluate(() => window.patina.compare('shading:phong'));
  await expect(divider).toHaveAttribute('aria-valuenow', '50'); // a new split view starts in the middle
  const box = (await page.locator('#view').boundingBox())!;
  const grip = (await divider.boundingBox())!;
  await page.mouse.move(grip.x + grip.width / 2, grip.y + grip.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width * 0.6, box.y + box.height / 2, { steps: 3 });
  await page.mouse.move(box.x + box.width * 0.25, box.y + box.height / 2, { steps: 3 });
  await page.mouse.up();
  await expect(divider).toHaveAttribute('aria-valuenow', '25');
});

test('compare= in the link opens the split view; closing drops it from the address; bad specs say why', async ({ page }) => {
  await boot(page, 'controls=0&compare=bandLimit:0');
  await expect(page.locator('.split-label-b')).toHaveText('B · bandLimit = 0');
  expect(new URL(page.url()).searchParams.get('compare')).toBe('bandLimit:0');
  await page.evaluate(() => window.patina.compare(null));
  await expect(page.locator('.split-view')).toHaveCount(0);
  expect(new URL(page.url()).searchParams.has('compare')).toBe(false);

  await expectRefused(page, 'compare', [
    ['nope:1', 'unknown parameter "nope"'],
    ['roughness:3', 'roughness=3 is out of range (0.02 to 1)'],
    ['shading:toon', 'shading must be one of pbr, phong'],
    ['no-such-preset', 'unknown preset "no-such-preset"'],
  ]);
  await expect(page.locator('.split-view')).toHaveCount(0);
});

test('the |A − B| heat map: dark where the sides agree, bright on the model where they differ', async ({ page }) => {
  await boot(page, 'controls=0&compare=shading:phong');
  const toggle = page.getByRole('button', { name: '|A − B|' });
  await expect(toggle).toHaveAttribute('aria-pressed', 'false');
  await toggle.press('Enter');
  await expect(toggle).toHaveAttribute('aria-pressed', 'true');
  const heat = await page.locator('.split-heat').evaluate((c: HTMLCanvasElement) => {
    const d = c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data;
    let bright = 0;
    for (let i = 0; i < d.length; i += 4) if (d[i] > 60) bright++;
    return { corner: [d[0], d[1], d[2]], bright: bright / (c.width * c.height), width: c.width };
  });
  expect(heat.width).toBe(320);
  expect(heat.corner).toEqual([0, 0, 0]); // the background is the same on both sides
  expect(heat.bright).toBeGreaterThan(0.02);
  // The same setting on both sides: nothing to show.
  await page.evaluate(() => window.patina.set({ shading: 'phong' }));
  await waitIdle(page);
  await expect.poll(() => page.locator('.split-heat').evaluate((c: HTMLCanvasElement) => {
    const d = c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data;
    let max = 0;
    for (let i = 0; i < d.length; i += 4) max = Math.max(max, d[i]);
    return max;
  })).toBe(0);
});

test('axe: the split view controls in the full app', async ({ page }) => {
  await page.setViewportSize({ width: 1024, height: 768 });
  await boot(page, 'compare=fig12-phong');
  await expect(page.locator('.split-divider')).toBeVisible();
  const results = await new AxeBuilder({ page }).include('.split-view').analyze();
  expect(results.violations.filter((v) => v.impact === 'serious' || v.impact === 'critical').map((v) => v.id)).toEqual([]);
});

test('the toolbar Compare chooser: keyboard, one parameter changed, a preset, a sweep with a refused spec, end, Escape; axe', async ({ page }) => {
  const errors = collectErrors(page);
  await page.setViewportSize({ width: 1024, height: 768 });
  await boot(page, 'model=sphere');
  const button = page.locator('#compare-open');
  await expect(button).toHaveAttribute('aria-expanded', 'false');
  await openLearnMenu(page);
  await button.focus();
  await page.keyboard.press('Enter');
  const chooser = page.getByRole('dialog', { name: 'Compare' });
  await expect(chooser).toBeVisible();
  await expect(button).toHaveAttribute('aria-expanded', 'true');
  await expect(chooser.getByLabel('Preset')).toBeFocused();
  expect(await seriousViolationsIn(page, '#compare-chooser', '#toolbar')).toEqual([]);

  // One parameter changed, from the keyboard: the split view opens and the chooser gets out of the way.
  const phong = chooser.getByRole('button', { name: 'shading: phong' });
  await phong.focus();
  await page.keyboard.press('Enter');
  await expect(page.locator('.split-label-b')).toHaveText('B · shading = phong');
  await expect(chooser).toHaveCount(0);
  expect(new URL(page.url()).searchParams.get('compare')).toBe('shading:phong');

  // A preset on side B.
  await openLearnMenu(page);
  await button.click();
  await chooser.getByLabel('Preset').selectOption('fig12-phong');
  await chooser.getByRole('button', { name: 'Compare with preset' }).click();
  await expect(page.locator('.split-label-b')).toContainText('B · ');
  expect(new URL(page.url()).searchParams.get('compare')).toBe('fig12-phong');

  // A refused sweep spec stays in the chooser with its reason; an example then draws a sheet.
  await openLearnMenu(page);
  await button.click();
  const values = chooser.getByLabel('Values');
  await values.fill('nope:1,2');
  await values.press('Enter');
  await expect(chooser.getByRole('status')).toHaveText(/Cannot sweep: unknown parameter "nope"/);
  await chooser.getByRole('button', { name: 'bumpThreshold:0.3,0.2,0.1,0.05' }).click();
  await expect(values).toHaveValue('bumpThreshold:0.3,0.2,0.1,0.05');
  await chooser.getByRole('button', { name: 'Sweep' }).click();
  await expect(page.locator('.sweep-tile')).toHaveCount(4);
  expect(new URL(page.url()).searchParams.get('sweep')).toBe('bumpThreshold:0.3,0.2,0.1,0.05');
  await expect(page.locator('.split-view')).toHaveCount(0);

  // End the comparison from the chooser; Escape closes it and gives the focus back.
  await openLearnMenu(page);
  await button.click();
  await chooser.getByRole('button', { name: 'End the comparison' }).click();
  await expect(page.locator('.sweep-tile')).toHaveCount(0);
  expect(new URL(page.url()).searchParams.has('sweep')).toBe(false);
  await openLearnMenu(page);
  await button.click();
  await expect(chooser.getByRole('button', { name: 'End the comparison' })).toBeHidden();
  await page.keyboard.press('Escape');
  await expect(chooser).toHaveCount(0);
  await expect(button).toBeFocused();
  await expect(button).toHaveAttribute('aria-expanded', 'false');
  await waitIdle(page);
  expect(errors).toEqual([]);
});
