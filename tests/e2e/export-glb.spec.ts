// Export worn GLB (src/export/glb-export.ts) in the browser: the file it writes passes the Khronos
// validator, and loaded back with every layer off it looks like the live procedural render it came
// from — for UVs kept (the sphere's) and for a generated atlas (the vase's overlapping UVs) — while
// the same model without the bake does not. Also: cancelling, bad sizes, the panel's button and
// the embed's `export` request. (three.js' GLTFLoader reading it: tests/interop/gltf-loader.spec.ts.)

import { expect, test, type Frame, type Page } from '@playwright/test';
import type { PNG } from 'pngjs';
import { createRequire } from 'node:module';
import { NodeIO } from '@gltf-transform/core';
import { ALL_EXTENSIONS, KHRLightsPunctual, KHRMaterialsClearcoat, type Clearcoat, type EmissiveStrength, type Light } from '@gltf-transform/extensions';
import { boot, collectErrors, isObjectPixel, screenshotPng, waitIdle } from './util';
import { quadDocument } from './fixtures';

const LAYERS = { dirtOn: false, roughnessNoiseOn: false, albedoNoiseOn: false, metallicNoiseOn: false, bumpOn: false, reliefOn: false };

interface ValidatorReport {
  issues: { numErrors: number; numWarnings: number; messages: { code: string; severity: number; message: string; pointer?: string }[] };
}
const validator = createRequire(import.meta.url)('gltf-validator') as { validateBytes(data: Uint8Array, options?: object): Promise<ValidatorReport> };

async function exportBytes(target: Page | Frame, size: number): Promise<Uint8Array> {
  const b64 = await target.evaluate(async (s) => {
    const blob = await window.patina.exportGlb({ size: s });
    const u = new Uint8Array(await blob.arrayBuffer());
    let bin = '';
    for (let i = 0; i < u.length; i += 0x8000) bin += String.fromCharCode(...u.subarray(i, i + 0x8000));
    return btoa(bin);
  }, size);
  return new Uint8Array(Buffer.from(b64, 'base64'));
}

/** Mean and 99th percentile of the largest channel difference over the live image's object pixels. */
function colourDiff(live: PNG, other: PNG): { mean: number; p99: number; pixels: number } {
  const d: number[] = [];
  for (let i = 0; i < live.data.length; i += 4) {
    if (!isObjectPixel(live.data, i)) continue;
    d.push(Math.max(...[0, 1, 2].map((k) => Math.abs(live.data[i + k] - other.data[i + k]))));
  }
  d.sort((a, b) => a - b);
  return { mean: d.reduce((a, b) => a + b, 0) / d.length, p99: d[Math.floor(d.length * 0.99)], pixels: d.length };
}

/** Exports the current look, reloads the GLB with the layers off, and measures it against the live render. */
async function roundTrip(page: Page, size: number) {
  const live = await screenshotPng(page);
  const bytes = await exportBytes(page, size);
  const report = await validator.validateBytes(bytes, { maxIssues: 100 });
  const exported = await page.evaluate(() => window.patina.info().lastExport);
  const original = await page.evaluate(() => window.patina.info().model);
  // The control: the same model, unbaked, with the layers off.
  await page.evaluate((off) => window.patina.set({ ...off, materialOverride: false }), LAYERS);
  await waitIdle(page);
  const plain = await screenshotPng(page);
  await page.evaluate(async (b) => window.patina.load([{ name: 'worn.glb', bytes: new Uint8Array(b) }]), [...bytes]);
  await waitIdle(page);
  const back = await screenshotPng(page);
  return { report, exported, original, baked: colourDiff(live, back), unbaked: colourDiff(live, plain) };
}

const messages = (r: ValidatorReport) => r.issues.messages.filter((m) => m.severity <= 1).map((m) => `${m.code} ${m.pointer ?? ''}: ${m.message}`);

test('a sphere with fBm corrosion (UVs kept) exports a valid GLB that looks like the live render', async ({ page }) => {
  const errors = collectErrors(page);
  await boot(page, 'preset=fig18d');
  await waitIdle(page);
  const r = await roundTrip(page, 512);
  expect(messages(r.report)).toEqual([]);
  expect(r.report.issues.numErrors).toBe(0);
  expect(r.exported!.materials).toEqual([expect.objectContaining({ uv: 'kept', texCoord: 0, reason: null })]);
  console.log(`fig18d sphere 512 px: baked mean ${r.baked.mean.toFixed(2)} p99 ${r.baked.p99}; unbaked mean ${r.unbaked.mean.toFixed(2)} p99 ${r.unbaked.p99}; ${r.exported!.ms} ms`);
  // At 512 px the finest octaves of the bump are at texel scale: the mean is 5.5 (3.96 at 1024).
  expect(r.baked.mean).toBeLessThan(8);
  expect(r.baked.p99).toBeLessThan(64);
  // The bump is what differs without the bake: it must be what the normal map brings back.
  expect(r.unbaked.mean).toBeGreaterThan(5 * r.baked.mean);
  expect(errors).toEqual([]);
});

test('a vase with overlapping UVs gets an atlas as TEXCOORD_1 and still matches the live dirt', async ({ page }) => {
  const errors = collectErrors(page);
  await boot(page, 'preset=dusty-vase');
  await waitIdle(page);
  const r = await roundTrip(page, 512);
  expect(messages(r.report)).toEqual([]);
  expect(r.exported!.materials).toEqual([expect.objectContaining({ uv: 'atlas', texCoord: 1, reason: expect.stringMatching(/overlapping UVs/) })]);
  console.log(`dusty-vase 512 px: baked mean ${r.baked.mean.toFixed(2)} p99 ${r.baked.p99}; unbaked mean ${r.unbaked.mean.toFixed(2)} p99 ${r.unbaked.p99}; ${r.exported!.ms} ms`);
  expect(r.baked.mean).toBeLessThan(3);
  expect(r.baked.p99).toBeLessThan(24);
  expect(r.unbaked.mean).toBeGreaterThan(10 * r.baked.mean);
  expect(errors).toEqual([]);
});

test('what the export does not bake is written back as it was: names, the node tree, animation, camera, light, clearcoat', async ({ page }) => {
  const doc = quadDocument(true);
  const root = doc.getRoot();
  const node = root.listNodes()[0];
  const parent = doc.createNode('rig root').addChild(node);
  root.listScenes()[0].removeChild(node).addChild(parent);
  const camera = doc.createCamera('a camera').setType('perspective').setYFov(0.8).setZNear(0.1);
  parent.addChild(doc.createNode('camera node').setCamera(camera).setTranslation([0, 0, 4]));
  const light = doc.createExtension(KHRLightsPunctual).createLight('a lamp').setType('point').setIntensity(3);
  parent.addChild(doc.createNode('lamp node').setExtension('KHR_lights_punctual', light));
  const material = root.listMaterials()[0];
  material.setExtension('KHR_materials_clearcoat', doc.createExtension(KHRMaterialsClearcoat).createClearcoat().setClearcoatFactor(0.7));
  const buffer = root.listBuffers()[0];
  const times = doc.createAccessor().setType('SCALAR').setArray(new Float32Array([0, 1])).setBuffer(buffer);
  const turns = doc.createAccessor().setType('VEC4').setArray(new Float32Array([0, 0, 0, 1, 0, 0.383, 0, 0.924])).setBuffer(buffer);
  const sampler = doc.createAnimationSampler().setInput(times).setOutput(turns).setInterpolation('LINEAR');
  doc.createAnimation('spin').addSampler(sampler).addChannel(doc.createAnimationChannel().setTargetNode(parent).setTargetPath('rotation').setSampler(sampler));

  await boot(page, 'model=sphere');
  await waitIdle(page);
  const bytes = [...(await new NodeIO().registerExtensions(ALL_EXTENSIONS).writeBinary(doc))];
  await page.evaluate(async (b) => window.patina.load([{ name: 'kept.glb', bytes: new Uint8Array(b) }]), bytes);
  await page.evaluate(() => window.patina.set({ dirtOn: true, dirtAmount: 1, play: false }));
  await waitIdle(page);
  const out = await new NodeIO().registerExtensions(ALL_EXTENSIONS).readBinary(await exportBytes(page, 512));
  const r = out.getRoot();
  expect(r.listNodes().map((n) => n.getName()).sort()).toEqual(['camera node', 'lamp node', 'quad', 'rig root']);
  expect(r.listNodes().find((n) => n.getName() === 'quad')!.getParentNode()!.getName()).toBe('rig root');
  expect(r.listMeshes().map((m) => m.getName())).toEqual(['quad']);
  expect(r.listMaterials().map((m) => m.getName())).toEqual(['checker']);
  expect(r.listAnimations().map((a) => [a.getName(), a.listChannels().length, a.listChannels()[0].getTargetNode()!.getName()])).toEqual([['spin', 1, 'rig root']]);
  expect(r.listCameras().map((c) => [c.getName(), c.getYFov()])).toEqual([['a camera', expect.closeTo(0.8, 5)]]);
  expect(r.listNodes().find((n) => n.getName() === 'lamp node')!.getExtension<Light>('KHR_lights_punctual')!.getIntensity()).toBe(3);
  const m = r.listMaterials()[0];
  expect(m.getExtension<Clearcoat>('KHR_materials_clearcoat')!.getClearcoatFactor()).toBeCloseTo(0.7, 5);
  // The checker texture is baked in (with the dirt): one new base colour, the old one gone.
  expect(m.getBaseColorTexture()!.getName()).toBe('checker baseColor');
  expect(r.listTextures().map((t) => t.getName()).sort()).toEqual(['checker baseColor', 'checker normal', 'checker occlusionRoughnessMetallic']);
  const prim = r.listMeshes()[0].listPrimitives()[0];
  expect(prim.listSemantics().sort()).toEqual(['NORMAL', 'POSITION', 'TANGENT', 'TEXCOORD_0']);
});

test('the sun study bakes as emission on a black dielectric, its peak in the emissive factor or emissive_strength', async ({ page }) => {
  await boot(page, 'preset=sun-surface&play=0');
  await waitIdle(page);
  const out = await new NodeIO().registerExtensions(ALL_EXTENSIONS).readBinary(await exportBytes(page, 512));
  const m = out.getRoot().listMaterials()[0];
  expect(m.getEmissiveTexture()!.getName()).toMatch(/emissive$/);
  const strength = m.getExtension<EmissiveStrength>('KHR_materials_emissive_strength');
  const peak = strength ? strength.getEmissiveStrength() : Math.max(...m.getEmissiveFactor());
  expect(peak).toBeGreaterThan(0.5);
  // The base colour under the light is black: the texture's texels are (near) 0.
  const png = (await import('pngjs')).PNG.sync.read(Buffer.from(m.getBaseColorTexture()!.getImage()!));
  let max = 0;
  for (let i = 0; i < png.data.length; i += 4) max = Math.max(max, png.data[i], png.data[i + 1], png.data[i + 2]);
  expect(max).toBe(0);
});

test('an export can be cancelled, refuses sizes it does not make, and leaves the view drawing', async ({ page }) => {
  await boot(page, 'preset=fig18d');
  await waitIdle(page);
  const outcome = await page.evaluate(async () => {
    const controller = new AbortController();
    const p = window.patina.exportGlb({ size: 1024, signal: controller.signal });
    controller.abort();
    try {
      await p;
      return 'finished';
    } catch (e) {
      return (e as Error).name;
    }
  });
  expect(outcome).toBe('AbortError');
  await expect(page.evaluate(() => window.patina.exportGlb({ size: 300 }))).rejects.toThrow(/512, 1024, 2048, 4096/);
  const before = await page.evaluate(() => window.patina.info().framesDrawn);
  await page.evaluate(() => window.patina.set({ roughness: 0.3 }));
  await waitIdle(page);
  expect(await page.evaluate(() => window.patina.info().framesDrawn)).toBeGreaterThan(before);
  expect(await page.evaluate(() => window.patina.info().lastError)).toBeNull();
});

test.describe("Share & save › Export worn GLB…", () => {
  test.use({ viewport: { width: 900, height: 640 } });

  test('downloads the file, named after model and preset, and says what it did', async ({ page }) => {
    await boot(page, 'preset=fig18d');
    await waitIdle(page);
    const title = page.locator('#controls button.lil-title').filter({ hasText: /^Share & save$/ });
    if ((await title.getAttribute('aria-expanded')) !== 'true') await title.click();
    await expect(title).toHaveAttribute('aria-expanded', 'true');
    await page.locator('#controls .lil-controller', { hasText: 'Texture size' }).locator('select').selectOption({ label: '512 px' });
    const button = page.getByRole('button', { name: 'Export worn GLB…' });
    await expect(page.locator(`[id="${await button.getAttribute('aria-describedby')}"]`)).toContainText('UV space');
    const [download] = await Promise.all([page.waitForEvent('download', { timeout: 120_000 }), button.click()]);
    expect(download.suggestedFilename()).toBe('patina-sphere-fig18d.glb');
    await expect(page.locator('.message[data-key="glb-export"]')).toContainText(/Saved patina-sphere-fig18d\.glb \(.* MB, 1 material baked in/);
  });
});
