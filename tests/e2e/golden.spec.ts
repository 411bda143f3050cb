// Golden pictures: one test per preset (so a failure names it), the default scene, and the
// thesis' Phong-vs-PBR pair; then a test that the tolerance really tells neighbouring presets
// apart. Every comparison is util.ts's objectDiff / withinGoldenTolerance (object pixels only).
//   npx playwright test -g golden                      runs these tests and nothing else
//   npx playwright test -g golden --update-snapshots   rewrites the goldens that fail
// Every test in this file has "golden" in its title (-g also matches the file name), and no
// test elsewhere does.

import { expect, test, type Page } from '@playwright/test';
import type { PNG } from 'pngjs';
import { PRESET_BY_ID, PRESETS } from '../../src/params/presets';
import { boot, bootAsIs, coverage, diffFraction, expectGolden, objectDiff, readGolden, screenshotPng, withinGoldenTolerance } from './util';

/** Presets that differ by one step of one parameter: each must fail the other's golden. */
const NEIGHBOURS: readonly (readonly [string, string])[] = [
  ['fig18a', 'fig18b'],
  ['fig17d', 'fig17e'],
  ['fig19d', 'fig19e'],
  ['water-5-octaves', 'water-6-octaves'],
];

/**
 * Applies a preset and renders it at t = 2 s (animated studies: a fixed moment; the rest ignore t).
 * A preset that names no model keeps the one on screen, so those start from a freshly booted app.
 */
async function renderPreset(page: Page, id: string): Promise<PNG> {
  if (!PRESET_BY_ID.get(id)?.model) await boot(page);
  await page.evaluate((p) => window.patina.preset(p), id);
  await page.evaluate(() => window.patina.time(2));
  return screenshotPng(page);
}

// One page for the whole file: booting per preset would double the run time. Tests run in order
// in one worker; after a failure Playwright starts a new worker, and beforeAll boots again.
let page: Page;
test.beforeAll(async ({ browser }) => {
  page = await browser.newPage();
  await boot(page);
});
test.afterAll(async () => {
  await page?.close();
});

test('golden: default scene', async () => {
  await bootAsIs(page); // the product's own default look: studio backdrop, floor, PBR Neutral
  await expectGolden(await screenshotPng(page), 'default-scene');
});

test('golden: Phong vs PBR (thesis Figures 11–12), and they differ', async () => {
  await boot(page, 'model=robot&environment=none&toneMapping=reinhard'); // the thesis' lighting, as in its figures
  await page.evaluate(() => window.patina.set({ materialOverride: true, shading: 'pbr' }));
  const pbr = await screenshotPng(page);
  await page.evaluate(() => window.patina.set({ shading: 'phong' }));
  const phong = await screenshotPng(page);
  await expectGolden(pbr, 'robot-pbr');
  await expectGolden(phong, 'robot-phong');
  expect(diffFraction(pbr, phong)).toBeGreaterThan(0.05);
});

test('golden: there is a preset test for every preset', () => {
  expect(PRESETS.length).toBeGreaterThan(30);
  expect(new Set(PRESETS.map((p) => p.id)).size).toBe(PRESETS.length);
});

for (const { id } of PRESETS) {
  test(`golden: preset ${id}`, async () => {
    const png = await renderPreset(page, id);
    expect(coverage(png), `${id} draws something`).toBeGreaterThan(0.02);
    await expectGolden(png, `preset-${id}`);
  });
}

// Last, so that with --update-snapshots it reads the goldens just written.
test("golden: neighbouring presets fail each other's goldens, and pass their own", async () => {
  const lines: string[] = [];
  for (const pair of NEIGHBOURS) {
    for (const [a, b] of [pair, [pair[1], pair[0]]]) {
      const png = await renderPreset(page, a);
      const own = objectDiff(png, readGolden(`preset-${a}`));
      const other = objectDiff(png, readGolden(`preset-${b}`));
      lines.push(`${a.padEnd(16)} vs own golden ${(own.fraction * 100).toFixed(2)} %, vs ${b} ${(other.fraction * 100).toFixed(2)} % of ${other.objectPixels} object pixels`);
      expect(withinGoldenTolerance(own), `${a} against its own golden: ${(own.fraction * 100).toFixed(2)} %`).toBe(true);
      expect(withinGoldenTolerance(other), `${a} against ${b}'s golden: ${(other.fraction * 100).toFixed(2)} %`).toBe(false);
    }
  }
  console.log(lines.join('\n'));
});
