// The bundled models in the browser: every one loads and draws, and Figure 10's sphere grid shows
// LearnOpenGL's trend, measured per sphere from a screenshot.

import { expect, test } from '@playwright/test';
import type { PNG } from 'pngjs';
import { boot, collectErrors, coverage, screenshotPng, waitIdle } from './util';

interface SphereStats {
  /** brightest channel value of the sphere's brightest pixel (0–255) */
  peak: number;
  /** mean of the brightest channel over the sphere */
  mean: number;
  /** fraction of the sphere's pixels within 10 % of its peak: small for a tight highlight */
  spread: number;
}

/**
 * The spheres' albedo is LearnOpenGL's red (0.5, 0, 0): their pixels are red-dominant, unlike the
 * background and anything grey around them (a floor, an environment), so they alone give the box.
 */
const isSpherePixel = (d: ArrayLike<number>, i: number) => d[i] > Math.max(d[i + 1], d[i + 2]) + 12;

/**
 * Splits the red spheres' bounding box into a 7×7 lattice and measures the disc in each cell.
 * Returned row-major from the bottom-left, like the grid's materials (row = metallic, column = roughness).
 */
function measureGrid(png: PNG): SphereStats[] {
  let x0 = png.width, y0 = png.height, x1 = -1, y1 = -1;
  for (let y = 0; y < png.height; y++) {
    for (let x = 0; x < png.width; x++) {
      if (!isSpherePixel(png.data, 4 * (y * png.width + x))) continue;
      x0 = Math.min(x0, x); x1 = Math.max(x1, x); y0 = Math.min(y0, y); y1 = Math.max(y1, y);
    }
  }
  const cw = (x1 - x0 + 1) / 7, ch = (y1 - y0 + 1) / 7;
  const out: SphereStats[] = [];
  for (let r = 0; r < 7; r++) {
    for (let c = 0; c < 7; c++) {
      const cx = x0 + (c + 0.5) * cw, cy = y1 + 1 - (r + 0.5) * ch; // row 0 at the bottom
      const rad = 0.36 * Math.min(cw, ch); // inside the sphere's silhouette (radius 1 of spacing 2.5 is 0.4)
      const values: number[] = [];
      for (let y = Math.floor(cy - rad); y <= Math.ceil(cy + rad); y++) {
        for (let x = Math.floor(cx - rad); x <= Math.ceil(cx + rad); x++) {
          if ((x - cx) ** 2 + (y - cy) ** 2 > rad * rad) continue;
          const i = 4 * (y * png.width + x);
          values.push(Math.max(png.data[i], png.data[i + 1], png.data[i + 2]));
        }
      }
      const peak = Math.max(...values);
      const mean = values.reduce((a, b) => a + b, 0) / values.length;
      const spread = values.filter((v) => v >= 0.9 * peak).length / values.length;
      out.push({ peak, mean, spread });
    }
  }
  return out;
}

test.describe('bundled models', () => {
  test.use({ viewport: { width: 640, height: 480 } });

  test("Figure 10's sphere grid goes from dark-rough to bright-sharp across its rows and columns", async ({ page }) => {
    // Close enough that each sphere is about 40 px across; the grid fills the frame.
    await boot(page, 'preset=fig10&cam=0,0,2.1,0,0,0');
    await waitIdle(page);
    const stats = measureGrid(await screenshotPng(page));
    const table = (f: (s: SphereStats) => number) =>
      [6, 5, 4, 3, 2, 1, 0].map((r) => stats.slice(7 * r, 7 * r + 7).map((s) => f(s).toFixed(2).padStart(7)).join('')).join('\n');
    console.log(`peak (rows top = metallic 1 … bottom = 0; columns left = rough … right = sharp)\n${table((s) => s.peak)}`);
    console.log(`spread\n${table((s) => s.spread)}`);
    console.log(`peak / mean\n${table((s) => s.peak / s.mean)}`);
    const at = (r: number, c: number) => stats[7 * r + c];
    const sharpness = (r: number, c: number) => at(r, c).peak / at(r, c).mean;
    for (let r = 0; r < 7; r++) {
      // Falling roughness (left → right, up to 0.17; at 0.05 a point light's highlight can fall
      // between pixels): the highlight brightens and tightens in every row.
      for (let c = 1; c <= 5; c++) {
        expect(at(r, c).peak, `row ${r}: peak, column ${c} vs ${c - 1}`).toBeGreaterThanOrEqual(at(r, c - 1).peak - 3);
        expect(sharpness(r, c), `row ${r}: peak/mean, column ${c} vs ${c - 1}`).toBeGreaterThan(sharpness(r, c - 1) - 0.05);
      }
      expect(at(r, 5).peak - at(r, 0).peak, `row ${r}: peak gain across the row`).toBeGreaterThan(80);
      expect(sharpness(r, 5) / sharpness(r, 0), `row ${r}: sharpness gain across the row`).toBeGreaterThan(1.5);
      expect(at(r, 0).spread, `row ${r}: the roughest sphere's highlight is broad`).toBeGreaterThan(0.25);
      expect(at(r, 5).spread, `row ${r}: the smoothest measured sphere's highlight is tight`).toBeLessThan(0.05);
    }
    // Rising metallic (bottom → top): on the smoother half the diffuse part fades and the highlight
    // stands out ever more from the body.
    for (let c = 3; c < 7; c++) {
      for (let r = 1; r < 7; r++) expect(sharpness(r, c), `column ${c}: peak/mean, row ${r} vs ${r - 1}`).toBeGreaterThan(sharpness(r - 1, c));
    }
    // Corner to corner: rough dielectric to sharp metal.
    expect(sharpness(6, 6) / sharpness(0, 0)).toBeGreaterThan(4);
  });

  test('every bundled model loads and draws', async ({ page }) => {
    const errors = collectErrors(page);
    await boot(page);
    const models = await page.evaluate(() => window.patina.models().map((m) => m.id));
    expect(models).toEqual(expect.arrayContaining(['staircase', 'robot', 'earring', 'sphere-grid', 'rounded-cube', 'bowl']));
    for (const id of models) {
      await boot(page, `model=${id}`);
      await waitIdle(page);
      expect((await page.evaluate(() => window.patina.info().model)), id).toContain(id);
      expect(coverage(await screenshotPng(page)), `${id} draws something`).toBeGreaterThan(0.02);
    }
    expect(errors).toEqual([]);
  });
});
