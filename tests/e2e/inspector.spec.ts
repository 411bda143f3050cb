// The pixel inspector (src/inspect/): patina.inspect(x, y) reads every value the shader computes
// at a pixel back from the GPU (an INSPECT variant of the same shader) and recomputes it on the
// CPU. Its colour is the pixel on screen, its height is its own fractal clamped by the threshold,
// and the two sides agree; the card is reachable and usable by keyboard and passes axe.
import { expect, test, type Page } from '@playwright/test';
import AxeBuilder from '@axe-core/playwright';
import { PNG } from 'pngjs';
import { Document, NodeIO } from '@gltf-transform/core';
import { KHRMaterialsEmissiveStrength } from '@gltf-transform/extensions';
import { boot, openLearnMenu, waitIdle } from './util';
import type { Inspection } from '../../src/inspect/inspection';

const SPHERE = 'model=sphere&controls=0';
const LOOK = 'bumpOn=1&bumpThresholdOn=1&bumpThreshold=0.05&dirtOn=1&roughnessNoiseOn=1';
/** Object pixels of the 320×240 sphere, off the highlight and on it, and one background pixel. */
const OBJECT_PIXELS: readonly [number, number][] = [[160, 120], [138, 102], [183, 141], [150, 133], [171, 95], [128, 128]];
const BACKGROUND_PIXEL: readonly [number, number] = [6, 6];

const inspect = (page: Page, x: number, y: number): Promise<Inspection> => page.evaluate(([x, y]) => window.patina.inspect(x, y), [x, y]);

async function screenPixel(page: Page, x: number, y: number): Promise<number[]> {
  const png = PNG.sync.read(await page.screenshot());
  const i = (y * png.width + x) * 4;
  return [png.data[i], png.data[i + 1], png.data[i + 2]];
}

const close = (a: readonly number[], b: readonly number[], tolerance: number): boolean => a.length === b.length && a.every((v, i) => Math.abs(v - b[i]) <= tolerance);

test('inspect(x, y).color.srgb is the pixel on screen within 2/255, and null on the background', async ({ page }) => {
  await boot(page, `${SPHERE}&${LOOK}`);
  await waitIdle(page);
  const png = PNG.sync.read(await page.screenshot());
  for (const [x, y] of OBJECT_PIXELS) {
    const r = await inspect(page, x, y);
    const i = (y * png.width + x) * 4;
    const screen = [png.data[i], png.data[i + 1], png.data[i + 2]];
    expect(r.covered, `${x},${y}`).toBe(true);
    expect(close(r.color.srgb!, screen, 2), `${x},${y}: inspector ${r.color.srgb!.map((v) => v.toFixed(1))} vs screen ${screen}`).toBe(true);
  }
  const bg = await inspect(page, ...BACKGROUND_PIXEL);
  expect(bg.covered).toBe(false);
  expect(bg.color.srgb).toBeNull();
  // The inspected pixel is the one asked for: a neighbour of a different colour does not pass.
  expect(await screenPixel(page, ...BACKGROUND_PIXEL)).toEqual([13, 13, 13]);
});

test('the height is min(threshold, f) of its own fractal, and the octaves sum to the fBm', async ({ page }) => {
  await boot(page, `${SPHERE}&bumpOn=1&bumpThresholdOn=1&bumpThreshold=0&bumpFractal=fbm&environment=none`);
  await waitIdle(page);
  const clampedSeen = new Set<boolean>();
  for (const [x, y] of OBJECT_PIXELS) {
    const r = await inspect(page, x, y);
    expect(r.threshold).toBe(0);
    expect(r.height!).toBeCloseTo(Math.min(r.threshold!, r.fractal!), 6);
    expect(r.clamped).toBe(r.fractal! >= r.threshold!);
    clampedSeen.add(r.clamped!);
    expect(r.fractal!).toBeCloseTo(r.noise!.fbm, 6); // bumpFractal = fbm
    const sum = r.noise!.octaves.reduce((s, o) => s + o.amplitude * o.weight * o.value, 0);
    expect(sum).toBeCloseTo(r.noise!.fbm, 5);
    const turbulence = r.noise!.octaves.reduce((s, o) => s + o.amplitude * o.weight * Math.abs(o.value), 0);
    expect(turbulence).toBeCloseTo(r.noise!.turbulence, 5);
  }
  expect([...clampedSeen].sort()).toEqual([false, true]); // the pixels cover both sides of the threshold
});

test('noiseQuality=fast: each octave has its GPU value from the noise volume, and they sum to the fBm and turbulence', async ({ page }) => {
  await boot(page, `${SPHERE}&noiseQuality=fast&bumpOn=1&bumpFractal=fbm&octaves=5&environment=none`);
  await waitIdle(page);
  expect(await page.evaluate(() => window.patina.info().noiseVolume)).not.toBeNull();
  const values = new Set<number>();
  for (const [x, y] of OBJECT_PIXELS) {
    const r = await inspect(page, x, y);
    expect(r.noise!.exact, `${x},${y}`).toBe(false);
    expect(r.noise!.octaves.length).toBe(5);
    for (const o of r.noise!.octaves) {
      expect(Math.abs(o.value)).toBeLessThanOrEqual(1.15); // TILED_VALUE_RANGE
      values.add(o.value);
    }
    const fbm = r.noise!.octaves.reduce((s, o) => s + o.amplitude * o.weight * o.value, 0);
    expect(fbm, `${x},${y} fBm`).toBeCloseTo(r.noise!.fbm, 5);
    const turbulence = r.noise!.octaves.reduce((s, o) => s + o.amplitude * o.weight * Math.abs(o.value), 0);
    expect(turbulence, `${x},${y} turbulence`).toBeCloseTo(r.noise!.turbulence, 5);
  }
  expect(values.size).toBeGreaterThan(OBJECT_PIXELS.length * 4); // real values, not one constant
});

test('the GPU read-back and the CPU mirror agree', async ({ page }) => {
  await boot(page, `${SPHERE}&${LOOK}&albedoNoiseOn=1&metallicNoiseOn=1&environment=none&noiseSeed=3`);
  await waitIdle(page);
  for (const [x, y] of OBJECT_PIXELS) {
    const r = await inspect(page, x, y);
    const cpu = r.cpu!;
    const where = `${x},${y}`;
    expect(cpu.fromGpu, where).toEqual([]);
    r.noise!.octaves.forEach((o, i) => expect(Math.abs(o.value - cpu.noise!.octaves[i].value), `${where} octave ${i}`).toBeLessThan(2e-4));
    for (const k of ['fbm', 'turbulence', 'marble'] as const) expect(Math.abs(r.noise![k] - cpu.noise![k]), `${where} ${k}`).toBeLessThan(2e-4);
    expect(Math.abs(r.height! - cpu.height!), where).toBeLessThan(2e-4);
    expect(r.clamped, where).toBe(cpu.clamped);
    expect(close(r.normal!.bumped, cpu.normal.bumped, 2e-3), `${where} bumped normal ${r.normal!.bumped} vs ${cpu.normal.bumped}`).toBe(true);
    expect(close(r.material!.albedo, cpu.material.albedo, 1e-3), `${where} albedo`).toBe(true);
    expect(Math.abs(r.material!.roughness - cpu.material.roughness), `${where} roughness`).toBeLessThan(1e-3);
    expect(Math.abs(r.material!.metallic - cpu.material.metallic), `${where} metallic`).toBeLessThan(1e-3);
    r.lights.forEach((l, i) => {
      const c = cpu.lights[i];
      expect(Math.abs(l.NdotL - c.NdotL), `${where} light ${l.light} N·L`).toBeLessThan(2e-3);
      expect(Math.abs(l.D - c.D), `${where} light ${l.light} D`).toBeLessThan(2e-3 * Math.max(1, c.D));
      expect(Math.abs(l.G - c.G), `${where} light ${l.light} G`).toBeLessThan(2e-3);
      expect(close(l.F, c.F, 1e-3) && close(l.kd, c.kd, 1e-3), `${where} light ${l.light} F, k_d`).toBe(true);
      expect(close(l.contribution, c.contribution, 5e-3), `${where} light ${l.light} contribution`).toBe(true);
    });
    expect(close(r.color.srgb!, cpu.color.srgb, 1.5), `${where} sRGB ${r.color.srgb} vs CPU ${cpu.color.srgb}`).toBe(true);
  }
});

test("the bump magnifier: the 3×3 heights around the pixel and the thesis' normal near the analytic one", async ({ page }) => {
  await boot(page, `${SPHERE}&bumpOn=1&bumpThresholdOn=0&bumpStrength=0.3&environment=none`);
  await waitIdle(page);
  const r = await inspect(page, 150, 125);
  const b = r.bump!;
  expect(b.heights.length).toBe(3);
  expect(b.heights[1][1]).toBeCloseTo(r.height!, 6);
  expect(new Set(b.heights.flat()).size).toBeGreaterThan(1); // the neighbours are other pixels
  expect(Math.hypot(...b.thesisNormal)).toBeCloseTo(1, 5);
  const crossed = [b.v1[1] * b.v2[2] - b.v1[2] * b.v2[1], b.v1[2] * b.v2[0] - b.v1[0] * b.v2[2], b.v1[0] * b.v2[1] - b.v1[1] * b.v2[0]];
  expect(close(crossed, b.cross, 1e-9)).toBe(true);
  expect(b.angle).toBeGreaterThan(0);
  expect(b.angle).toBeLessThan(8); // two estimates of one normal: finite differences vs the exact gradient
});

test('the inspector card: toolbar button, crosshair moved with the arrows, Enter, Escape; axe finds nothing serious', async ({ page }) => {
  await page.setViewportSize({ width: 1024, height: 768 });
  await boot(page, 'model=sphere&bumpOn=1');
  await waitIdle(page);
  await openLearnMenu(page);
  await page.locator('#inspect-toggle').focus();
  await page.keyboard.press('Enter');
  const crosshair = page.locator('.inspector-crosshair');
  await expect(crosshair).toBeFocused();
  await expect(page.locator('#inspect-toggle')).toHaveAttribute('aria-pressed', 'true');
  const before = await crosshair.getAttribute('aria-label');
  for (let i = 0; i < 3; i++) await page.keyboard.press('ArrowRight');
  await page.keyboard.press('Shift+ArrowDown');
  const [x0, y0] = /at (\d+), (\d+)/.exec(before!)!.slice(1).map(Number);
  await expect(crosshair).toHaveAttribute('aria-label', new RegExp(`at ${x0 + 3}, ${y0 + 10}:`));
  await page.keyboard.press('Enter');
  const card = page.locator('.inspector-card');
  await expect(card.locator('h2')).toHaveText(`Pixel ${x0 + 3}, ${y0 + 10}`);
  await expect(card.locator('caption').filter({ hasText: 'Octaves' })).toBeVisible();
  await expect(card.locator('caption').filter({ hasText: 'Lights' })).toBeVisible();
  const results = await new AxeBuilder({ page }).include('.inspector-card').include('.inspector-crosshair').analyze();
  const serious = results.violations.filter((v) => v.impact === 'serious' || v.impact === 'critical').map((v) => `${v.id}: ${v.help}`);
  expect(serious).toEqual([]);
  await card.locator('button', { hasText: 'Close' }).focus();
  await page.keyboard.press('Escape');
  await expect(card).toBeHidden();
  await expect(crosshair).toBeFocused();
  await openLearnMenu(page);
  await page.locator('#inspect-toggle').click();
  await expect(crosshair).toHaveCount(0);
});

test('a click on the canvas inspects that pixel (a drag orbits instead)', async ({ page }) => {
  await page.setViewportSize({ width: 1024, height: 768 });
  await boot(page, 'model=sphere');
  await waitIdle(page);
  await openLearnMenu(page);
  await page.locator('#inspect-toggle').click();
  await expect(page.locator('.inspector-crosshair')).toBeFocused(); // the inspector's chunk has loaded and listens
  const box = (await page.locator('#view').boundingBox())!;
  await page.mouse.click(box.x + 300, box.y + 380);
  await expect(page.locator('.inspector-card h2')).toHaveText('Pixel 300, 380');
  const yaw = await page.evaluate(() => window.patina.camera().yaw);
  await page.mouse.move(box.x + 320, box.y + 300);
  await page.mouse.down();
  await page.mouse.move(box.x + 380, box.y + 300, { steps: 5 });
  await page.mouse.up();
  expect(await page.evaluate(() => window.patina.camera().yaw)).not.toBe(yaw);
  await expect(page.locator('.inspector-card h2')).toHaveText('Pixel 300, 380'); // the drag inspected nothing
});

test('the card opens clear of the control panel and the crosshair, fully on screen (1100×700, pixel left of centre)', async ({ page }) => {
  await page.setViewportSize({ width: 1100, height: 700 });
  await boot(page, 'model=sphere&bumpOn=1');
  await waitIdle(page);
  await openLearnMenu(page);
  await page.locator('#inspect-toggle').click();
  await expect(page.locator('.inspector-crosshair')).toBeFocused(); // the inspector's chunk has loaded and listens
  const view = (await page.locator('#view').boundingBox())!;
  const panel = (await page.locator('#panel').boundingBox())!;
  expect(panel.width).toBeGreaterThan(100); // the panel is open
  const intersects = (a: { x: number; y: number; width: number; height: number }, b: typeof a) =>
    a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;
  for (const [x, y] of [[view.width / 2 - 120, view.height / 2], [view.width / 2 - 40, view.height / 2 + 60], [view.width / 2 - 250, view.height / 2 - 80]]) {
    await page.mouse.click(view.x + x, view.y + y);
    await expect(page.locator('.inspector-card h2')).toHaveText(`Pixel ${Math.round(x)}, ${Math.round(y)}`);
    const card = (await page.locator('.inspector-card').boundingBox())!;
    const cross = (await page.locator('.inspector-crosshair').boundingBox())!;
    const where = `pixel ${x},${y}: card ${JSON.stringify(card)}`;
    expect(intersects(card, panel), `${where} vs panel ${JSON.stringify(panel)}`).toBe(false);
    expect(intersects(card, cross), `${where} vs crosshair ${JSON.stringify(cross)}`).toBe(false);
    expect(card.x >= 0 && card.y >= 0 && card.x + card.width <= 1100 && card.y + card.height <= 700, where).toBe(true);
    // The CPU column's header is on the card, not under something else.
    const cpu = page.locator('.inspector-card thead th', { hasText: /^CPU$/ }).first();
    await cpu.scrollIntoViewIfNeeded();
    expect(await cpu.evaluate((th) => {
      const r = th.getBoundingClientRect();
      return document.elementFromPoint(r.left + r.width / 2, r.top + r.height / 2) === th;
    }), where).toBe(true);
    await page.locator('.inspector-card button', { hasText: 'Close' }).click();
  }
});

/** Loads a GLB through patina.load (a File, as a drop gives it). */
async function loadGlb(page: Page, name: string, bytes: Buffer): Promise<void> {
  await page.evaluate(async ([name, b64]) => {
    const bin = atob(b64);
    const data = new Uint8Array(bin.length);
    for (let i = 0; i < bin.length; i++) data[i] = bin.charCodeAt(i);
    await window.patina.load([new File([data], name)]);
  }, [name, bytes.toString('base64')]);
  expect(await page.evaluate(() => window.patina.info().model)).toBe(name);
}

/** An opaque grey quad, a red glass (alpha 0.5) in front of part of it and a smaller green glass (alpha 0.4) nearer still. */
async function glassScene(): Promise<Buffer> {
  const doc = new Document();
  const buffer = doc.createBuffer('data');
  const scene = doc.createScene('scene');
  const quad = (name: string, color: [number, number, number, number], blend: boolean, t: [number, number, number], s: number) => {
    const acc = (type: 'VEC3' | 'SCALAR', a: Float32Array | Uint16Array) => doc.createAccessor().setType(type).setBuffer(buffer).setArray(a);
    const material = doc.createMaterial(name).setBaseColorFactor(color).setMetallicFactor(0).setRoughnessFactor(0.5).setDoubleSided(true);
    if (blend) material.setAlphaMode('BLEND');
    const prim = doc.createPrimitive().setMaterial(material)
      .setAttribute('POSITION', acc('VEC3', new Float32Array([-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0])))
      .setAttribute('NORMAL', acc('VEC3', new Float32Array([0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1])))
      .setIndices(acc('SCALAR', new Uint16Array([0, 1, 2, 0, 2, 3])));
    scene.addChild(doc.createNode(name).setMesh(doc.createMesh(name).addPrimitive(prim)).setTranslation(t).setScale([s, s, 1]));
  };
  // Along the middle row, left to right: red over the background, green and red over it, green and red over the wall, red over the wall, the wall.
  quad('wall', [0.6, 0.6, 0.6, 1], false, [0.65, 0, 0], 0.85);
  quad('red-glass', [1, 0.1, 0.1, 0.5], true, [-0.3, 0, 0.3], 0.8);
  quad('green-glass', [0.1, 1, 0.1, 0.4], true, [-0.4, 0, 0.6], 0.3);
  return Buffer.from(await new NodeIO().writeBinary(doc));
}

test('blended (glass) pixels: the front surface, the layers behind it and what they cover; srgb is the screen pixel', async ({ page }) => {
  await boot(page, 'controls=0&environment=none');
  await loadGlb(page, 'glass.glb', await glassScene());
  await waitIdle(page);
  const png = PNG.sync.read(await page.screenshot());
  const seen = new Set<string>();
  for (let x = 20; x <= 300; x += 6) {
    const y = 120;
    const r = await inspect(page, x, y);
    const i = (y * png.width + x) * 4;
    const screen = [png.data[i], png.data[i + 1], png.data[i + 2]];
    if (!r.covered) continue;
    expect(close(r.color.srgb!, screen, 2), `${x},${y}: inspector ${r.color.srgb!.map((v) => v.toFixed(1))} vs screen ${screen} (${r.blend?.layers.length ?? 0} layers)`).toBe(true);
    const b = r.blend;
    if (!b) {
      seen.add('opaque');
      continue;
    }
    seen.add(`${b.layers.length} over ${b.behind.opaque ? 'opaque' : 'background'}`);
    // The front surface is what the other fields describe: its base colour is the glass's.
    const front = b.layers[0].alpha;
    expect([0.4, 0.5].some((a) => Math.abs(front - a) < 1e-3), `${x}: front alpha ${front}`).toBe(true);
    expect(r.material!.base.albedo[front < 0.45 ? 1 : 0]).toBeGreaterThan(0.9);
    for (let k = 1; k < b.layers.length; k++) expect(b.layers[k].depth).toBeGreaterThan(b.layers[k - 1].depth);
    if (b.layers.length === 2) expect(b.layers.map((l) => l.alpha)).toEqual([expect.closeTo(0.4, 3), expect.closeTo(0.5, 3)]);
    if (b.behind.opaque) expect(close(b.behind.opaque.color.srgb!, b.behind.srgb, 1), `${x}: behind`).toBe(true);
    else expect(close(b.behind.srgb, [13, 13, 13], 1), `${x}: background behind`).toBe(true);
  }
  expect([...seen].sort()).toEqual(['1 over background', '1 over opaque', '2 over background', '2 over opaque', 'opaque']);
});

/** cpu.color agrees with the GPU's: sRGB within 1.5/255, linear within 1e-3 + 0.5 %. */
function expectColorsAgree(r: Inspection, where: string): void {
  const cpu = r.cpu!;
  expect(close(r.color.srgb!, cpu.color.srgb, 1.5), `${where}: sRGB GPU ${r.color.srgb!.map((v) => v.toFixed(1))} vs CPU ${cpu.color.srgb.map((v) => v.toFixed(1))}`).toBe(true);
  if (r.color.linear) r.color.linear.forEach((v, i) => expect(Math.abs(v - cpu.color.linear[i]), `${where}: linear ${i}`).toBeLessThan(1e-3 + 5e-3 * Math.abs(v)));
}

test('the CPU mirror follows the nature studies: clouds, sun, marble and water agree with the GPU', async ({ page }) => {
  test.setTimeout(180_000);
  for (const study of ['clouds', 'sun', 'marble', 'water']) {
    await boot(page, `${SPHERE}&study=${study}&environment=none`);
    await page.evaluate(() => window.patina.time(2)); // the sun and the water move: a fixed time stops the frames
    await waitIdle(page);
    let covered = 0;
    for (const [x, y] of [...OBJECT_PIXELS, [160, 200], [100, 150], [220, 150]] as [number, number][]) {
      const r = await inspect(page, x, y);
      if (!r.covered) continue;
      covered++;
      const where = `${study} ${x},${y}`;
      expect(r.cpu!.study?.kind, where).toBe(study);
      expect(r.cpu!.fromGpu, where).toEqual([]);
      if (study === 'marble' || study === 'water') expect(close(r.material!.albedo, r.cpu!.material.albedo, 1e-3), `${where} albedo ${r.material!.albedo} vs ${r.cpu!.material.albedo}`).toBe(true);
      expectColorsAgree(r, where);
    }
    expect(covered, study).toBeGreaterThanOrEqual(3);
  }
});

test('the CPU mirror adds the glTF emissive term (KHR_materials_emissive_strength included) as the GPU does', async ({ page }) => {
  await boot(page, 'controls=0&environment=none');
  const doc = new Document();
  const buffer = doc.createBuffer('data');
  const acc = (type: 'VEC3' | 'SCALAR', a: Float32Array | Uint16Array) => doc.createAccessor().setType(type).setBuffer(buffer).setArray(a);
  const material = doc.createMaterial('glow').setBaseColorFactor([0.5, 0.3, 0.2, 1]).setMetallicFactor(0).setRoughnessFactor(0.6).setEmissiveFactor([0.1, 0.25, 0.05]);
  const strength = doc.createExtension(KHRMaterialsEmissiveStrength).createEmissiveStrength().setEmissiveStrength(2);
  material.setExtension('KHR_materials_emissive_strength', strength);
  const prim = doc.createPrimitive().setMaterial(material)
    .setAttribute('POSITION', acc('VEC3', new Float32Array([-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0])))
    .setAttribute('NORMAL', acc('VEC3', new Float32Array([0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1])))
    .setIndices(acc('SCALAR', new Uint16Array([0, 1, 2, 0, 2, 3])));
  doc.createScene('scene').addChild(doc.createNode('glow').setMesh(doc.createMesh('glow').addPrimitive(prim)));
  await loadGlb(page, 'glow.glb', Buffer.from(await new NodeIO().registerExtensions([KHRMaterialsEmissiveStrength]).writeBinary(doc)));
  await waitIdle(page);
  for (const [x, y] of [[160, 120], [130, 100], [190, 140]] as [number, number][]) {
    const r = await inspect(page, x, y);
    const where = `${x},${y}`;
    expect(r.covered, where).toBe(true);
    expect(close(r.emissive!, [0.2, 0.5, 0.1], 1e-6), `${where} GPU emissive ${r.emissive}`).toBe(true);
    expect(close(r.cpu!.emissive, [0.2, 0.5, 0.1], 1e-6), `${where} CPU emissive ${r.cpu!.emissive}`).toBe(true);
    expectColorsAgree(r, where);
  }
});
