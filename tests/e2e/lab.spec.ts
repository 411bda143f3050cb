// The noise lab: patina.lab()'s series against the CPU mirror (computed here, in Node, from the
// sample points the page reports), the panel's toggle and keyboard line controls, and axe.

import { expect, test, type Page } from '@playwright/test';
import { boot, collectErrors, openLearnMenu, waitIdle } from './util';
import { seriousViolationsIn } from './axe-util';
import { fbm, turbulence, type FractalOptions } from '../../src/math/noise';

type Series = {
  x: number[]; octaves: number[][]; fbm: number[]; turbulence: number[]; points: [number, number, number][];
  source: 'plane' | 'surface'; pixels: [number, number][]; footprints: number[]; bandLimited: number[]; weights: number[];
  footprintAt: 'pointer' | 'centre'; footprintPixel: [number, number] | null; breaks: number[]; note: string | null;
  gpu: { fbm: number[] } | null; line: Record<string, unknown>;
};

const lab = (page: Page): Promise<Series> => page.evaluate(() => window.patina.lab());

function expectSums(s: Series, atLeast = 100): void {
  expect(s.x.length).toBeGreaterThan(atLeast);
  for (let j = 0; j < s.x.length; j++) {
    const sum = s.octaves.reduce((a, row) => a + row[j], 0);
    const abs = s.octaves.reduce((a, row) => a + Math.abs(row[j]), 0);
    expect(Math.abs(s.fbm[j] - sum), `fbm at sample ${j}`).toBeLessThan(1e-12);
    expect(Math.abs(s.turbulence[j] - abs), `turbulence at sample ${j}`).toBeLessThan(1e-12);
  }
}

function expectMirror(s: Series, o: FractalOptions): void {
  for (let j = 0; j < s.x.length; j += 7) {
    const [x, y, z] = s.points[j];
    expect(s.fbm[j]).toBeCloseTo(fbm(x, y, z, o), 10);
    expect(s.turbulence[j]).toBeCloseTo(turbulence(x, y, z, o), 10);
  }
}

test('lab(): the octaves sum to the fBm and their absolute values to the turbulence, with the lab closed', async ({ page }) => {
  await boot(page);
  expect(await page.locator('#lab-panel').count()).toBe(0);
  const s = await lab(page);
  expect(s.octaves).toHaveLength(4);
  expectSums(s);
  expectMirror(s, { frequency: 4, amplitude: 0.5, persistence: 0.5, lacunarity: 2, octaves: 4 });
  // The default line runs through the model centre along x.
  expect(s.points[0][1]).toBe(0);
  expect(s.points[0][0]).toBeLessThan(s.points[s.points.length - 1][0]);
});

test('lab(): changing octaves and persistence changes the series as the CPU mirror does', async ({ page }) => {
  await boot(page);
  const before = await lab(page);
  await page.evaluate(() => window.patina.set({ octaves: 6, persistence: 0.7, lacunarity: 2.5, noiseSeed: 3 }));
  const after = await lab(page);
  expect(after.octaves).toHaveLength(6);
  expectSums(after);
  expectMirror(after, { frequency: 4, amplitude: 0.5, persistence: 0.7, lacunarity: 2.5, octaves: 6, seed: 3 });
  expect(after.fbm).not.toEqual(before.fbm);
  // Octave amplitudes a · P^i: the sixth octave's peak is bounded by 0.5 · 0.7^5 · (cnoise's range).
  const peak = Math.max(...after.octaves[5].map(Math.abs));
  expect(peak).toBeGreaterThan(0);
  expect(peak).toBeLessThanOrEqual(0.5 * 0.7 ** 5 * 1.1);
});

test('the toolbar button opens the lab, which plots and follows the parameters; the line turns from the keyboard and is drawn with the pointer', async ({ page }) => {
  const errors = collectErrors(page);
  await page.setViewportSize({ width: 900, height: 700 });
  await boot(page);
  const closedDefault = await lab(page);
  const button = page.locator('#lab-toggle');
  await expect(button).toHaveAttribute('aria-pressed', 'false');
  await openLearnMenu(page);
  await button.focus();
  await page.keyboard.press('Enter');
  const panel = page.locator('#lab-panel');
  await expect(panel).toBeVisible();
  await expect(button).toHaveAttribute('aria-pressed', 'true');
  await expect(page).toHaveURL(/[?&]lab=1/);
  await expect(panel.locator('.lab-octave')).toHaveCount(4);
  await page.evaluate(() => window.patina.set({ octaves: 7 }));
  await expect(panel.locator('.lab-octave')).toHaveCount(7);
  // Fig 3 shows the thesis verbatim and the variant's GLSL with live values.
  await expect(panel.locator('.lab-code').first()).toContainText('z += abs(octave);');
  await page.evaluate(() => window.patina.set({ frequency: 6.5 }));
  await expect(panel.locator('.lab-code').nth(1)).toContainText('np.frequency = u_frequency /* = 6.5 */;');

  // Opened on the default line, the lab samples the scanline through the canvas' middle.
  const start = await lab(page);
  expect(start.line).toMatchObject({ kind: 'scanline', scanline: Math.round((await page.locator('#view').boundingBox())!.height / 2) });
  await expect(panel.getByRole('radio', { name: 'The scanline under the pointer' })).toBeChecked();
  // The line: ←/→ on the focused map turn a line on the central plane, and lab() follows.
  await panel.locator('.lab-map').focus();
  for (let i = 0; i < 18; i++) await page.keyboard.press('ArrowLeft'); // 90°
  const turned = await lab(page);
  expect(Math.abs(turned.points[0][0] - turned.points[turned.points.length - 1][0])).toBeLessThan(1e-9);
  expect(turned.points[0][1]).toBeLessThan(turned.points[turned.points.length - 1][1]); // counter-clockwise: the start swings down
  expect(turned.fbm).not.toEqual(start.fbm);
  await expect(panel.getByRole('radio', { name: /central plane/ })).toBeChecked();
  await panel.getByRole('button', { name: 'Reset line' }).click();
  expect((await lab(page)).points).toEqual(closedDefault.points);

  // A line drawn with the pointer.
  const box = (await panel.locator('.lab-map').boundingBox())!;
  await page.mouse.move(box.x + box.width * 0.25, box.y + box.height * 0.25);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width * 0.75, box.y + box.height * 0.75, { steps: 4 });
  await page.mouse.up();
  const drawn = await lab(page);
  expect(drawn.points[0][0]).toBeCloseTo(-0.5, 1);
  expect(drawn.points[0][1]).toBeCloseTo(0.5, 1);
  expect(drawn.points[drawn.points.length - 1][1]).toBeCloseTo(-0.5, 1);
  expectSums(drawn);

  await panel.getByRole('button', { name: 'Close the noise lab' }).click();
  await expect(panel).toHaveCount(0);
  await expect(button).toHaveAttribute('aria-pressed', 'false');
  await expect(button).toBeFocused();
  await expect(page).not.toHaveURL(/[?&]lab=1/);
  expect(errors).toEqual([]);
});

test('?lab=1 opens the lab; axe finds no serious violation in it', async ({ page }) => {
  await page.setViewportSize({ width: 900, height: 700 });
  await boot(page, 'lab=1&preset=fig17d');
  await expect(page.locator('#lab-panel')).toBeVisible();
  await expect(page.locator('#lab-panel .lab-octave').first()).toBeVisible();
  // From far away band-limiting removes the fine octaves: their rows are greyed (and checked too).
  await page.evaluate(() => window.patina.camera({ distance: 40 }));
  await expect(page.locator('#lab-panel .lab-removed').first()).toBeVisible();
  await expect(page.locator('#lab-panel .lab-removed').first()).toContainText('band-limit weight');
  expect((await page.evaluate(() => window.patina.lab().weights)).at(-1)).toBe(0);
  await waitIdle(page);
  expect(await seriousViolationsIn(page, '#lab-panel', '#toolbar')).toEqual([]);
});

// ---- the line on the model: read back from the GPU at the pixels it crosses ---------------------

const BUMPED = 'model=sphere&controls=0&bumpOn=1&bumpThresholdOn=1&bumpThreshold=0.05&bandLimit=1&octaves=6';

test('the scanline under the pointer: its samples are the inspector’s noise positions at those pixels, the weights the pointer pixel’s', async ({ page }) => {
  await boot(page, BUMPED);
  await waitIdle(page);
  const s: Series = await page.evaluate(() => window.patina.setLabLine({ scanline: 120, x: 170 }));
  expect(s.source).toBe('surface');
  expect(s.note).toBeNull();
  expect(s.line).toEqual({ kind: 'scanline', scanline: 120, x: 170 });
  expectSums(s, 60);
  // Every sample is a pixel of row 120 on the sphere; its noise position and footprint are what the inspector reads there.
  for (const j of [0, Math.floor(s.x.length / 3), s.x.length - 1]) {
    const [x, y] = s.pixels[j];
    expect(y).toBe(120.5);
    const r = await page.evaluate(([x, y]) => window.patina.inspect(x, y), [x, y]);
    expect(r.covered).toBe(true);
    r.position!.forEach((v, k) => expect(s.points[j][k]).toBeCloseTo(v, 5));
    expect(s.footprints[j]).toBeCloseTo(r.footprint!, 6);
  }
  // The band-limit weights are those of the pointer's pixel (170, 120).
  expect(s.footprintAt).toBe('pointer');
  expect(s.footprintPixel).toEqual([170.5, 120.5]);
  const atPointer = await page.evaluate(() => window.patina.inspect(170, 120));
  s.weights.forEach((w, i) => expect(w).toBeCloseTo(atPointer.noise!.octaves[i].weight, 5));
  // The GPU's band-limited fBm at each pixel equals the CPU's, sample for sample.
  expect(s.gpu!.fbm).toHaveLength(s.x.length);
  s.gpu!.fbm.forEach((g, j) => expect(Math.abs(g - s.bandLimited[j]), `sample ${j}`).toBeLessThan(1e-4));
  // The row leaves the sphere on both sides: the samples cover only the sphere's pixels.
  expect(s.pixels[0][0]).toBeGreaterThan(20);
  expect(s.pixels[s.pixels.length - 1][0]).toBeLessThan(300);
});

test('a line drawn on the model samples its pixels, and the drag draws instead of orbiting; Esc cancels drawing', async ({ page }) => {
  const errors = collectErrors(page);
  await page.setViewportSize({ width: 1280, height: 720 }); // wide enough for the model to be framed beside the lab
  await boot(page, 'lab=1&preset=fig18d');
  await waitIdle(page);
  const panel = page.locator('#lab-panel');
  const view = (await page.locator('#view').boundingBox())!;
  const camera = await page.evaluate(() => window.patina.camera());

  await panel.getByRole('button', { name: 'Draw on the model' }).click();
  await expect(panel.getByRole('button', { name: /Esc cancels/ })).toHaveAttribute('aria-pressed', 'true');
  await page.keyboard.press('Escape');
  await expect(panel.getByRole('button', { name: 'Draw on the model' })).toHaveAttribute('aria-pressed', 'false');

  await panel.getByRole('radio', { name: 'A line drawn on the model' }).check();
  const sphere = await page.evaluate(() => {
    const xs: number[] = [];
    const ys: number[] = [];
    for (let v = 0; v < 20000; v += 13) {
      const at = window.patina.locateVertex(0, v);
      if (at) (xs.push(at.x), ys.push(at.y));
    }
    return { x: Math.round((Math.min(...xs) + Math.max(...xs)) / 2), y: Math.round((Math.min(...ys) + Math.max(...ys)) / 2) };
  });
  const from: [number, number] = [sphere.x - 60, sphere.y - 50];
  const to: [number, number] = [sphere.x + 50, sphere.y + 40];
  await page.mouse.move(view.x + from[0], view.y + from[1]);
  await page.mouse.down();
  await page.mouse.move(view.x + to[0], view.y + to[1], { steps: 6 });
  await page.mouse.up();
  const s: Series = await page.evaluate(() => window.patina.lab());
  expect(s.line).toEqual({ kind: 'screen', from, to });
  expect(s.source).toBe('surface');
  expectSums(s, 60);
  // The samples run from `from` to `to`, in order, on the segment.
  const [px0, py0] = s.pixels[0];
  const [px1, py1] = s.pixels[s.pixels.length - 1];
  expect(Math.hypot(px0 - from[0], py0 - from[1])).toBeLessThan(3);
  expect(Math.hypot(px1 - to[0], py1 - to[1])).toBeLessThan(3);
  expect(s.footprintAt).toBe('pointer');
  // The drag drew: the camera did not move, and no pixel was inspected.
  expect(await page.evaluate(() => window.patina.camera())).toEqual(camera);
  await expect(panel.getByRole('radio', { name: 'A line drawn on the model' })).toBeChecked();
  await expect(page.locator('.lab-overlay line')).toHaveAttribute('x2', String(to[0]));
  expect(errors).toEqual([]);
});

test('the scanline follows the pointer over the canvas, and the Row slider moves it by keyboard', async ({ page }) => {
  await page.setViewportSize({ width: 900, height: 700 });
  await boot(page, 'lab=1&preset=fig18d');
  await waitIdle(page);
  const view = (await page.locator('#view').boundingBox())!;
  await page.mouse.move(view.x + 520, view.y + 300);
  await expect.poll(() => page.evaluate(() => window.patina.lab().line)).toEqual({ kind: 'scanline', scanline: 300, x: 520 });
  const row = page.getByRole('slider', { name: 'Row' });
  await row.focus();
  const before = (await page.evaluate(() => window.patina.lab().line)).scanline as number;
  await page.keyboard.press('ArrowDown');
  const after = (await page.evaluate(() => window.patina.lab().line)).scanline as number;
  expect(after).toBeLessThan(before);
});

test('with no layer reading the noise, a line on the model says why and the plane line stands in', async ({ page }) => {
  await boot(page, 'model=sphere&controls=0');
  const s: Series = await page.evaluate(() => window.patina.setLabLine({ scanline: 120, x: 160 }));
  expect(s.source).toBe('plane');
  expect(s.note).toMatch(/No layer reads the noise/);
  expect(s.line).toEqual({ kind: 'scanline', scanline: 120, x: 160 });
  expectSums(s);
  await page.evaluate(() => window.patina.set({ dirtOn: true }));
  expect((await lab(page)).source).toBe('surface');
  expect((await page.evaluate(() => window.patina.setLabLine({ scanline: 2 }))).note).toMatch(/does not cross the model/);
});

test('the lab frames the model beside itself while it is open', async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 720 });
  await boot(page, 'preset=fig18d');
  await waitIdle(page);
  const x = () => page.evaluate(() => window.patina.locateVertex(0, 0)!.x);
  const closed = await x();
  await openLearnMenu(page);
  await page.locator('#lab-toggle').click();
  await expect(page.locator('#lab-panel')).toBeVisible();
  await expect.poll(x).toBeGreaterThan(closed + 100);
  await page.getByRole('button', { name: 'Close the noise lab' }).click();
  await expect.poll(x).toBeCloseTo(closed, 0);
});
