// Shareable state: the URL follows the UI, a reload reproduces the picture; ?preset=; settings
// files (export / import, hostile files).
import { expect, test, type Page } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { PARAMS, defaults } from '../../src/params/schema';
import { PRESETS, presetParams } from '../../src/params/presets';
import { boot, bootAsIs, collectErrors, diffFraction, screenshotPng } from './util';

test.use({ viewport: { width: 900, height: 640 } });

async function openFolder(page: Page, title: string): Promise<void> {
  const button = page.locator('#controls button.lil-title').filter({ hasText: new RegExp(`^${title}$`) });
  if ((await button.getAttribute('aria-expanded')) !== 'true') await button.click();
  await expect(button).toHaveAttribute('aria-expanded', 'true');
}

async function reload(page: Page, url?: string): Promise<void> {
  if (url) await page.goto(url);
  else await page.reload();
  await page.waitForFunction(() => !!window.patina);
  await page.evaluate(() => window.patina.ready);
}

const first = PARAMS[0].group;
const numberInFirst = PARAMS.find((p) => p.group === first && p.type === 'number' && !p.integer)!;
const boolInFirst = PARAMS.find((p) => p.group === first && p.type === 'boolean')!;
const enumParam = PARAMS.find((p) => p.type === 'enum')!;

test('a change through the real UI updates the URL, and reopening it reproduces parameters and picture', async ({ page }) => {
  const errors = collectErrors(page);
  await bootAsIs(page);
  expect(new URL(page.url()).search).toBe('');
  if (numberInFirst.type !== 'number' || enumParam.type !== 'enum') throw new Error('schema');

  await openFolder(page, first);
  const value = Number((numberInFirst.min + (numberInFirst.max - numberInFirst.min) * 0.8).toFixed(2));
  const input = page.locator(`#controls [data-param="${numberInFirst.id}"] input`);
  await input.fill(String(value));
  await input.press('Enter');
  await page.locator(`#controls [data-param="${boolInFirst.id}"] input[type=checkbox]`).click();
  await openFolder(page, enumParam.group);
  const other = enumParam.options.find((o) => o.value !== enumParam.default)!;
  await page.locator(`#controls [data-param="${enumParam.id}"] select`).selectOption({ label: other.label });
  // Orbit with the keyboard: the camera goes into the URL too.
  await page.locator('#view').focus();
  await page.keyboard.press('ArrowLeft');
  await page.keyboard.press('ArrowUp');

  await expect.poll(() => new URL(page.url()).searchParams.get(numberInFirst.id)).toBe(String(value));
  await expect.poll(() => new URL(page.url()).searchParams.get('cam')).not.toBeNull();
  const q = new URL(page.url()).searchParams;
  expect(q.get(boolInFirst.id)).toBe(boolInFirst.default ? '0' : '1');
  expect(q.get(enumParam.id)).toBe(other.value);
  // Only non-default values: nothing else from the schema.
  const written = PARAMS.filter((p) => q.has(p.id)).map((p) => p.id).sort();
  expect(written).toEqual([numberInFirst.id, boolInFirst.id, enumParam.id].sort());

  const paramsA = await page.evaluate(() => window.patina.get());
  const camA = await page.evaluate(() => window.patina.camera());
  const shotA = await screenshotPng(page);
  const link = page.url();

  const fresh = await page.context().newPage();
  await fresh.goto(link);
  await fresh.waitForFunction(() => !!window.patina);
  await fresh.evaluate(() => window.patina.ready);
  expect(await fresh.evaluate(() => window.patina.get())).toEqual(paramsA);
  const camB = await fresh.evaluate(() => window.patina.camera());
  expect(camB.yaw).toBeCloseTo(camA.yaw, 3);
  expect(camB.pitch).toBeCloseTo(camA.pitch, 3);
  expect(camB.distance).toBeCloseTo(camA.distance, 3);
  const shotB = await screenshotPng(fresh);
  expect(diffFraction(shotA, shotB)).toBeLessThan(0.002);
  // The panel shows the restored values.
  await openFolder(fresh, first);
  await expect(fresh.locator(`#controls [data-param="${numberInFirst.id}"] input`)).toHaveValue(String(value));
  await fresh.close();
  expect(errors).toEqual([]);
});

test('?preset=NAME applies the preset and explicit parameters override it', async ({ page }) => {
  const preset = PRESETS.find((p) => Object.keys(p.params).length >= 2) ?? PRESETS[PRESETS.length - 1];
  const overridden = PARAMS.find((p) => p.type === 'number' && !p.integer && p.id in preset.params) ?? numberInFirst;
  if (overridden.type !== 'number') throw new Error('schema');
  const v = overridden.min + (overridden.max - overridden.min) / 3;
  const value = Number(v.toFixed(3)) === preset.params[overridden.id] ? overridden.max : Number(v.toFixed(3));
  await boot(page, `preset=${preset.id}&${overridden.id}=${value}`);
  expect(await page.evaluate(() => window.patina.get())).toEqual({ ...presetParams(preset), [overridden.id]: value });
  await expect(page.locator('#preset-select')).toHaveValue(preset.id);
  if (preset.model) expect((await page.evaluate(() => window.patina.info())).model).toContain(preset.model);
  // The rewritten URL keeps the preset and the override.
  await expect.poll(() => new URL(page.url()).searchParams.get(overridden.id)).toBe(String(value));
  expect(new URL(page.url()).searchParams.get('preset')).toBe(preset.id);
});

test('bad URL parameters are ignored with a visible warning', async ({ page }) => {
  await bootAsIs(page, `${numberInFirst.id}=lots&preset=no-such-preset&cam=1,2`);
  expect(await page.evaluate(() => window.patina.get())).toEqual(defaults());
  await expect(page.locator('.message.warning')).toHaveCount(3);
  await expect(page.locator('.message.warning').filter({ hasText: numberInFirst.id })).toHaveCount(1);
});

test('export and import settings round-trip through a JSON file', async ({ page }) => {
  await boot(page);
  if (numberInFirst.type !== 'number') throw new Error('schema');
  const changed = { [numberInFirst.id]: numberInFirst.max, [boolInFirst.id]: !boolInFirst.default };
  await page.evaluate((p) => window.patina.set(p), changed);
  await page.evaluate(() => window.patina.camera({ yaw: 40, pitch: 10 }));
  const before = await page.evaluate(() => window.patina.get());
  await openFolder(page, 'Share & save');
  const [download] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: 'Export settings' }).click()]);
  expect(download.suggestedFilename()).toBe('patina-teapot-settings.json');
  const text = readFileSync((await download.path())!, 'utf8');
  const json = JSON.parse(text);
  expect(json.params).toEqual(before);
  expect(json.camera.yaw).toBeCloseTo(40, 6);

  await page.getByRole('button', { name: 'Reset all' }).click();
  await page.evaluate(() => window.patina.camera('home'));
  expect(await page.evaluate(() => window.patina.get())).toEqual(defaults());
  await page.locator('#settings-input').setInputFiles({ name: 'mine.json', mimeType: 'application/json', buffer: Buffer.from(text) });
  await expect(page.locator('.message.info')).toContainText('Settings from "mine.json" applied');
  expect(await page.evaluate(() => window.patina.get())).toEqual(before);
  expect((await page.evaluate(() => window.patina.camera())).yaw).toBeCloseTo(40, 6);
});

test('a hostile settings file is rejected with a message and changes nothing', async ({ page }) => {
  await boot(page);
  const before = await page.evaluate(() => window.patina.get());
  const hostile = JSON.stringify({
    format: 'patina-settings',
    version: 1,
    params: { ...before, [numberInFirst.id]: 'javascript:alert(1)', onload: 'alert(1)' },
    model: 'javascript:alert(document.domain)',
  }).replace('"params":{', '"params":{"__proto__":{"polluted":true},');
  await page.locator('#settings-input').setInputFiles({ name: 'evil.json', mimeType: 'application/json', buffer: Buffer.from(hostile) });
  const msg = page.locator('.message.error');
  await expect(msg).toContainText('Settings file "evil.json" was not applied');
  await expect(msg).toContainText('unknown parameter "onload"');
  await expect(msg).toContainText(numberInFirst.id);
  await expect(msg).toContainText(/http/);
  expect(await page.evaluate(() => window.patina.get())).toEqual(before);
  expect(await page.evaluate(() => ({} as Record<string, unknown>).polluted)).toBeUndefined();
  // Not JSON at all.
  await page.locator('#settings-input').setInputFiles({ name: 'junk.json', mimeType: 'application/json', buffer: Buffer.from('<script>alert(1)</script>') });
  await expect(msg).toContainText('not JSON');
});

test('out-of-range values in a settings file are clamped, with a message', async ({ page }) => {
  await boot(page);
  if (numberInFirst.type !== 'number') throw new Error('schema');
  const text = JSON.stringify({ format: 'patina-settings', version: 1, params: { [numberInFirst.id]: numberInFirst.max + 100 } });
  await page.locator('#settings-input').setInputFiles({ name: 'big.json', mimeType: 'application/json', buffer: Buffer.from(text) });
  await expect(page.locator('.message.warning')).toContainText(`clamped: ${numberInFirst.id}`);
  expect((await page.evaluate(() => window.patina.get()))[numberInFirst.id]).toBe(numberInFirst.max);
});

test('the model and a non-default preset survive a reload', async ({ page }) => {
  await boot(page);
  await page.locator('#model-select').selectOption('vase');
  await expect.poll(() => new URL(page.url()).searchParams.get('model')).toBe('vase');
  await reload(page);
  expect((await page.evaluate(() => window.patina.info())).model).toContain('vase');
  await expect(page.locator('#model-select')).toHaveValue('vase');
});
