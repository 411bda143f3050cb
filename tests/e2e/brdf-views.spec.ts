// The BRDF and bump channels of debugView: each shows what its legend says. The grey of a term
// view is the term the inspector reads back at that pixel (D over its peak, G, k_d); a metal has
// no diffuse share; one light's contribution is the lit image when it is the only light; the
// octave view darkens as band-limiting drops octaves; the contour is where f crosses the threshold.
import { expect, test, type Page } from '@playwright/test';
import type { PNG } from 'pngjs';
import { boot, isObjectPixel, screenshotPng, waitIdle } from './util';
import type { Inspection } from '../../src/inspect/inspection';

/** One light (light 1) on, no ambient, no environment: the lit image is light 1 alone. */
const ONE_LIGHT = 'model=sphere&controls=0&environment=none&ambient=0&light2On=0&light3On=0&light4On=0';
const PLAIN = 'materialOverride=1&albedo=b0b0b0&roughness=0.3';
const PIXELS: readonly [number, number][] = [[160, 120], [140, 100], [185, 140], [120, 130], [150, 90], [175, 110]];

async function show(page: Page, params: Record<string, unknown>): Promise<PNG> {
  const r = await page.evaluate((p) => window.patina.set(p as never), params);
  expect(r.errors).toEqual([]);
  await waitIdle(page);
  return screenshotPng(page);
}

const grey = (png: PNG, x: number, y: number): number => png.data[(y * png.width + x) * 4];
const inspect = (page: Page, x: number, y: number): Promise<Inspection> => page.evaluate(([x, y]) => window.patina.inspect(x, y), [x, y]);

/** Object pixels whose 3×3 neighbourhood is all object (no antialiased edge). */
function interiorPixels(png: PNG): number[] {
  const out: number[] = [];
  const w = png.width;
  for (let y = 1; y < png.height - 1; y++)
    for (let x = 1; x < w - 1; x++) {
      let inside = true;
      for (let j = -1; j <= 1 && inside; j++) for (let i = -1; i <= 1 && inside; i++) inside = isObjectPixel(png.data, ((y + j) * w + x + i) * 4);
      if (inside) out.push((y * w + x) * 4);
    }
  return out;
}

function objectPixels(png: PNG): number[] {
  const out: number[] = [];
  for (let i = 0; i < png.data.length; i += 4) if (isObjectPixel(png.data, i)) out.push(i);
  return out;
}

test('D: the grey is D / D(1) of light 1, brightest where the half vector meets the normal', async ({ page }) => {
  await boot(page, `${ONE_LIGHT}&${PLAIN}`);
  const png = await show(page, { debugView: 'brdf-d' });
  let best = { x: 0, y: 0, v: -1 };
  for (let y = 0; y < png.height; y++) for (let x = 0; x < png.width; x++) if (grey(png, x, y) > best.v) best = { x, y, v: grey(png, x, y) };
  expect(best.v).toBeGreaterThan(245);
  const top = await inspect(page, best.x, best.y);
  expect(top.lights[0].NdotH).toBeGreaterThan(0.995);
  const alpha = 0.3 * 0.3;
  const peak = 1 / (Math.PI * alpha * alpha);
  for (const [x, y] of PIXELS) {
    const r = await inspect(page, x, y);
    expect(Math.abs(grey(png, x, y) - 255 * Math.min(1, r.lights[0].D / peak)), `${x},${y}`).toBeLessThanOrEqual(2);
  }
});

test('G and k_d: the grey is the term; a metal has no diffuse share (k_d = 0) and no diffuse light', async ({ page }) => {
  await boot(page, `${ONE_LIGHT}&${PLAIN}`);
  const g = await show(page, { debugView: 'brdf-g' });
  const kd = await show(page, { debugView: 'brdf-kd', metallic: 0 });
  for (const [x, y] of PIXELS) {
    const r = await inspect(page, x, y);
    expect(Math.abs(grey(g, x, y) - 255 * r.lights[0].G), `G at ${x},${y}`).toBeLessThanOrEqual(2);
    expect(Math.abs(grey(kd, x, y) - 255 * r.lights[0].kd[0]), `k_d at ${x},${y}`).toBeLessThanOrEqual(2);
    expect(r.lights[0].kd[0]).toBeGreaterThan(0.9); // a dielectric keeps most for diffuse
  }
  const metalKd = await show(page, { debugView: 'brdf-kd', metallic: 1 });
  const metalDiffuse = await show(page, { debugView: 'diffuse', metallic: 1 });
  for (const [x, y] of PIXELS) {
    expect(grey(metalKd, x, y), `k_d of a metal at ${x},${y}`).toBe(0);
    expect(grey(metalDiffuse, x, y), `diffuse of a metal at ${x},${y}`).toBe(0);
  }
  const metalSpecular = await show(page, { debugView: 'specular', metallic: 1 });
  expect(Math.max(...PIXELS.map(([x, y]) => grey(metalSpecular, x, y)))).toBeGreaterThan(40);
});

test("F: a dielectric's Fresnel is about 0.04 facing the eye", async ({ page }) => {
  await boot(page, `${ONE_LIGHT}&${PLAIN}`);
  const f = await show(page, { debugView: 'brdf-f', metallic: 0 });
  const r = await inspect(page, 160, 120);
  expect(r.lights[0].F[0]).toBeGreaterThan(0.039);
  expect(r.lights[0].F[0]).toBeLessThan(0.06);
  expect(Math.abs(grey(f, 160, 120) - 255 * r.lights[0].F[0])).toBeLessThanOrEqual(2);
});

test("one light's contribution is the lit image when it is the only light; diffuse + specular make it up", async ({ page }) => {
  await boot(page, `${ONE_LIGHT}&${PLAIN}&toneMapping=none`);
  const lit = await show(page, { debugView: 'final' });
  const light = await show(page, { debugView: 'light-contribution' });
  const objects = objectPixels(lit);
  expect(objects.length).toBeGreaterThan(1000);
  let worst = 0;
  for (const i of objects) for (let c = 0; c < 3; c++) worst = Math.max(worst, Math.abs(lit.data[i + c] - light.data[i + c]));
  expect(worst).toBeLessThanOrEqual(2);
  // Another light shown: light 2 is off, so its view is black.
  const off = await show(page, { debugView: 'light-contribution', debugLight: 2 });
  expect(Math.max(...interiorPixels(lit).map((i) => off.data[i]))).toBe(0);
  // Without tone mapping, sRGB⁻¹ of diffuse + sRGB⁻¹ of specular is the linear contribution.
  const diffuse = await show(page, { debugView: 'diffuse', debugLight: 1 });
  const specular = await show(page, { debugView: 'specular' });
  const lin = (v: number) => { const c = v / 255; return c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4; };
  for (const [x, y] of PIXELS) {
    const sum = lin(grey(diffuse, x, y)) + lin(grey(specular, x, y));
    if (sum >= 1) continue; // clipped
    expect(Math.abs(sum - lin(grey(light, x, y))), `${x},${y}`).toBeLessThan(0.02);
  }
});

test('octaves: all kept without band-limiting; fewer kept as the camera moves away', async ({ page }) => {
  await boot(page, 'model=sphere&controls=0&frequency=12&octaves=6');
  const mean = (png: PNG): number => {
    const px = objectPixels(png);
    return px.reduce((s, i) => s + png.data[i], 0) / px.length;
  };
  const off = await show(page, { debugView: 'octaves', bandLimit: false });
  const inside = interiorPixels(off);
  expect(inside.length).toBeGreaterThan(1000);
  expect(inside.every((i) => off.data[i] === 255)).toBe(true);
  const near = mean(await show(page, { debugView: 'octaves', bandLimit: true }));
  await page.evaluate(() => window.patina.camera({ distance: 9 }));
  const far = mean(await show(page, { debugView: 'octaves', bandLimit: true }));
  expect(near).toBeLessThan(255);
  expect(far).toBeLessThan(near - 20);
  const r = await inspect(page, 160, 120);
  const kept = r.noise!.octaves.reduce((s, o) => s + o.weight, 0);
  expect(kept).toBeLessThan(6);
});

test('height with the threshold contour: a red line where f crosses the threshold, none without one', async ({ page }) => {
  await boot(page, 'model=sphere&controls=0&bumpOn=1&bumpFractal=fbm&bumpThreshold=0');
  const red = (png: PNG): number => {
    let n = 0;
    for (let i = 0; i < png.data.length; i += 4) if (png.data[i] > 180 && png.data[i + 1] < 90 && png.data[i + 2] < 90) n++;
    return n;
  };
  const contour = await show(page, { debugView: 'height-contour', bumpThresholdOn: true });
  const plain = await show(page, { debugView: 'height', bumpThresholdOn: true });
  const none = await show(page, { debugView: 'height-contour', bumpThresholdOn: false });
  expect(red(contour)).toBeGreaterThan(200);
  expect(red(plain)).toBe(0);
  expect(red(none)).toBe(0);
  // Off the line (grey pixels: no red tint) the contour view is the height view.
  let grey = 0;
  let worst = 0;
  for (let i = 0; i < contour.data.length; i += 4) {
    if (!isObjectPixel(plain.data, i) || contour.data[i] !== contour.data[i + 1] || contour.data[i + 1] !== contour.data[i + 2]) continue;
    grey++;
    worst = Math.max(worst, Math.abs(contour.data[i] - plain.data[i]));
  }
  expect(grey).toBeGreaterThan(2000);
  expect(worst).toBeLessThanOrEqual(1);
});
