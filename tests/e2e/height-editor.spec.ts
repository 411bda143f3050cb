// The live height function (README "Live height function"): patina.setHeight, ?height=, the embed
// request and the editor panel. Each picture is compared with the built-in it should equal.
import { expect, test } from '@playwright/test';
import AxeBuilder from '@axe-core/playwright';
import { boot, collectErrors, diffFraction, openLearnMenu, screenshotPng, waitIdle } from './util';
import { FBM_AS_TEXT, HEIGHT_SNIPPETS } from '../../src/ui/height-snippets';
import { encodeHeightParam } from '../../src/params/height-source';

const BUMPED = 'model=sphere&bumpOn=1';
const ZERO = 'float height(vec3 p) {\n  return 0.0;\n}';
/** An undeclared name on line 3 of the user's source. */
const BROKEN = 'float height(vec3 p) {\n  float x = fbm(p);\n  return x + notDeclared;\n}';

test('the built-in fBm written as text gives the built-in picture, and drives the height view', async ({ page }) => {
  await boot(page, BUMPED);
  const builtIn = await screenshotPng(page);
  const result = await page.evaluate((s) => window.patina.setHeight(s), FBM_AS_TEXT);
  expect(result).toEqual({ ok: true, errors: [] });
  expect(await page.evaluate(() => window.patina.height())).toBe(FBM_AS_TEXT);
  const asText = await screenshotPng(page);
  // Central differences instead of the analytic gradient: a few pixels round differently.
  expect(diffFraction(asText, builtIn)).toBeLessThan(0.002);
  // The same in the normal view, where the bump is plain to see; and another height gives another picture there.
  await page.evaluate(() => window.patina.set({ debugView: 'normal' }));
  const normalsAsText = await screenshotPng(page);
  await page.evaluate(() => window.patina.setHeight(null));
  expect(diffFraction(normalsAsText, await screenshotPng(page))).toBeLessThan(0.005);
  await page.evaluate(() => window.patina.setHeight('float height(vec3 p) {\n  return turbulence(p * 2.0) - 0.2;\n}'));
  expect(diffFraction(await screenshotPng(page), normalsAsText)).toBeGreaterThan(0.05);

  // The debug view of the height shows the user's function too.
  await page.evaluate(() => window.patina.set({ debugView: 'height' }));
  const heightView = await screenshotPng(page);
  await page.evaluate(() => window.patina.setHeight(null));
  expect(await page.evaluate(() => window.patina.height())).toBeNull();
  expect(diffFraction(await screenshotPng(page), heightView)).toBeGreaterThan(0.05);
});

test('return 0.0 gives the unbumped picture', async ({ page }) => {
  for (const view of ['final', 'normal'] as const) {
    await boot(page, `${BUMPED}&debugView=${view}`);
    const bumped = await screenshotPng(page);
    expect((await page.evaluate((s) => window.patina.setHeight(s), ZERO)).ok).toBe(true);
    const flat = await screenshotPng(page);
    await page.evaluate(() => window.patina.setHeight(null));
    await page.evaluate(() => window.patina.set({ bumpOn: false }));
    const off = await screenshotPng(page);
    expect(diffFraction(flat, off), view).toBeLessThan(0.0005);
    if (view === 'normal') expect(diffFraction(bumped, off)).toBeGreaterThan(0.01);
  }
});

test('a compile error names the user line and keeps the last picture; escapes are refused', async ({ page }) => {
  const errors = collectErrors(page);
  await boot(page, BUMPED);
  await page.evaluate((s) => window.patina.setHeight(s), HEIGHT_SNIPPETS.find((s) => s.id === 'cracks')!.source);
  const good = await screenshotPng(page);
  const failed = await page.evaluate((s) => window.patina.setHeight(s), BROKEN);
  expect(failed.ok).toBe(false);
  expect(failed.errors.length).toBeGreaterThan(0);
  expect(failed.errors[0].line).toBe(3);
  expect(failed.errors[0].message).toMatch(/notDeclared/);
  expect(diffFraction(await screenshotPng(page), good)).toBe(0);
  expect(await page.evaluate(() => window.patina.height())).toMatch(/crack/);
  // No page-wide shader error: the broken source never replaced the good one.
  expect((await page.evaluate(() => window.patina.info())).lastError).toBeNull();

  const escapes = [
    'float height(vec3 p) {\n  return 0.0;\n}\nuniform float u_bumpStrength;',
    '#define X 1\nfloat height(vec3 p) { return 0.0; }',
    'float height(vec3 p) {\n  fragColor = vec4(1.0);\n  return 0.0;\n}',
  ];
  const lines = [];
  for (const source of escapes) {
    const r = await page.evaluate((s) => window.patina.setHeight(s), source);
    expect(r.ok).toBe(false);
    lines.push(r.errors[0].line);
  }
  expect(lines).toEqual([4, 1, 2]);
  expect(diffFraction(await screenshotPng(page), good)).toBe(0);
  expect(errors).toEqual([]);
});

test('old height sources leave the program cache: five edits keep it bounded, and the picture stays right', async ({ page }) => {
  const errors = collectErrors(page);
  await boot(page, BUMPED);
  const programs = (): Promise<number> => page.evaluate(() => window.patina.info().programs);
  const source = (k: number): string => `float height(vec3 p) {\n  return turbulence(p * ${k + 1}.0) - 0.2;\n}`;
  const builtIn = await programs();
  expect((await page.evaluate((s) => window.patina.setHeight(s), source(0))).ok).toBe(true);
  await waitIdle(page);
  const first = await screenshotPng(page);
  const oneSource = (await programs()) - builtIn; // the variants one live source needs
  expect(oneSource).toBeGreaterThan(0);
  for (let k = 1; k < 5; k++) {
    expect((await page.evaluate((s) => window.patina.setHeight(s), source(k))).ok).toBe(true);
    await waitIdle(page);
    expect(await programs(), `after source ${k + 1}`).toBe(builtIn + oneSource);
  }
  // A source that fails to compile leaves nothing behind either, and the live one stays drawn.
  const live = await screenshotPng(page);
  expect((await page.evaluate((s) => window.patina.setHeight(s), BROKEN)).ok).toBe(false);
  expect(await programs()).toBe(builtIn + oneSource);
  expect(diffFraction(await screenshotPng(page), live)).toBe(0);
  // The first source again compiles afresh and gives its picture; the built-in is kept throughout.
  expect((await page.evaluate((s) => window.patina.setHeight(s), source(0))).ok).toBe(true);
  await waitIdle(page);
  expect(diffFraction(await screenshotPng(page), first)).toBe(0);
  await page.evaluate(() => window.patina.setHeight(null));
  await waitIdle(page);
  expect(await programs()).toBe(builtIn);
  expect(errors).toEqual([]);
});

test('?height= carries the source, and the link written back decodes to it', async ({ page }) => {
  const source = HEIGHT_SNIPPETS.find((s) => s.id === 'corrosion')!.source;
  await boot(page, `${BUMPED}&debugView=normal&height=${encodeHeightParam(source)}`);
  expect(await page.evaluate(() => window.patina.height())).toBe(source);
  const fromLink = await screenshotPng(page);
  await page.evaluate((s) => window.patina.setHeight(s), ZERO);
  expect(diffFraction(await screenshotPng(page), fromLink)).toBeGreaterThan(0.01);
  await page.evaluate((s) => window.patina.setHeight(s), source);
  expect(diffFraction(await screenshotPng(page), fromLink)).toBe(0);
  // The address bar follows (URL sync, 300 ms debounce).
  await expect.poll(() => page.evaluate(() => new URL(location.href).searchParams.get('height'))).toBe(encodeHeightParam(source));
  await page.evaluate(() => window.patina.setHeight(null));
  await expect.poll(() => page.evaluate(() => new URL(location.href).searchParams.has('height'))).toBe(false);
});

test('a ?height= that does not pass its checks is ignored with a warning', async ({ page }) => {
  await boot(page, `${BUMPED}&height=${encodeHeightParam('#version 300 es\nfloat height(vec3 p) { return 0.0; }')}`);
  expect(await page.evaluate(() => window.patina.height())).toBeNull();
  await expect(page.locator('.message.warning')).toContainText(/height=.*line 1/);
});

test('the editor panel: keyboard, snippets, inline errors at the user line, axe', async ({ page }) => {
  await boot(page, BUMPED);
  const button = page.locator('#height-editor-button');
  await openLearnMenu(page);
  await button.focus();
  await page.keyboard.press('Enter');
  const panel = page.locator('#height-editor');
  await expect(panel).toBeVisible();
  const editor = panel.locator('.cm-content');
  await expect(editor).toBeVisible();

  // A snippet by keyboard: the select, then Apply.
  await panel.getByLabel('Snippet').selectOption('fbm');
  await expect(editor).toContainText('The built-in fBm');
  await panel.getByRole('button', { name: 'Apply' }).click();
  await expect.poll(() => page.evaluate(() => window.patina.height())).toContain('The built-in fBm');
  await waitIdle(page);
  const good = await screenshotPng(page);

  // Typing in the editor, Ctrl-Enter applies; the error is a lint diagnostic on the user's line.
  await editor.click();
  await page.keyboard.press('ControlOrMeta+End');
  await page.keyboard.press('ArrowUp');
  await page.keyboard.press('ArrowUp'); // the "return sum;" line (11; the text ends with a newline)
  await page.keyboard.press('End');
  await page.keyboard.press('ArrowLeft');
  await page.keyboard.type(' + oops'); // return sum + oops;
  await page.keyboard.press('ControlOrMeta+Enter');
  const status = panel.locator('[role="status"]');
  await expect(status).toContainText(/line 11/);
  const marked = panel.locator('.cm-lintRange-error');
  await expect(marked.first()).toBeVisible();
  // Every diagnostic is on line 11.
  expect(await panel.locator('.cm-line').nth(10).locator('.cm-lintRange-error').count()).toBe(await marked.count());
  expect(diffFraction(await screenshotPng(page), good)).toBe(0);

  const results = await new AxeBuilder({ page }).include('#height-editor').analyze();
  expect(results.violations.filter((v) => v.impact === 'serious' || v.impact === 'critical')).toEqual([]);

  // Built-in: back to the schema's fractal; Escape closes the panel and focus returns to its button.
  await panel.getByRole('button', { name: 'Use the built-in height' }).click();
  await expect.poll(() => page.evaluate(() => window.patina.height())).toBeNull();
  await panel.getByRole('button', { name: 'Close' }).focus();
  await page.keyboard.press('Escape');
  await expect(panel).toBeHidden();
  await expect(button).toBeFocused();
});

test('the embed request sets the height function and answers with its errors', async ({ page }) => {
  // The bridge runs inside an iframe: a host page on the app's origin frames it and posts to it.
  await page.goto('./models/index.json');
  await page.setContent(`<iframe id="f" src="${new URL(page.url()).origin}/?${BUMPED}&embed=1" width="320" height="240"></iframe>`);
  const frame = page.frameLocator('#f');
  await expect(frame.locator('canvas')).toBeVisible();
  const handle = page.frames().find((f) => f.url().includes('embed=1'))!;
  await handle.waitForFunction(() => !!window.patina, undefined, { polling: 100, timeout: 60_000 });
  await handle.evaluate(() => window.patina.ready);
  const ask = (source: unknown): Promise<unknown> =>
    page.evaluate(
      (src) =>
        new Promise((resolve) => {
          const id = `h${Math.random()}`;
          addEventListener('message', function on(e) {
            if (e.data?.id !== id) return;
            removeEventListener('message', on);
            resolve(e.data);
          });
          (document.getElementById('f') as HTMLIFrameElement).contentWindow!.postMessage({ api: 'patina', version: 1, id, type: 'height', source: src }, '*');
        }),
      source,
    );
  const ok = (await ask(ZERO)) as { ok: boolean; result: { ok: boolean } };
  expect(ok.ok).toBe(true);
  expect(ok.result).toEqual({ ok: true, errors: [] });
  expect(await handle.evaluate(() => window.patina.height())).toBe(ZERO);
  const bad = (await ask(BROKEN)) as { result: { ok: boolean; errors: { line: number }[] } };
  expect(bad.result.ok).toBe(false);
  expect(bad.result.errors[0].line).toBe(3);
  const tooBig = (await ask(`float height(vec3 p) { return 0.0; }${' '.repeat(9000)}`)) as { ok: boolean; error: string };
  expect(tooBig.ok).toBe(false);
  expect(tooBig.error).toMatch(/8192 bytes/);
  const notText = (await ask({ code: 'alert(1)' })) as { ok: boolean };
  expect(notText.ok).toBe(false);
  expect(await handle.evaluate(() => window.patina.height())).toBe(ZERO);
});
