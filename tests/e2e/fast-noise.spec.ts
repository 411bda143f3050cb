// The fast noise (noiseQuality = fast): each octave read from a tiled volume of periodic noise.
// It must look like the exact noise (its fBm's mean, spread and bumped fraction within the spread
// between seeds of the exact noise), differ from its own computed counterpart (tiled-exact) only
// by the volume's interpolation error, follow the seed, pick the larger volume where a repeat
// would show, and come back after a lost context.
import { expect, test, type Page } from '@playwright/test';
import type { PNG } from 'pngjs';
import { boot, loseAndRestoreContext, screenshotPng, waitIdle } from './util';

const SPHERE = 'model=sphere&background=000000&bandLimit=0';
const THRESHOLD = 0.1;

async function render(page: Page, params: Record<string, unknown>): Promise<PNG> {
  await page.evaluate((p) => window.patina.set(p as never), params);
  await waitIdle(page);
  return screenshotPng(page);
}

/** Pixels of the model: the normal view is never black on the model, always black off it. */
async function modelPixels(page: Page): Promise<number[]> {
  const normal = await render(page, { debugView: 'normal' });
  const out: number[] = [];
  for (let i = 0; i < normal.data.length; i += 4) if (normal.data[i] + normal.data[i + 1] + normal.data[i + 2] > 6) out.push(i);
  return out;
}

interface FieldStats {
  mean: number;
  std: number;
  /** Fraction of the model where fBm lies below the bump threshold (the bumped valleys). */
  bumped: number;
}

/** fBm values of the fbm view (grey = fbm * 0.5 + 0.5) on the model's pixels. */
function fbmValues(png: PNG, pixels: readonly number[]): number[] {
  return pixels.map((i) => (png.data[i] / 255 - 0.5) * 2);
}

function stats(values: readonly number[]): FieldStats {
  const mean = values.reduce((s, v) => s + v, 0) / values.length;
  const std = Math.sqrt(values.reduce((s, v) => s + (v - mean) ** 2, 0) / values.length);
  return { mean, std, bumped: values.filter((v) => v < THRESHOLD).length / values.length };
}

/** Mean and 99th percentile of a list of non-negative errors. */
function meanP99(errors: number[]): { mean: number; p99: number } {
  const sorted = [...errors].sort((a, b) => a - b);
  return { mean: errors.reduce((s, e) => s + e, 0) / errors.length, p99: sorted[Math.floor(0.99 * (sorted.length - 1))] };
}

/** Angle in degrees between the normals two normal-view pictures encode at each model pixel. */
function normalAngles(a: PNG, b: PNG, pixels: readonly number[]): number[] {
  const decode = (d: ArrayLike<number>, i: number): number[] => {
    const n = [0, 1, 2].map((k) => (d[i + k] / 255) * 2 - 1);
    const len = Math.hypot(...n) || 1;
    return n.map((c) => c / len);
  };
  return pixels.map((i) => {
    const [x, y] = [decode(a.data, i), decode(b.data, i)];
    const cos = Math.min(1, Math.max(-1, x[0] * y[0] + x[1] * y[1] + x[2] * y[2]));
    return (Math.acos(cos) * 180) / Math.PI;
  });
}

const greyDiffs = (a: PNG, b: PNG, pixels: readonly number[]): number[] => pixels.map((i) => Math.abs(a.data[i] - b.data[i]));

test.describe('fast noise', () => {
  test('has the statistics of the exact noise: mean, spread and bumped fraction within the spread between seeds', async ({ page }) => {
    test.setTimeout(150_000);
    await boot(page, SPHERE);
    const pixels = await modelPixels(page);
    expect(pixels.length, 'the sphere is on screen').toBeGreaterThan(5000);
    const exact: FieldStats[] = [];
    for (const seed of [0, 1, 2, 3]) exact.push(stats(fbmValues(await render(page, { debugView: 'fbm', noiseQuality: 'exact', noiseSeed: seed }), pixels)));
    const fastPictures: PNG[] = [];
    const fast: FieldStats[] = [];
    for (const seed of [0, 1]) {
      const png = await render(page, { debugView: 'fbm', noiseQuality: 'fast', noiseSeed: seed });
      fastPictures.push(png);
      fast.push(stats(fbmValues(png, pixels)));
    }
    const show = (s: FieldStats): string => `mean ${s.mean.toFixed(3)} σ ${s.std.toFixed(3)} bumped ${s.bumped.toFixed(3)}`;
    console.log(`exact seeds 0-3: ${exact.map(show).join(' | ')}\nfast seeds 0-1: ${fast.map(show).join(' | ')}`);
    for (const key of ['mean', 'std', 'bumped'] as const) {
      const lo = Math.min(...exact.map((s) => s[key]));
      const hi = Math.max(...exact.map((s) => s[key]));
      const spread = hi - lo;
      for (const s of fast) {
        expect(s[key], `fast ${key} within the exact seeds' [${lo.toFixed(3)}, ${hi.toFixed(3)}] ± their spread`).toBeGreaterThanOrEqual(lo - spread);
        expect(s[key], `fast ${key}`).toBeLessThanOrEqual(hi + spread);
      }
    }
    // A new pattern, not the exact one: the fast seed 0 picture is not the exact seed 0 picture.
    const exact0 = await render(page, { debugView: 'fbm', noiseQuality: 'exact', noiseSeed: 0 });
    expect(meanP99(greyDiffs(exact0, fastPictures[0], pixels)).mean, 'fast is its own pattern').toBeGreaterThan(10);
    const info = await page.evaluate(() => window.patina.info());
    expect(info.noiseVolume, 'the sphere gets the 64³ volume (8 cells per side)').toMatchObject({ cells: 8, size: 64, bytes: 64 ** 3 * 4 });
    expect(info.noiseVolume!.bakeMs).toBeGreaterThan(0);
  });

  test('differs from its own computed pattern (tiled-exact) only by the volume interpolation: fBm grey, bumped normal, shaded', async ({ page }) => {
    test.setTimeout(120_000);
    const bump = { bumpOn: true, bumpFractal: 'fbm', bumpThresholdOn: true, bumpThreshold: THRESHOLD, bumpStrength: 0.05, dirtOn: true, dirtFractal: 'turbulence' };
    await boot(page, SPHERE);
    await page.evaluate((p) => window.patina.set(p as never), bump);
    const pixels = await modelPixels(page);
    const pictures: Record<string, PNG> = {};
    for (const quality of ['fast', 'tiled-exact'])
      for (const view of ['fbm', 'normal', 'final']) pictures[`${quality} ${view}`] = await render(page, { noiseQuality: quality, debugView: view });
    const fbm = meanP99(greyDiffs(pictures['fast fbm'], pictures['tiled-exact fbm'], pixels));
    const normal = meanP99(normalAngles(pictures['fast normal'], pictures['tiled-exact normal'], pixels));
    const shaded = meanP99(greyDiffs(pictures['fast final'], pictures['tiled-exact final'], pixels));
    console.log(
      `fast vs tiled-exact on ${pixels.length} px: fBm grey ${fbm.mean.toFixed(2)} mean / ${fbm.p99} p99 levels; ` +
        `bumped normal ${normal.mean.toFixed(2)}° / ${normal.p99.toFixed(2)}°; shaded ${shaded.mean.toFixed(2)} / ${shaded.p99} levels`,
    );
    expect(fbm.mean, 'fBm grey, mean levels').toBeLessThan(1.5);
    expect(fbm.p99, 'fBm grey, 99th percentile').toBeLessThanOrEqual(4);
    expect(normal.mean, 'bumped normal, mean degrees').toBeLessThan(1.5);
    expect(normal.p99, 'bumped normal, 99th percentile').toBeLessThan(6);
    expect(shaded.mean, 'shaded, mean levels').toBeLessThan(2);
    // And the reference really is the fast pattern: far from the exact noise's picture.
    const exact = await render(page, { noiseQuality: 'exact', debugView: 'fbm' });
    expect(meanP99(greyDiffs(exact, pictures['tiled-exact fbm'], pixels)).mean).toBeGreaterThan(10);
  });

  test('follows the seed, repeats itself for the same seed, and bakes no volume while exact', async ({ page }) => {
    await boot(page, `${SPHERE}&debugView=fbm`);
    expect(await page.evaluate(() => window.patina.info().noiseVolume), 'exact noise needs no volume').toBeNull();
    const pixels = await modelPixels(page);
    const a = await render(page, { debugView: 'fbm', noiseQuality: 'fast', noiseSeed: 5 });
    const b = await render(page, { noiseSeed: 6 });
    const again = await render(page, { noiseSeed: 5 });
    expect(meanP99(greyDiffs(a, b, pixels)).mean, 'another seed, another pattern').toBeGreaterThan(10);
    expect(meanP99(greyDiffs(a, again, pixels)).p99, 'the same seed, the same pattern').toBe(0);
  });

  test('picks the 128³ volume where a repeat would show (UV noise space), and bakes it again after a lost context', async ({ page }) => {
    await boot(page, `${SPHERE}&debugView=fbm&noiseQuality=fast`);
    expect(await page.evaluate(() => window.patina.info().noiseVolume?.cells)).toBe(8);
    const before = await render(page, { noiseSpace: 'uv' });
    expect(await page.evaluate(() => window.patina.info().noiseVolume), 'a plane of noise: twice the period').toMatchObject({ cells: 16, size: 128 });
    await loseAndRestoreContext(page);
    await waitIdle(page);
    const after = await screenshotPng(page);
    expect(await page.evaluate(() => window.patina.info().noiseVolume?.cells), 'baked again').toBe(16);
    let differing = 0;
    for (let i = 0; i < before.data.length; i += 4) if (Math.abs(before.data[i] - after.data[i]) > 1) differing++;
    expect(differing, 'the same picture after the restore').toBeLessThan(before.width * before.height * 0.001);
    expect(await page.evaluate(() => window.patina.info().lastError)).toBeNull();
  });
});
