// Shared helpers for the browser tests: boot the app, read images back, measure them.

import { expect, test, type Frame, type Page } from '@playwright/test';
import { PNG } from 'pngjs';
import pixelmatch from 'pixelmatch';
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));

/** Console errors and uncaught exceptions seen on the page since boot. */
export function collectErrors(page: Page): string[] {
  const errors: string[] = [];
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(m.text());
  });
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
  return errors;
}

/**
 * What a measuring test sees behind the model unless its query says otherwise: the thesis' dark
 * background and no floor, so "object pixel" means "differs from BACKGROUND". The studio look's
 * own backdrop and floor are tested where they are the subject (floor.spec.ts, the goldens).
 */
const TEST_BACKDROP: readonly string[] = ['background=0d0d0d', 'floor=0'];

/** Opens the app with a query string (TEST_BACKDROP added for keys it leaves out) and waits for window.patina.ready. */
export async function boot(page: Page, query = ''): Promise<void> {
  const given = new URLSearchParams(query);
  // `bg` (the embed's alias) names the background too.
  const extra = TEST_BACKDROP.filter((kv) => !given.has(kv.split('=')[0]) && !(kv.startsWith('background=') && given.has('bg')));
  await bootAsIs(page, [query, ...extra].filter(Boolean).join('&'));
}

/** Opens the app with exactly `query` (the product's own defaults, backdrop and floor included). */
export async function bootAsIs(page: Page, query = ''): Promise<void> {
  await page.goto(`./${query ? `?${query}` : ''}`);
  await page.waitForFunction(() => !!window.patina, undefined, { timeout: 60_000 });
  await page.evaluate(() => window.patina.ready);
}

/** Waits until the app has nothing left to do: no frame scheduled, no model loading, no validator run (info().pending). */
export async function waitIdle(target: Page | Frame): Promise<void> {
  await target.waitForFunction(() => !window.patina.info().pending, undefined, { timeout: 60_000 });
}

/** Opens the toolbar's Learn menu (the teaching tools' buttons: Noise lab, Inspect pixel, Height function, Compare, Tours). */
export async function openLearnMenu(page: Page): Promise<void> {
  if (await page.locator('#learn-menu').isHidden()) await page.locator('#learn-toggle').click();
  await page.locator('#learn-menu').waitFor({ state: 'visible' });
}

export async function screenshotPng(page: Page, scale = 1): Promise<PNG> {
  const b64 = await page.evaluate(async (s) => {
    const blob = await window.patina.screenshot({ scale: s });
    const buf = new Uint8Array(await blob.arrayBuffer());
    let bin = '';
    for (let i = 0; i < buf.length; i++) bin += String.fromCharCode(buf[i]);
    return btoa(bin);
  }, scale);
  return PNG.sync.read(Buffer.from(b64, 'base64'));
}

/** The cleared background of every test scene (the thesis' background colour #0d0d0d, see TEST_BACKDROP). */
export const BACKGROUND: readonly [number, number, number] = [13, 13, 13];

/** True where pixel `i` (byte offset) differs from `bg` by more than 2 in some channel: the object. */
export function isObjectPixel(data: ArrayLike<number>, i: number, bg: readonly number[] = BACKGROUND): boolean {
  return Math.abs(data[i] - bg[0]) > 2 || Math.abs(data[i + 1] - bg[1]) > 2 || Math.abs(data[i + 2] - bg[2]) > 2;
}

/** Fraction of pixels that differ from the background colour by more than 2 in a channel. */
export function coverage(png: PNG, bg: [number, number, number] = [...BACKGROUND]): number {
  let n = 0;
  for (let i = 0; i < png.data.length; i += 4) if (isObjectPixel(png.data, i, bg)) n++;
  return n / (png.width * png.height);
}

/** Fraction of pixels that differ noticeably between two same-size images. */
export function diffFraction(a: PNG, b: PNG, threshold = 0.1): number {
  expect(a.width).toBe(b.width);
  expect(a.height).toBe(b.height);
  const n = pixelmatch(a.data, b.data, undefined, a.width, a.height, { threshold });
  return n / (a.width * a.height);
}

// ---- goldens ---------------------------------------------------------------------------------
// A golden comparison counts object pixels only (pixels that differ from the background in either
// image), so a small object is held to the same standard as one that fills the frame. Measured on
// SwiftShader (README, "Tests"): two runs of a preset are bit-identical; the closest neighbouring
// presets (fig18a vs fig18b) differ in 1.87 % of their object pixels at this threshold, so the
// 0.5 % tolerance leaves a 3.7× margin on both sides.

/** pixelmatch colour threshold (YIQ distance, 0–1): 0.05 ≈ 13 levels of luma. */
export const GOLDEN_THRESHOLD = 0.05;
/** Allowed fraction of object pixels that differ by more than GOLDEN_THRESHOLD. */
export const GOLDEN_TOLERANCE = 0.005;

export interface ObjectDiff {
  /** pixels that are not background in either image */
  readonly objectPixels: number;
  /** object pixels that pixelmatch reports as different (anti-aliased edges excluded) */
  readonly differing: number;
  /** differing / objectPixels (0 when there are no object pixels) */
  readonly fraction: number;
}

/** Compares two same-size images over their object pixels. */
export function objectDiff(a: PNG, b: PNG, threshold = GOLDEN_THRESHOLD): ObjectDiff {
  expect(`${a.width}×${a.height}`).toBe(`${b.width}×${b.height}`);
  const mask = Buffer.alloc(a.data.length);
  pixelmatch(a.data, b.data, mask, a.width, a.height, { threshold, diffMask: true });
  let objectPixels = 0;
  let differing = 0;
  for (let i = 0; i < a.data.length; i += 4) {
    if (!isObjectPixel(a.data, i) && !isObjectPixel(b.data, i)) continue;
    objectPixels++;
    // diffMask: unchanged pixels stay transparent; differences are red (255, 0, 0), AA pixels yellow.
    if (mask[i + 3] !== 0 && mask[i] === 255 && mask[i + 1] === 0) differing++;
  }
  return { objectPixels, differing, fraction: objectPixels ? differing / objectPixels : 0 };
}

/** Whether a diff is within the golden tolerance: the one rule every golden test uses. */
export function withinGoldenTolerance(d: ObjectDiff): boolean {
  return d.fraction <= GOLDEN_TOLERANCE;
}

export const goldenPath = (name: string): string => join(here, 'goldens', `${name}.png`);

export function readGolden(name: string): PNG {
  return PNG.sync.read(readFileSync(goldenPath(name)));
}

const describeDiff = (name: string, d: ObjectDiff): string =>
  `${name}: ${(d.fraction * 100).toFixed(2)} % of ${d.objectPixels} object pixels differ from the golden (allowed ${GOLDEN_TOLERANCE * 100} %)`;

/**
 * Golden comparison of `png` with tests/e2e/goldens/<name>.png (objectDiff, withinGoldenTolerance).
 * Updates follow Playwright's own flag (testInfo.config.updateSnapshots):
 *   `--update-snapshots` ("changed"): rewrite the goldens that fail; "all": rewrite every one;
 *   "missing" / no flag: write a missing golden (without the flag the test still fails); "none": never write.
 * A failing comparison attaches the actual image. Returns the measured diff (undefined when just written).
 */
export async function expectGolden(png: PNG, name: string): Promise<ObjectDiff | undefined> {
  const info = test.info();
  const mode = info.config.updateSnapshots;
  const file = goldenPath(name);
  const write = (): void => {
    mkdirSync(dirname(file), { recursive: true });
    writeFileSync(file, PNG.sync.write(png));
  };
  if (!existsSync(file)) {
    if (mode !== 'none') write();
    expect(mode === 'all' || mode === 'changed' || mode === 'missing', `golden ${name}.png was missing${mode === 'none' ? '' : ' (written now)'}: run npx playwright test -g golden --update-snapshots`).toBe(true);
    return undefined;
  }
  if (mode === 'all') {
    write();
    return undefined;
  }
  const d = objectDiff(png, readGolden(name));
  console.log(describeDiff(name, d));
  if (withinGoldenTolerance(d)) return d;
  if (mode === 'changed') {
    write();
    return undefined;
  }
  await info.attach(`${name}-actual.png`, { body: PNG.sync.write(png), contentType: 'image/png' });
  expect(d.fraction, describeDiff(name, d)).toBeLessThanOrEqual(GOLDEN_TOLERANCE);
  return d;
}

/** Mean luminance of the pixels covered by the model. */
export function meanLuma(png: PNG): number {
  let sum = 0;
  let n = 0;
  const d = png.data;
  for (let i = 0; i < d.length; i += 4) {
    if (isObjectPixel(d, i)) {
      sum += 0.2126 * d[i] + 0.7152 * d[i + 1] + 0.0722 * d[i + 2];
      n++;
    }
  }
  return n ? sum / n : 0;
}

/** Loses the WebGL context through WEBGL_lose_context, then restores it; waits for both. */
export async function loseAndRestoreContext(page: Page): Promise<void> {
  await page.evaluate(() => {
    const gl = (document.getElementById('view') as HTMLCanvasElement).getContext('webgl2')!;
    (window as any).__lose = gl.getExtension('WEBGL_lose_context');
    (window as any).__lose.loseContext();
  });
  await expect.poll(() => page.evaluate(() => window.patina.info().contextLost)).toBe(true);
  await page.evaluate(() => (window as any).__lose.restoreContext());
  await expect.poll(() => page.evaluate(() => window.patina.info().contextLost)).toBe(false);
}
