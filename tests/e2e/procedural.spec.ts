import { expect, test, type Page } from '@playwright/test';
import type { PNG } from 'pngjs';
import { boot, screenshotPng } from './util';

/** Pixels (of those covered by the model) whose luminance differs by more than `min` between a and b. */
function changedMask(a: PNG, b: PNG, min = 6): Uint8Array {
  const mask = new Uint8Array(a.width * a.height);
  for (let i = 0, p = 0; i < a.data.length; i += 4, p++) {
    const la = 0.2126 * a.data[i] + 0.7152 * a.data[i + 1] + 0.0722 * a.data[i + 2];
    const lb = 0.2126 * b.data[i] + 0.7152 * b.data[i + 1] + 0.0722 * b.data[i + 2];
    if (Math.abs(la - lb) > min) mask[p] = 1;
  }
  return mask;
}

function covered(png: PNG): Uint8Array {
  const mask = new Uint8Array(png.width * png.height);
  for (let i = 0, p = 0; i < png.data.length; i += 4, p++) {
    if (Math.abs(png.data[i] - 13) > 2 || Math.abs(png.data[i + 1] - 13) > 2 || Math.abs(png.data[i + 2] - 13) > 2) mask[p] = 1;
  }
  return mask;
}

const count = (m: Uint8Array) => m.reduce((s, v) => s + v, 0);
function iou(a: Uint8Array, b: Uint8Array): number {
  let inter = 0;
  let union = 0;
  for (let i = 0; i < a.length; i++) {
    inter += a[i] & b[i];
    union += a[i] | b[i];
  }
  return union ? inter / union : 0;
}

/** Mean absolute Laplacian over the model's pixels: the image's high-frequency energy. */
export function highFrequencyEnergy(png: PNG): number {
  const { width: w, height: h, data } = png;
  const lum = (x: number, y: number) => {
    const i = (y * w + x) * 4;
    return 0.2126 * data[i] + 0.7152 * data[i + 1] + 0.0722 * data[i + 2];
  };
  const inside = covered(png);
  let sum = 0;
  let n = 0;
  for (let y = 1; y < h - 1; y++)
    for (let x = 1; x < w - 1; x++) {
      if (!inside[y * w + x] || !inside[y * w + x - 1] || !inside[y * w + x + 1] || !inside[(y - 1) * w + x] || !inside[(y + 1) * w + x]) continue;
      sum += Math.abs(4 * lum(x, y) - lum(x - 1, y) - lum(x + 1, y) - lum(x, y - 1) - lum(x, y + 1));
      n++;
    }
  return n ? sum / n : 0;
}

async function set(page: Page, partial: Record<string, unknown>): Promise<void> {
  const errors = await page.evaluate((p) => window.patina.set(p as never).errors, partial);
  expect(errors).toEqual([]);
}

const PLAIN_METAL = { materialOverride: true, albedo: '#f2f2f2', metallic: 1, roughness: 0.35 };

test('bump on changes pixels, and for fBm a lower threshold bumps a smaller share (0.3 → 0.05)', async ({ page }) => {
  await boot(page, 'model=sphere');
  await set(page, { ...PLAIN_METAL, bumpOn: false });
  const flat = await screenshotPng(page);
  const shares: number[] = [];
  for (const t of [0.3, 0.2, 0.1, 0.05]) {
    await set(page, { bumpOn: true, bumpFractal: 'fbm', bumpThresholdOn: true, bumpThreshold: t });
    const bumped = await screenshotPng(page);
    shares.push(count(changedMask(flat, bumped)) / count(covered(flat)));
  }
  expect(shares[0]).toBeGreaterThan(0.2);
  for (let i = 1; i < shares.length; i++) expect(shares[i], `share at step ${i}: ${shares.join(', ')}`).toBeLessThan(shares[i - 1]);
});

test('the relief colour lands where the bump is (same height field)', async ({ page }) => {
  await boot(page, 'model=sphere');
  const base = { ...PLAIN_METAL, bumpFractal: 'fbm', bumpThresholdOn: true, bumpThreshold: 0.05, bumpStrength: 0.15, reliefSharpness: 200 };
  await set(page, { ...base, bumpOn: false, reliefOn: false });
  const flat = await screenshotPng(page);
  await set(page, { bumpOn: true });
  const bumpedRegion = changedMask(flat, await screenshotPng(page), 3);
  await set(page, { bumpOn: false, reliefOn: true, debugView: 'relief' });
  const reliefPng = await screenshotPng(page);
  const relief = new Uint8Array(reliefPng.width * reliefPng.height);
  for (let i = 0, p = 0; i < reliefPng.data.length; i += 4, p++) if (reliefPng.data[i] > 20) relief[p] = 1;
  const overlap = iou(bumpedRegion, relief);
  // Control: the mask of an unrelated pattern (another seed) must overlap far less.
  await set(page, { noiseSeed: 7 });
  const otherPng = await screenshotPng(page);
  const other = new Uint8Array(otherPng.width * otherPng.height);
  for (let i = 0, p = 0; i < otherPng.data.length; i += 4, p++) if (otherPng.data[i] > 20) other[p] = 1;
  expect(overlap, `IoU relief vs bump = ${overlap.toFixed(3)}`).toBeGreaterThan(0.6);
  expect(iou(bumpedRegion, other)).toBeLessThan(overlap - 0.2);
});

test('band-limiting reduces high-frequency energy on a distant dense mesh', async ({ page }) => {
  // The vase (17 024 triangles) far from the camera, under eight octaves of fine turbulence dirt:
  // unlimited, the finest octaves are far below a pixel and turn into speckle.
  await boot(page, 'model=vase');
  await page.evaluate(() => window.patina.camera({ distance: 9 }));
  const dense = { ...PLAIN_METAL, dirtOn: true, dirtFractal: 'turbulence', dirtContrast: 2, dirtColor: '#202020', octaves: 8, frequency: 12 };
  await set(page, { ...dense, bandLimit: false });
  const off = highFrequencyEnergy(await screenshotPng(page));
  await set(page, { bandLimit: true });
  const on = highFrequencyEnergy(await screenshotPng(page));
  expect(on, `HF energy on ${on.toFixed(2)} vs off ${off.toFixed(2)}`).toBeLessThan(off * 0.7);
});

test('thesis and analytic bump methods give close images, and layers that are off cost nothing', async ({ page }) => {
  await boot(page, 'model=sphere');
  await set(page, { ...PLAIN_METAL, bumpOn: true, bumpFractal: 'fbm', bumpThreshold: 0.1, bumpMethod: 'analytic' });
  const analytic = await screenshotPng(page);
  await set(page, { bumpMethod: 'thesis' });
  const thesis = await screenshotPng(page);
  await set(page, { bumpOn: false });
  const flat = await screenshotPng(page);
  const cov = count(covered(flat));
  const methodDiff = count(changedMask(analytic, thesis, 12)) / cov;
  const bumpDiff = count(changedMask(flat, analytic, 12)) / cov;
  expect(methodDiff, `analytic vs thesis ${methodDiff.toFixed(3)}, bump vs none ${bumpDiff.toFixed(3)}`).toBeLessThan(bumpDiff * 0.5);
  // With every layer off, the shader variant is the plain PBR one whatever the noise settings.
  const before = await page.evaluate(() => window.patina.info().programs);
  await set(page, { frequency: 9, bumpFractal: 'marble', noiseSpace: 'world', dirtFractal: 'fbm' });
  await screenshotPng(page);
  expect(await page.evaluate(() => window.patina.info().programs)).toBe(before);
});

test('benchmark mode implements the ../shared/bench contract', async ({ page }) => {
  await page.goto('./?bench=1&preset=corrosion&w=160&h=120&model=models/sphere.glb');
  await page.waitForFunction(() => !!(window as any).bench);
  await page.evaluate(() => (window as any).bench.ready);
  const ms = await page.evaluate(() => (window as any).bench.renderFrames(2));
  expect(ms).toBeGreaterThan(0);
  const info = await page.evaluate(() => (window as any).bench.info());
  expect(info).toMatchObject({ width: 160, height: 120, drawCalls: 1 });
  expect(info.triangles).toBeGreaterThan(1000);
  expect(info.renderer).toMatch(/SwiftShader/);
});
