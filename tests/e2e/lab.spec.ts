// The noise lab: patina.lab()'s series against the CPU mirror (computed here, in Node, from the
// sample points the page reports), the panel's toggle and keyboard line controls, and axe.

import { expect, test, type Page } from '@playwright/test';
import { boot, collectErrors, waitIdle } from './util';
import { seriousViolationsIn } from './axe-util';
import { fbm, turbulence, type FractalOptions } from '../../src/math/noise';

type Series = { x: number[]; octaves: number[][]; fbm: number[]; turbulence: number[]; points: [number, number, number][] };

const lab = (page: Page): Promise<Series> => page.evaluate(() => window.patina.lab());

function expectSums(s: Series): void {
  expect(s.x.length).toBeGreaterThan(100);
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
  const button = page.locator('#lab-toggle');
  await expect(button).toHaveAttribute('aria-pressed', 'false');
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

  // The line: ←/→ on the focused map turn it, and lab() follows.
  const start = await lab(page);
  await panel.locator('.lab-map').focus();
  for (let i = 0; i < 18; i++) await page.keyboard.press('ArrowLeft'); // 90°
  const turned = await lab(page);
  expect(Math.abs(turned.points[0][0] - turned.points[turned.points.length - 1][0])).toBeLessThan(1e-9);
  expect(turned.points[0][1]).toBeLessThan(turned.points[turned.points.length - 1][1]); // counter-clockwise: the start swings down
  expect(turned.fbm).not.toEqual(start.fbm);
  await panel.getByRole('button', { name: 'Reset line' }).click();
  expect((await lab(page)).points).toEqual(start.points);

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
