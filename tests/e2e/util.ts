// Shared helpers for the browser tests: boot the app, read images back, measure them.

import { expect, type Page } from '@playwright/test';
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

/** Opens the app with a query string and waits for window.patina.ready. */
export async function boot(page: Page, query = ''): Promise<void> {
  await page.goto(`./${query ? `?${query}` : ''}`);
  await page.waitForFunction(() => !!window.patina, undefined, { timeout: 60_000 });
  await page.evaluate(() => window.patina.ready);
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

/** Fraction of pixels that differ from the background colour by more than 2 in a channel. */
export function coverage(png: PNG, bg: [number, number, number] = [13, 13, 13]): number {
  let n = 0;
  const d = png.data;
  for (let i = 0; i < d.length; i += 4) {
    if (Math.abs(d[i] - bg[0]) > 2 || Math.abs(d[i + 1] - bg[1]) > 2 || Math.abs(d[i + 2] - bg[2]) > 2) n++;
  }
  return n / (png.width * png.height);
}

/** Fraction of pixels that differ noticeably between two same-size images. */
export function diffFraction(a: PNG, b: PNG, threshold = 0.1): number {
  expect(a.width).toBe(b.width);
  expect(a.height).toBe(b.height);
  const n = pixelmatch(a.data, b.data, undefined, a.width, a.height, { threshold });
  return n / (a.width * a.height);
}

/**
 * Golden comparison: pixelmatch with colour threshold 0.1 (YIQ), and at most `maxDiff` of the
 * pixels may differ. UPDATE_GOLDENS=1 rewrites the golden; a missing golden fails.
 */
export function expectGolden(png: PNG, name: string, maxDiff = 0.01): void {
  const file = join(here, 'goldens', `${name}.png`);
  if (process.env.UPDATE_GOLDENS === '1') {
    mkdirSync(dirname(file), { recursive: true });
    writeFileSync(file, PNG.sync.write(png));
    return;
  }
  expect(existsSync(file), `golden ${name}.png is missing: run UPDATE_GOLDENS=1 npx playwright test`).toBe(true);
  const golden = PNG.sync.read(readFileSync(file));
  const diff = diffFraction(png, golden);
  if (diff > maxDiff) mkdirSync(join(here, "..", "..", "test-results"), { recursive: true });
  if (diff > maxDiff) writeFileSync(join(here, '..', '..', 'test-results', `${name}-actual.png`), PNG.sync.write(png));
  expect(diff, `${name}: ${(diff * 100).toFixed(2)} % of pixels differ from the golden (allowed ${maxDiff * 100} %)`).toBeLessThanOrEqual(maxDiff);
}

/** Mean luminance of the pixels covered by the model. */
export function meanLuma(png: PNG): number {
  let sum = 0;
  let n = 0;
  const d = png.data;
  for (let i = 0; i < d.length; i += 4) {
    if (Math.abs(d[i] - 13) > 2 || Math.abs(d[i + 1] - 13) > 2 || Math.abs(d[i + 2] - 13) > 2) {
      sum += 0.2126 * d[i] + 0.7152 * d[i + 1] + 0.0722 * d[i + 2];
      n++;
    }
  }
  return n ? sum / n : 0;
}
