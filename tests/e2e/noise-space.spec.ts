import { test, expect, type Page } from '@playwright/test';
import type { PNG } from 'pngjs';
import { boot, diffFraction, screenshotPng } from './util';
import { glb, quadDocument } from './fixtures';

// noiseSpace 'object' is the normalised model space (the same look whatever the model's units);
// 'world' is the model's own units, so a model ten times larger carries ten times the noise cells.

async function loadQuad(page: Page, scale: number): Promise<void> {
  const doc = quadDocument(false);
  doc.getRoot().listNodes()[0].setScale([scale, scale, scale]);
  const bytes = [...(await glb(doc))];
  await page.evaluate((b) => window.patina.load([{ name: 'quad.glb', bytes: new Uint8Array(b) }]), bytes);
}

/** Sign changes of the fBm view (grey 0.5 = 0) along nine rows across the middle of the quad. */
function zeroCrossings(png: PNG): number {
  let crossings = 0;
  for (let r = 0; r < 9; r++) {
    const y = Math.floor(png.height * (0.3 + 0.05 * r));
    let previous = 0;
    for (let x = 0; x < png.width; x++) {
      const v = png.data[(y * png.width + x) * 4];
      if (v < 20) continue; // background (the fBm view is never that dark on this quad)
      const sign = v >= 128 ? 1 : -1;
      if (previous && sign !== previous) crossings++;
      previous = sign;
    }
  }
  return crossings;
}

test("noiseSpace=world follows the model's units; object space does not", async ({ page }) => {
  await boot(page, 'debugView=fbm&octaves=1&frequency=1&bandLimit=0&background=000000');
  const shots: Record<string, PNG> = {};
  for (const space of ['object', 'world'] as const) {
    await page.evaluate((s) => window.patina.set({ noiseSpace: s }), space);
    for (const scale of [2, 20]) {
      await loadQuad(page, scale);
      shots[`${space}${scale}`] = await screenshotPng(page);
    }
  }
  // Object space: the 2 m and the 20 m quad look the same.
  expect(diffFraction(shots.object2, shots.object20)).toBe(0);
  // World space: ten times the size, about ten times the zero crossings of the noise.
  const small = zeroCrossings(shots.world2);
  const large = zeroCrossings(shots.world20);
  console.log(`world space: ${small} zero crossings on the 2 m quad, ${large} on the 20 m quad`);
  expect(small).toBeGreaterThan(0);
  expect(large / small).toBeGreaterThan(4);
  expect(large / small).toBeLessThan(20);
});
