import { expect, test } from '@playwright/test';
import { Document, NodeIO } from '@gltf-transform/core';
import { KHRMaterialsEmissiveStrength, KHRTextureTransform } from '@gltf-transform/extensions';
import { PNG } from 'pngjs';
import { boot, coverage, isObjectPixel, meanLuma, screenshotPng } from './util';
import { dropFiles, quadDocument } from './fixtures';

/** Average colour of the pixels that are not background. */
function meanColor(png: PNG): [number, number, number] {
  const sum = [0, 0, 0];
  let n = 0;
  for (let i = 0; i < png.data.length; i += 4) {
    if (!isObjectPixel(png.data, i)) continue;
    for (let c = 0; c < 3; c++) sum[c] += png.data[i + c];
    n++;
  }
  return sum.map((s) => s / Math.max(1, n)) as [number, number, number];
}

async function dropDoc(page: import('@playwright/test').Page, doc: Document, name: string): Promise<void> {
  const bytes = Buffer.from(await new NodeIO().registerExtensions([KHRMaterialsEmissiveStrength, KHRTextureTransform]).writeBinary(doc));
  await dropFiles(page, [{ name, bytes }]);
  await expect.poll(() => page.evaluate(() => window.patina.info().model)).toBe(name);
}

test('vertex colours tint the base colour', async ({ page }) => {
  await boot(page);
  const doc = quadDocument(false);
  const prim = doc.getRoot().listMeshes()[0].listPrimitives()[0];
  const colors = doc.createAccessor().setType('VEC4').setBuffer(doc.getRoot().listBuffers()[0]).setArray(new Float32Array(Array(4).fill([1, 0, 0, 1]).flat()));
  prim.setAttribute('COLOR_0', colors);
  await dropDoc(page, doc, 'colored.glb');
  const [r, g, b] = meanColor(await screenshotPng(page));
  expect(r).toBeGreaterThan(g + 40);
  expect(r).toBeGreaterThan(b + 40);
});

test('emissive with KHR_materials_emissive_strength glows with the lights off', async ({ page }) => {
  await boot(page, 'environment=none'); // no environment light either: only the emission
  await page.evaluate(() => window.patina.set({ light1On: false, light2On: false, light3On: false, light4On: false }));
  const doc = quadDocument(false);
  const material = doc.getRoot().listMaterials()[0].setEmissiveFactor([0, 0.2, 0]);
  const ext = doc.createExtension(KHRMaterialsEmissiveStrength);
  material.setExtension('KHR_materials_emissive_strength', ext.createEmissiveStrength().setEmissiveStrength(4));
  await dropDoc(page, doc, 'glow.glb');
  const [r, g, b] = meanColor(await screenshotPng(page));
  // 0.2 × 4 = 0.8 linear → Reinhard 0.44 → sRGB 179; without the strength it would be 114.
  expect(g).toBeGreaterThan(160);
  expect(g).toBeGreaterThan(r + 100);
  expect(g).toBeGreaterThan(b + 100);
});

test('alphaMode BLEND lets the background through; MASK cuts below the cutoff', async ({ page }) => {
  await boot(page);
  await page.evaluate(() => window.patina.set({ background: '#0000ff' }));
  const doc = quadDocument(false);
  const material = doc.getRoot().listMaterials()[0].setBaseColorFactor([1, 1, 1, 0.5]).setAlphaMode('BLEND');
  await dropDoc(page, doc, 'blend.glb');
  const center = (png: PNG) => {
    const i = ((png.height >> 1) * png.width + (png.width >> 1)) * 4;
    return [png.data[i], png.data[i + 1], png.data[i + 2]];
  };
  const blended = center(await screenshotPng(page));
  expect(blended[2]).toBeGreaterThan(blended[0] + 30); // blue shows through
  expect(blended[0]).toBeGreaterThan(20); // but the quad is there
  material.setAlphaMode('MASK').setAlphaCutoff(0.6);
  await dropDoc(page, doc, 'mask.glb');
  expect(center(await screenshotPng(page))).toEqual([0, 0, 255]); // alpha 0.5 < 0.6: cut away
});

test('KHR_texture_transform moves the texture', async ({ page }) => {
  await boot(page);
  const doc = quadDocument(true);
  const info = doc.getRoot().listMaterials()[0].getBaseColorTextureInfo()!;
  await dropDoc(page, doc, 'plain.glb');
  const plain = await screenshotPng(page);
  const ext = doc.createExtension(KHRTextureTransform);
  info.setExtension('KHR_texture_transform', ext.createTransform().setOffset([0.125, 0]));
  await dropDoc(page, doc, 'shifted.glb');
  const shifted = await screenshotPng(page);
  expect(coverage(shifted)).toBeGreaterThan(0.05);
  // An offset of one checker cell swaps orange and blue squares.
  let swapped = 0;
  let compared = 0;
  for (let i = 0; i < plain.data.length; i += 4) {
    const a = plain.data[i] > plain.data[i + 2] + 40;
    const b = shifted.data[i] > shifted.data[i + 2] + 40;
    if (plain.data[i] + plain.data[i + 2] < 60) continue;
    compared++;
    if (a !== b) swapped++;
  }
  expect(swapped / compared).toBeGreaterThan(0.6);
});

test('no WebGL2: a clear message in place of the canvas', async ({ page }) => {
  await page.addInitScript(() => {
    const original = HTMLCanvasElement.prototype.getContext;
    HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, type: string, ...rest: unknown[]) {
      if (type === 'webgl2') return null;
      return (original as any).call(this, type, ...rest);
    } as typeof original;
  });
  await page.goto('./');
  await expect(page.locator('.fatal')).toContainText(/WebGL2/);
  await expect(page.locator('body')).toHaveAttribute('data-state', 'error');
  await expect(page.locator('#view')).toHaveCount(0);
});

test('lights: switching all four off leaves only the ambient term', async ({ page }) => {
  await boot(page, 'model=sphere&environment=none'); // the thesis' lighting: point lights and a constant ambient
  const lit = meanLuma(await screenshotPng(page));
  await page.evaluate(() => window.patina.set({ light1On: false, light2On: false, light3On: false, light4On: false }));
  const dark = meanLuma(await screenshotPng(page));
  expect(dark).toBeLessThan(lit * 0.5);
  await page.evaluate(() => window.patina.set({ light1On: true, light1Color: '#ff0000' }));
  const png = await screenshotPng(page);
  let red = 0;
  for (let i = 0; i < png.data.length; i += 4) if (png.data[i] > png.data[i + 1] + 30) red++;
  expect(red).toBeGreaterThan(200);
});
