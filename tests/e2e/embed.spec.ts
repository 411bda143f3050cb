// Embedding: ?embed=1 and its options, and embed.html driving the iframe through postMessage
// across origins (host on http://localhost:PORT, app on http://127.0.0.1:PORT).
import { expect, test, type Frame, type Page } from '@playwright/test';
import { PNG } from 'pngjs';
import { PARAMS } from '../../src/params/schema';
import { PRESETS, presetParams } from '../../src/params/presets';
import { boot, collectErrors, screenshotPng, waitIdle } from './util';

function origins(): { app: string; host: string } {
  const app = new URL(String(test.info().project.use.baseURL));
  const host = new URL(app.href);
  host.hostname = 'localhost';
  return { app: app.origin, host: host.origin };
}

/** Opens embed.html on the host origin with the app on the other origin; returns the app frame. */
async function openHost(page: Page, extra = ''): Promise<Frame> {
  const { app, host } = origins();
  await page.goto(`${host}/embed.html?app=${encodeURIComponent(`${app}/`)}${extra}`);
  // An embed draws nothing while it is scrolled out of view (by design), and its first frame is
  // what `ready` waits for: bring it on screen, as a reader scrolling to it would.
  await page.locator('#patina').scrollIntoViewIfNeeded();
  let found: Frame | undefined;
  await expect
    .poll(() => (found = page.frames().find((f) => f.url().startsWith(app) && f.url().includes('embed=1'))) !== undefined, { timeout: 30_000 })
    .toBe(true);
  const frame = found!;
  // Poll on a timer, not on animation frames: Chromium throttles rendering in a cross-origin
  // iframe scrolled out of the 320×240 viewport, and rAF polling could then wait forever.
  await frame.waitForFunction(() => !!window.patina, undefined, { timeout: 60_000, polling: 100 });
  await frame.evaluate(() => window.patina.ready);
  return frame;
}

/**
 * Waits until every message the embed has posted to the host page so far has arrived: the frame
 * posts a marker after them (postMessage keeps the order between two windows) and the host waits for it.
 */
async function flushMessages(page: Page, frame: Frame): Promise<void> {
  await page.evaluate(() => {
    (window as unknown as { testFlushed: Promise<void> }).testFlushed = new Promise<void>((resolve) => {
      const on = (e: MessageEvent): void => {
        if (e.data !== 'patina-test-flush') return;
        window.removeEventListener('message', on);
        resolve();
      };
      window.addEventListener('message', on);
    });
  });
  await frame.evaluate(() => window.parent.postMessage('patina-test-flush', '*'));
  await page.evaluate(() => (window as unknown as { testFlushed: Promise<void> }).testFlushed);
}

type Received = { event?: string; id?: string | number | null; ok?: boolean; error?: string; result?: unknown; data?: Record<string, unknown> };
const received = (page: Page) => page.evaluate(() => window.patinaHost.received as Received[]);

const plainNumber = PARAMS.find((p) => p.type === 'number' && !p.integer && p.id === 'roughness') ?? PARAMS.find((p) => p.type === 'number')!;

test('?embed=1: no panel or toolbar, a small overlay with the preset and a link to the full app', async ({ page }) => {
  const errors = collectErrors(page);
  const preset = PRESETS[PRESETS.length - 1];
  await page.clock.install(); // fakes timers: runFor fires the URL writer's debounce if it was armed
  await boot(page, `embed=1&preset=${preset.id}`);
  await expect(page.locator('#controls')).toHaveCount(0);
  await expect(page.locator('#toolbar')).toHaveCount(0);
  await expect(page.locator('.embed-overlay')).toBeVisible();
  await expect(page.locator('.embed-preset')).toHaveText(preset.label);
  const link = page.locator('.embed-open');
  await expect(link).toHaveAttribute('target', '_blank');
  await link.hover();
  const href = new URL((await link.getAttribute('href'))!);
  expect(href.searchParams.get('embed')).toBeNull();
  expect(href.searchParams.get('preset')).toBe(preset.id);
  const box = await page.locator('.embed-overlay').boundingBox();
  expect(box!.width * box!.height).toBeLessThan(0.12 * 320 * 240);
  // The URL of an embed is left alone (no replaceState inside the iframe).
  await page.evaluate(() => window.patina.set({ roughness: 0.9 }));
  await page.clock.runFor(1500); // the full app writes the URL after at most 1 s (url-sync's maxWait)
  expect(new URL(page.url()).searchParams.get('roughness')).toBeNull();
  expect(errors).toEqual([]);
});

test('controls=0 removes all UI', async ({ page }) => {
  await boot(page, 'embed=1&controls=0');
  await expect(page.locator('.embed-overlay')).toHaveCount(0);
  await boot(page, 'controls=0');
  await expect(page.locator('#toolbar')).toHaveCount(0);
  await expect(page.locator('#controls')).toHaveCount(0);
});

test('zoom=0 leaves the mouse wheel to the page; otherwise the wheel zooms', async ({ page }) => {
  await boot(page, 'embed=1&zoom=0');
  const d0 = (await page.evaluate(() => window.patina.camera())).distance;
  // A listener on window sees the wheel event after the canvas's own handler has run.
  await page.evaluate(() => window.addEventListener('wheel', () => document.body.setAttribute('data-test-wheel', 'seen'), { once: true }));
  await page.mouse.move(160, 120);
  await page.mouse.wheel(0, 400);
  await expect(page.locator('body')).toHaveAttribute('data-test-wheel', 'seen');
  expect((await page.evaluate(() => window.patina.camera())).distance).toBe(d0);
  await boot(page, 'embed=1');
  await page.mouse.move(160, 120);
  await page.mouse.wheel(0, 400);
  await expect.poll(async () => (await page.evaluate(() => window.patina.camera())).distance).toBeGreaterThan(d0);
});

test('autorotate=<deg/s> turns the camera', async ({ page }) => {
  await boot(page, 'embed=1&autorotate=90');
  const y0 = (await page.evaluate(() => window.patina.camera())).yaw;
  await expect.poll(async () => Math.abs((await page.evaluate(() => window.patina.camera())).yaw - y0)).toBeGreaterThan(5);
});

test('bg=<hex> colours the background; bg=transparent lets the page show through', async ({ page }) => {
  await boot(page, 'embed=1&bg=2040a0');
  let png = await screenshotPng(page);
  expect([...png.data.subarray(0, 4)]).toEqual([0x20, 0x40, 0xa0, 255]);
  await boot(page, 'embed=1&bg=transparent');
  png = await screenshotPng(page);
  expect(png.data[3]).toBe(0); // corner: transparent
  const centre = (Math.floor(png.height / 2) * png.width + Math.floor(png.width / 2)) * 4;
  expect(png.data[centre + 3]).toBe(255); // the model: opaque
  expect(await page.evaluate(() => getComputedStyle(document.body).backgroundColor)).toBe('rgba(0, 0, 0, 0)');
  expect(await page.evaluate(() => window.patina.info().lastError)).toBeNull();
});

test('embed.html drives the iframe across origins: set, preset, camera, load, screenshot, events', async ({ page }) => {
  const errors = collectErrors(page);
  const frame = await openHost(page);
  const { app } = origins();
  expect(new URL(page.url()).origin).not.toBe(app);
  await expect(page.locator('#status')).toContainText('ready');
  const ready = (await received(page)).find((m) => m.event === 'ready')!;
  expect(ready.data!.version).toBe(1);
  expect((ready.data!.presets as unknown[]).length).toBe(PRESETS.length);

  // set → the iframe changes, a reply and a change event come back.
  await page.getByRole('button', { name: 'Rough (roughness 0.8)' }).click();
  await expect.poll(async () => (await frame.evaluate(() => window.patina.get())).roughness).toBe(0.8);
  await expect.poll(async () => (await received(page)).some((m) => m.event === 'change' && (m.data!.params as Record<string, unknown>).roughness === 0.8)).toBe(true);
  expect((await received(page)).some((m) => m.ok === true && typeof m.id === 'string')).toBe(true);

  // preset
  const preset = PRESETS.find((p) => !p.model || p.model === 'teapot') ?? PRESETS[0];
  await page.locator('#preset').selectOption(preset.id);
  await page.getByRole('button', { name: 'Apply preset' }).click();
  await expect.poll(() => frame.evaluate(() => window.patina.get())).toEqual(presetParams(preset));
  await expect(frame.locator('.embed-preset')).toHaveText(preset.label);

  // camera
  const yaw0 = (await frame.evaluate(() => window.patina.camera())).yaw;
  await page.getByRole('button', { name: 'Turn camera 30°' }).click();
  await expect.poll(async () => (await frame.evaluate(() => window.patina.camera())).yaw).toBeCloseTo(yaw0 + 30, 3);

  // load → a load event
  await page.locator('#model').selectOption('vase');
  await page.getByRole('button', { name: 'Load model' }).click();
  await expect.poll(async () => (await received(page)).some((m) => m.event === 'load' && m.data!.model === 'vase')).toBe(true);
  expect((await frame.evaluate(() => window.patina.info())).model).toContain('vase');

  // screenshot → a PNG data URL of the canvas size
  await page.getByRole('button', { name: 'Screenshot' }).click();
  await expect(page.locator('#shot')).toBeVisible();
  const src = await page.locator('#shot').getAttribute('src');
  expect(src).toMatch(/^data:image\/png;base64,/);
  const png = PNG.sync.read(Buffer.from(src!.split(',')[1], 'base64'));
  const info = await frame.evaluate(() => window.patina.info());
  expect([png.width, png.height]).toEqual([info.width, info.height]);

  // get
  await page.getByRole('button', { name: 'Get state' }).click();
  await expect(page.locator('#state')).toContainText('"model": "vase"');

  // An out-of-range set is an error reply, not a clamp, and changes nothing.
  const before = await frame.evaluate(() => window.patina.get());
  await page.getByRole('button', { name: 'Send an invalid request' }).click();
  await expect.poll(async () => (await received(page)).some((m) => m.ok === false && /out of range/.test(m.error ?? ''))).toBe(true);
  expect(await frame.evaluate(() => window.patina.get())).toEqual(before);
  await expect(page.locator('#log li.error').first()).toBeVisible();
  expect(errors).toEqual([]);
});

test('malformed messages get error replies and change nothing', async ({ page }) => {
  const frame = await openHost(page);
  const before = await frame.evaluate(() => window.patina.get());
  const bad: unknown[] = [
    'roughness=1',
    { api: 'patina', version: 1, id: 'b1', type: 'set', params: { roughness: 'high' } },
    { api: 'patina', version: 1, id: 'b2', type: 'set', params: { notAParameter: 1 } },
    { api: 'patina', version: 1, id: 'b3', type: 'set', params: { [plainNumber.id]: 1e9 } },
    { api: 'patina', version: 1, id: 'b4', type: 'eval', code: 'document.body.remove()' },
    { api: 'patina', version: 2, id: 'b5', type: 'get' },
    { api: 'patina', version: 1, id: 'b6', type: 'get', extra: true },
    { api: 'patina', version: 1, id: 'b7', type: 'load', url: 'javascript:alert(1)' },
    { api: 'patina', version: 1, id: 'b8', type: 'screenshot', scale: 64 },
    { api: 'patina', version: 1, id: 'b9', type: 'camera', camera: { pitch: 400 } },
  ];
  await page.evaluate((msgs) => msgs.forEach((m) => window.patinaHost.client.sendRaw(m)), bad);
  await expect.poll(async () => (await received(page)).filter((m) => m.ok === false).length).toBe(bad.length);
  const replies = (await received(page)).filter((m) => m.ok === false);
  expect(replies.map((r) => r.id).sort()).toEqual([null, 'b1', 'b2', 'b3', 'b4', 'b5', 'b6', 'b7', 'b8', 'b9'].sort((a, b) => String(a).localeCompare(String(b))));
  for (const r of replies) expect(r.error!.length).toBeGreaterThan(5);
  expect(await frame.evaluate(() => window.patina.get())).toEqual(before);
  expect(await frame.evaluate(() => window.patinaEmbed!.stats.invalid)).toBe(bad.length);
  expect((await frame.evaluate(() => window.patina.info())).model).toContain('teapot');
});

test('messages from a non-allowed origin, or not from the parent window, are refused', async ({ page }) => {
  // allowOrigin names some other site: the real parent (localhost) is not allowed.
  const frame = await openHost(page, '&allowOrigin=https://example.com');
  await flushMessages(page, frame);
  expect((await received(page)).some((m) => m.event === 'ready')).toBe(false);
  const before = await frame.evaluate(() => window.patina.get());
  await page.evaluate(() => window.patinaHost.client.sendRaw({ api: 'patina', version: 1, id: 'x1', type: 'set', params: { roughness: 0.95 } }));
  await expect.poll(() => frame.evaluate(() => window.patinaEmbed!.stats.refused)).toBeGreaterThan(0);
  await flushMessages(page, frame);
  expect(await received(page)).toEqual([]);
  expect(await frame.evaluate(() => window.patina.get())).toEqual(before);

  // A message the embed posts to itself (not from the parent) is ignored even on a valid origin.
  const frame2 = await openHost(page);
  const refused = await frame2.evaluate(() => window.patinaEmbed!.stats.refused);
  await frame2.evaluate(() => window.postMessage({ api: 'patina', version: 1, id: 's1', type: 'set', params: { roughness: 0.95 } }, '*'));
  await expect.poll(() => frame2.evaluate(() => window.patinaEmbed!.stats.refused)).toBe(refused + 1);
  expect((await frame2.evaluate(() => window.patina.get())).roughness).not.toBe(0.95);
});

test('allowOrigin listing the parent lets it in', async ({ page }) => {
  const { host } = origins();
  const frame = await openHost(page, `&allowOrigin=${encodeURIComponent(`https://example.com,${host}`)}`);
  await expect(page.locator('#status')).toContainText('ready');
  await page.getByRole('button', { name: 'Polished (roughness 0.1)' }).click();
  await expect.poll(async () => (await frame.evaluate(() => window.patina.get())).roughness).toBe(0.1);
});

test('an idle embed renders no frames', async ({ page }) => {
  await page.clock.install(); // the whole context, the iframe too: runFor fires what 2 s would
  const frame = await openHost(page);
  await expect(page.locator('#status')).toContainText('ready');
  await waitIdle(frame);
  const before = await frame.evaluate(() => window.patina.info().framesDrawn);
  await page.clock.runFor(2000);
  expect(await frame.evaluate(() => window.patina.info().framesDrawn)).toBe(before);
  // …and draws again when asked to change.
  await page.getByRole('button', { name: 'Polished (roughness 0.1)' }).click();
  await expect.poll(() => frame.evaluate(() => window.patina.info().framesDrawn)).toBeGreaterThan(before);
});

test('the export request answers only a host that allowOrigin= names', async ({ page }) => {
  const { host } = origins();
  // Embedded by the host, but not named: refused with the reason.
  const frame = await openHost(page);
  await expect(page.locator('#status')).toContainText('ready');
  const refused = await page.evaluate(() => window.patinaHost.client.request('export', { size: 512 }).then(() => 'answered', (e: Error) => e.message));
  expect(refused).toMatch(/export is off .*allowOrigin=/);
  expect(await frame.evaluate(() => window.patina.info().lastExport)).toBeNull();
  // Named: the GLB arrives as a Blob.
  const named = await openHost(page, `&allowOrigin=${encodeURIComponent(host)}`);
  await expect(page.locator('#status')).toContainText('ready');
  await waitIdle(named);
  const got = await page.evaluate(async () => {
    const r = (await window.patinaHost.client.request('export', { size: 512 })) as { glb: Blob; bytes: number; size: number };
    const magic = new TextDecoder().decode(new Uint8Array(await r.glb.arrayBuffer()).subarray(0, 4));
    return { isBlob: r.glb instanceof Blob, bytes: r.bytes, blobBytes: r.glb.size, size: r.size, magic };
  });
  expect(got).toEqual({ isBlob: true, bytes: got.blobBytes, blobBytes: expect.any(Number), size: 512, magic: 'glTF' });
  expect(got.bytes).toBeGreaterThan(10_000);
  // A size the page does not make is refused before anything runs.
  const bad = await page.evaluate(() => window.patinaHost.client.request('export', { size: 333 }).then(() => 'answered', (e: Error) => e.message));
  expect(bad).toMatch(/size must be one of 512, 1024, 2048, 4096/);
});
