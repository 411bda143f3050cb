// Sweep sheets (src/compare/sweep-sheet.ts, ?sweep=, patina.sweep): each tile equals the single
// render of its values; the grid follows the spec; the sheet draws progressively and then nothing
// more; each tile is a link with its values; the sheet saves as one PNG; bad specs say why; axe.
import { expect, test, type Page } from '@playwright/test';
import AxeBuilder from '@axe-core/playwright';
import { PNG } from 'pngjs';
import { readFileSync } from 'node:fs';
import { expectRefused } from './spec-errors';
import { boot, collectErrors, objectDiff, screenshotPng, waitIdle, GOLDEN_TOLERANCE } from './util';

/** The pixels of tile `i`'s canvas. */
async function tilePng(page: Page, i: number): Promise<PNG> {
  const url = await page.locator('.sweep-tile canvas').nth(i).evaluate((c: HTMLCanvasElement) => c.toDataURL('image/png'));
  return PNG.sync.read(Buffer.from(url.split(',')[1], 'base64'));
}

test('two axes: a labelled grid whose tiles equal the single renders of their values', async ({ page }) => {
  const errors = collectErrors(page);
  await boot(page, 'controls=0&materialOverride=1');
  const result = await page.evaluate(() => window.patina.sweep('metallic:0,1;roughness:0.2,0.8'));
  expect(result!.tiles.map((t) => t.values)).toEqual([
    { metallic: 0, roughness: 0.2 },
    { metallic: 1, roughness: 0.2 },
    { metallic: 0, roughness: 0.8 },
    { metallic: 1, roughness: 0.8 },
  ]);
  const [t0, t1, t2] = result!.tiles;
  // The first axis runs across, the second down; tiles keep the canvas' shape.
  expect(t1.x).toBeGreaterThan(t0.x + t0.width - 1);
  expect(t1.y).toBe(t0.y);
  expect(t2.x).toBe(t0.x);
  expect(t2.y).toBeGreaterThan(t0.y + t0.height - 1);
  expect(Math.abs(t0.width / t0.height - 320 / 240)).toBeLessThan(0.02);
  // The tile's rectangle on the page is where its picture is.
  const box = await page.locator('.sweep-tile canvas').nth(3).boundingBox();
  const view = (await page.locator('#view').boundingBox())!;
  expect(box!.x - view.x).toBeCloseTo(result!.tiles[3].x, 5);
  expect(box!.y - view.y).toBeCloseTo(result!.tiles[3].y, 5);
  await expect(page.locator('.sweep-tile span')).toHaveText(['0 · 0.2', '1 · 0.2', '0 · 0.8', '1 · 0.8']);
  await expect(page.locator('.sweep-title')).toHaveText('Sweep: metallic (across) × roughness (down)');

  const tiles = await Promise.all([0, 3].map((i) => tilePng(page, i)));
  const scale = t0.width / 320;
  await page.evaluate(() => window.patina.sweep(null));
  await expect(page.locator('.sweep-sheet')).toHaveCount(0);
  for (const [k, i] of [0, 3].entries()) {
    await page.evaluate((v) => void window.patina.set(v), result!.tiles[i].values);
    await waitIdle(page);
    const single = await screenshotPng(page, scale);
    const d = objectDiff(tiles[k], single);
    expect(d.objectPixels, `tile ${i} shows the model`).toBeGreaterThan(100);
    expect(d.fraction, `tile ${i} = the single render of ${JSON.stringify(result!.tiles[i].values)}`).toBeLessThanOrEqual(GOLDEN_TOLERANCE);
  }
  // And the two tiles are not the same picture (so the comparison above could fail).
  expect(objectDiff(tiles[0], tiles[1]).fraction).toBeGreaterThan(0.05);
  expect(errors).toEqual([]);
});

test('one axis (Figure 18 thresholds): its values in reading order; progress reaches the end, then nothing more is drawn', async ({ page }) => {
  await boot(page, 'controls=0&preset=fig18b');
  const result = await page.evaluate(() => window.patina.sweep('bumpThreshold:0.3,0.2,0.1,0.05'));
  expect(result!.tiles.map((t) => t.values.bumpThreshold)).toEqual([0.3, 0.2, 0.1, 0.05]);
  const progress = page.getByRole('progressbar', { name: 'Tiles drawn' });
  await expect(progress).toHaveAttribute('aria-valuenow', '100');
  await expect(progress).toHaveAttribute('aria-valuetext', '4 of 4 tiles drawn');
  // A 320×240 view fits four tiles best as 2 × 2.
  const [a, b, c] = result!.tiles;
  expect([b.y === a.y, c.x === a.x]).toEqual([true, true]);
  // A lower threshold bumps fewer pixels: the tiles differ.
  const first = await tilePng(page, 0);
  const last = await tilePng(page, 3);
  expect(objectDiff(first, last).fraction).toBeGreaterThan(0.01);
  // Done means done: no more frames, on the canvas or in the tiles.
  const before = await page.evaluate(() => window.patina.info().framesDrawn);
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(() => requestAnimationFrame(r)))));
  expect(await page.evaluate(() => window.patina.info().framesDrawn)).toBe(before);
  expect(await page.evaluate(() => window.patina.info().pending)).toBe(false);
  expect(objectDiff(await tilePng(page, 3), last).differing).toBe(0);

  // A parameter change draws the sheet again with it.
  await page.evaluate(() => window.patina.set({ bumpStrength: 0 }));
  await expect(progress).toHaveAttribute('aria-valuenow', '100');
  const flat = await page.evaluate(() => window.patina.sweep('bumpThreshold:0.3,0.2,0.1,0.05'));
  expect(flat!.tiles).toHaveLength(4);
  expect(objectDiff(await tilePng(page, 0), await tilePng(page, 3)).fraction).toBeLessThan(0.005);
});

test('each tile is a link to the app with its values; sweep= in the link opens the sheet; it saves as one PNG', async ({ page }) => {
  await boot(page, 'controls=0&sweep=metallic:0,1;roughness:0.3,0.7&materialOverride=1&albedo=336699');
  await expect(page.locator('.sweep-tile')).toHaveCount(4);
  await expect(page.getByRole('progressbar', { name: 'Tiles drawn' })).toHaveAttribute('aria-valuenow', '100');
  const href = await page.locator('.sweep-tile').nth(2).getAttribute('href');
  const link = new URL(href!);
  expect(link.searchParams.get('metallic')).toBe('0');
  expect(link.searchParams.get('roughness')).toBe('0.7');
  expect(link.searchParams.get('albedo')).toBe('336699'); // the current settings come along
  expect(link.searchParams.has('sweep')).toBe(false);
  await expect(page.locator('.sweep-tile').nth(2)).toHaveAttribute('target', '_blank');
  // metallic 1 is the default: the link leaves it out, and the page it opens has it.
  expect(new URL((await page.locator('.sweep-tile').nth(1).getAttribute('href'))!).searchParams.has('metallic')).toBe(false);

  const [download] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: 'Save PNG' }).click()]);
  expect(download.suggestedFilename()).toBe('patina-sweep-teapot.png');
  const sheet = PNG.sync.read(readFileSync((await download.path())!));
  const tile = await tilePng(page, 0);
  expect(sheet.width).toBeGreaterThan(2 * tile.width);
  expect(sheet.height).toBeGreaterThan(2 * tile.height);
  // The first tile is in the sheet, below the title, as drawn.
  const crop = new PNG({ width: tile.width, height: tile.height });
  PNG.bitblt(sheet, crop, 4, 28, tile.width, tile.height, 0, 0);
  expect(objectDiff(crop, tile).differing).toBe(0);

  await page.getByRole('button', { name: 'Close sweep' }).click();
  await expect(page.locator('.sweep-sheet')).toHaveCount(0);
  expect(new URL(page.url()).searchParams.has('sweep')).toBe(false);
});

test('bad specs are refused with the reason, in the page too', async ({ page }) => {
  await boot(page, 'controls=0');
  await expectRefused(page, 'sweep', [
    ['nope:1,2', 'unknown parameter "nope"'],
    ['metallic:0,1.5', 'metallic=1.5 is out of range (0 to 1)'],
    ['octaves:1,2.5', 'octaves=2.5 is out of range'],
    ['roughness', 'needs its values after a colon'],
    ['a:1;b:2;c:3', 'one or two axes, not 3'],
  ]);
  await expect(page.locator('.sweep-sheet')).toHaveCount(0);
});

test('axe: the sweep sheet in the full app', async ({ page }) => {
  await page.setViewportSize({ width: 1024, height: 768 });
  await boot(page);
  await page.evaluate(() => window.patina.sweep('metallic:0,0.5,1'));
  const results = await new AxeBuilder({ page }).include('.sweep-sheet').analyze();
  expect(results.violations.filter((v) => v.impact === 'serious' || v.impact === 'critical').map((v) => v.id)).toEqual([]);
  // Tiles are reachable with Tab and named by their values.
  await expect(page.getByRole('link', { name: 'metallic 0.5: open on its own' })).toBeVisible();
});

test('a swept parameter whose switch is off: the sheet warns, naming the switch, and sweep() returns the warning', async ({ page }) => {
  await page.setViewportSize({ width: 1024, height: 768 });
  await boot(page, 'preset=fig18a'); // Figure 18a: "no threshold" (bumpThresholdOn off)
  expect(await page.evaluate(() => window.patina.get().bumpThresholdOn)).toBe(false);
  const inert = await page.evaluate(() => window.patina.sweep('bumpThreshold:0.3,0.2,0.1,0.05'));
  expect(inert!.warnings).toHaveLength(1);
  expect(inert!.warnings[0]).toContain('bumpThreshold changes nothing here: bumpThresholdOn (Bump › Clamp with threshold) is off');
  const shown = page.locator('.sweep-sheet').getByRole('status');
  await expect(shown).toBeVisible();
  await expect(shown).toContainText('bumpThresholdOn');
  // The warning tells the truth: the tiles are the same picture.
  expect(objectDiff(await tilePng(page, 0), await tilePng(page, 3)).differing).toBe(0);
  const results = await new AxeBuilder({ page }).include('.sweep-sheet').analyze();
  expect(results.violations.filter((v) => v.impact === 'serious' || v.impact === 'critical').map((v) => v.id)).toEqual([]);

  // Switched on, the sheet draws again without the warning.
  await page.evaluate(() => window.patina.set({ bumpThresholdOn: true }));
  const live = await page.evaluate(() => window.patina.sweep('bumpThreshold:0.3,0.2,0.1,0.05'));
  expect(live!.warnings).toEqual([]);
  await expect(page.locator('.sweep-warnings')).toBeHidden();
});

test('a sweep of the lighting views (a lazy shader chunk) waits for it: each tile is its view', async ({ page }) => {
  const errors = collectErrors(page);
  await boot(page, 'controls=0&model=sphere&bumpOn=1');
  const result = await page.evaluate(() => window.patina.sweep('debugView:brdf-d,specular,final'));
  expect(result!.tiles).toHaveLength(3);
  const [d, specular, final] = [await tilePng(page, 0), await tilePng(page, 1), await tilePng(page, 2)];
  expect(objectDiff(d, final).fraction).toBeGreaterThan(0.2);
  expect(objectDiff(specular, d).fraction).toBeGreaterThan(0.2);
  expect(await page.evaluate(() => window.patina.info().lastError)).toBeNull();
  expect(errors).toEqual([]);
});
