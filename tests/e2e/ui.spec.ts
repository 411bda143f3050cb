// The control panel and toolbar, driven through the real UI (mouse and keyboard).
import { expect, test, type Page } from '@playwright/test';
import { PNG } from 'pngjs';
import { readFileSync } from 'node:fs';
import { PARAMS, defaults } from '../../src/params/schema';
import { PRESETS, presetParams } from '../../src/params/presets';
import { boot, collectErrors, waitIdle } from './util';

const DESKTOP = { width: 900, height: 640 };

async function openFolder(page: Page, title: string): Promise<void> {
  const button = page.locator('#controls button.lil-title').filter({ hasText: new RegExp(`^${title}$`) });
  if ((await button.getAttribute('aria-expanded')) !== 'true') await button.click();
  await expect(button).toHaveAttribute('aria-expanded', 'true');
}

async function reload(page: Page): Promise<void> {
  await page.reload();
  await page.waitForFunction(() => !!window.patina);
  await page.evaluate(() => window.patina.ready);
}

const groupOf = (id: string) => PARAMS.find((p) => p.id === id)!.group;

test.describe('desktop', () => {
  test.use({ viewport: DESKTOP });

  test('the panel has a folder per schema group and a labelled, explained control per parameter', async ({ page }) => {
    const errors = collectErrors(page);
    await boot(page);
    const titles = await page.locator('#controls button.lil-title').allTextContents();
    for (const group of new Set(PARAMS.map((p) => p.group))) expect(titles, group).toContain(group);
    expect(titles).toContain('Lights'); // "Light 1" … "Light 4" gathered in one folder
    for (const def of PARAMS) {
      const ctrl = page.locator(`#controls [data-param="${def.id}"]`).first();
      await expect(ctrl, def.id).toHaveCount(1);
      expect(await ctrl.getAttribute('title'), def.id).toBe(def.doc);
      expect((await ctrl.locator('.lil-name').textContent())?.startsWith(def.label), def.id).toBe(true);
      const described = await ctrl.locator('input, select').first().getAttribute('aria-describedby');
      await expect(page.locator(`[id="${described}"]`), def.id).toHaveText(def.doc);
    }
    expect(errors).toEqual([]);
  });

  test('folders remember whether they are open across a reload', async ({ page }) => {
    await boot(page);
    const group = PARAMS[PARAMS.length - 1].group; // closed by default
    const title = page.locator('#controls button.lil-title').filter({ hasText: new RegExp(`^${group}$`) });
    await expect(title).toHaveAttribute('aria-expanded', 'false');
    await title.click();
    await expect(title).toHaveAttribute('aria-expanded', 'true');
    await reload(page);
    await expect(title).toHaveAttribute('aria-expanded', 'true');
    await title.click();
    await reload(page);
    await expect(title).toHaveAttribute('aria-expanded', 'false');
  });

  test('keyboard only: Tab reaches a control, arrows change it, focus is visible, its explanation shows', async ({ page }) => {
    await boot(page);
    const target = PARAMS.find((p) => p.type === 'number' && p.group === PARAMS[0].group && !p.integer)!;
    if (target.type !== 'number') throw new Error('no number parameter');
    const input = page.locator(`#controls [data-param="${target.id}"] input`);
    let reached = false;
    for (let i = 0; i < 60 && !reached; i++) {
      await page.keyboard.press('Tab');
      reached = await input.evaluate((el) => el === document.activeElement);
    }
    expect(reached, 'Tab reaches the control').toBe(true);
    const outline = await input.evaluate((el) => getComputedStyle(el).outlineStyle + ' ' + getComputedStyle(el).outlineWidth);
    expect(outline).toMatch(/solid [1-9]/);
    const helpId = await input.getAttribute('aria-describedby');
    await expect(page.locator(`[id="${helpId}"]`)).toBeVisible();
    const before = (await page.evaluate(() => window.patina.get()))[target.id] as number;
    await page.keyboard.press('ArrowUp');
    await page.keyboard.press('ArrowUp');
    const after = (await page.evaluate(() => window.patina.get()))[target.id] as number;
    expect(after).toBeCloseTo(Math.min(target.max, before + 2 * target.step), 6);
    // Folder titles are buttons: Enter toggles them.
    const folderTitle = page.locator('#controls button.lil-title').filter({ hasText: /^Share & save$/ });
    await folderTitle.focus();
    await page.keyboard.press('Enter');
    await expect(folderTitle).toHaveAttribute('aria-expanded', 'true');
  });

  test('key H hides and shows the panel and toolbar, but not while typing in a field', async ({ page }) => {
    await boot(page);
    await expect(page.locator('#panel')).toBeVisible();
    await page.locator('#view').focus();
    await page.keyboard.press('h');
    await expect(page.locator('#panel')).toBeHidden();
    await expect(page.locator('#toolbar')).toBeHidden();
    await page.keyboard.press('H');
    await expect(page.locator('#panel')).toBeVisible();
    const color = PARAMS.find((p) => p.type === 'color' && p.group === PARAMS[0].group)!;
    await page.locator(`#controls [data-param="${color.id}"] input[type=text]`).focus();
    await page.keyboard.press('h');
    await expect(page.locator('#panel')).toBeVisible();
  });

  test('reset per group and reset all', async ({ page }) => {
    await boot(page);
    const a = PARAMS.find((p) => p.type === 'number' && p.group === PARAMS[0].group)!;
    const b = PARAMS.find((p) => p.type === 'number' && p.group !== a.group && !p.group.startsWith('Light'))!;
    if (a.type !== 'number' || b.type !== 'number') throw new Error('need numbers');
    const changed = { [a.id]: a.default === a.max ? a.min : a.max, [b.id]: b.default === b.max ? b.min : b.max };
    await page.evaluate((p) => window.patina.set(p), changed);
    await openFolder(page, a.group);
    await page.getByRole('button', { name: `Reset ${a.group}`, exact: true }).click();
    let now = await page.evaluate(() => window.patina.get());
    expect(now[a.id]).toBe(a.default);
    expect(now[b.id]).toBe(changed[b.id]);
    await page.getByRole('button', { name: 'Reset all', exact: true }).click();
    now = await page.evaluate(() => window.patina.get());
    expect(now).toEqual(defaults());
  });

  test('the preset picker lists every preset grouped by figure and applies one with its model', async ({ page }) => {
    await boot(page);
    const groups = await page.locator('#preset-select optgroup').evaluateAll((els) => els.map((e) => (e as HTMLOptGroupElement).label));
    expect(groups).toEqual([...new Set(PRESETS.map((p) => p.group))]);
    const ids = await page.locator('#preset-select optgroup option').evaluateAll((els) => els.map((e) => (e as HTMLOptionElement).value));
    expect(ids).toEqual(PRESETS.map((p) => p.id));
    const preset = PRESETS.find((p) => p.model && p.model !== 'teapot');
    expect(preset?.model, 'a preset with a model other than the default teapot').toBeTruthy();
    const model = preset!.model!;
    await page.locator('#preset-select').selectOption(preset!.id);
    // The description shows as the preset is chosen, for 8 s: check it before waiting for the model.
    await expect(page.locator('.message.info')).toContainText(preset!.label);
    await expect.poll(() => page.evaluate(() => window.patina.get())).toEqual(presetParams(preset!));
    await expect.poll(() => page.evaluate(() => window.patina.info().model)).toContain(model);
    await expect(page.locator('#model-select')).toHaveValue(model);
  });

  test('the frame monitor never asks for frames: an idle page with the panel draws none', async ({ page }) => {
    // Playwright's clock fakes timers and requestAnimationFrame: runFor(1500) fires the monitor's
    // idle repaint (after 1.1 s) and any frame 1.5 s would bring.
    await page.clock.install();
    await boot(page);
    await waitIdle(page);
    const before = await page.evaluate(() => window.patina.info().framesDrawn);
    await page.clock.runFor(1500);
    expect(await page.evaluate(() => window.patina.info().framesDrawn)).toBe(before);
    await expect(page.locator('.patina-monitor')).toContainText(/idle|on demand/);
    await expect(page.locator('.patina-monitor')).toContainText(`${before} frames`);
    // A steady stream of frames (auto-rotate) is measured in fps.
    expect(PARAMS.some((p) => p.id === 'autorotate')).toBe(true);
    await page.evaluate(() => window.patina.set({ autorotate: 90 }));
    await page.clock.runFor(1500);
    await expect(page.locator('.patina-monitor')).toContainText(/\d+ fps/);
  });

  test('Save PNG at 2× downloads twice the pixels per side, named after model and preset', async ({ page }) => {
    await boot(page);
    const preset = PRESETS.find((p) => !p.model || p.model === 'teapot')!;
    await page.locator('#preset-select').selectOption(preset.id);
    await openFolder(page, 'Share & save');
    await page.locator('#controls .lil-controller').filter({ hasText: 'PNG size' }).locator('select').selectOption({ label: '2×' });
    const [download] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: 'Save PNG' }).click()]);
    expect(download.suggestedFilename()).toBe(`patina-teapot-${preset.id}@2x.png`);
    const png = PNG.sync.read(readFileSync((await download.path())!));
    const info = await page.evaluate(() => window.patina.info());
    expect([png.width, png.height]).toEqual([info.width * 2, info.height * 2]);
  });

  test('Copy link puts the link of the current picture on the clipboard', async ({ page, context }) => {
    await context.grantPermissions(['clipboard-read', 'clipboard-write']);
    await boot(page);
    await page.evaluate(() => window.patina.set({ roughness: 0.77 }));
    await openFolder(page, 'Share & save');
    await page.getByRole('button', { name: 'Copy link' }).click();
    await expect(page.locator('.message.info')).toContainText(/Link copied|Copy this link/);
    const text = await page.evaluate(() => navigator.clipboard.readText());
    expect(text).toMatch(/^http:\/\/127\.0\.0\.1:\d+\/\?.*roughness=0\.77/);
  });
});

test.describe('phone', () => {
  test.use({ viewport: { width: 375, height: 667 }, hasTouch: true, isMobile: true });

  test('a phone-sized screen starts with the panel collapsed and it opens with a tap', async ({ page }) => {
    await boot(page);
    const title = page.locator('#controls > button.lil-title');
    await expect(title).toHaveAttribute('aria-expanded', 'false');
    await title.tap();
    await expect(title).toHaveAttribute('aria-expanded', 'true');
    const box = await page.locator('#controls').boundingBox();
    expect(box!.width).toBeLessThanOrEqual(375);
  });
});

test('a desktop-sized screen starts with the panel open', async ({ page }) => {
  await page.setViewportSize(DESKTOP);
  await boot(page);
  await expect(page.locator('#controls > button.lil-title')).toHaveAttribute('aria-expanded', 'true');
  expect(groupOf(PARAMS[0].id)).toBeTruthy();
});

test('the toolbar is one row at 1280 px; the Learn menu holds the teaching tools and opens, closes and gives the focus back from the keyboard', async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 800 });
  await boot(page, 'model=sphere');
  const tops = await page.evaluate(() =>
    [...document.querySelectorAll<HTMLElement>('#toolbar > *')].filter((e) => e.offsetParent !== null).map((e) => Math.round(e.getBoundingClientRect().top + e.getBoundingClientRect().height / 2)),
  );
  expect(Math.max(...tops) - Math.min(...tops), 'every toolbar item on one row').toBeLessThanOrEqual(4);

  const toggle = page.getByRole('button', { name: 'Learn' });
  const menu = page.getByRole('group', { name: 'Teaching tools' });
  await expect(toggle).toHaveAttribute('aria-expanded', 'false');
  await expect(menu).toBeHidden();
  await toggle.focus();
  await page.keyboard.press('Enter');
  await expect(menu).toBeVisible();
  await expect(toggle).toHaveAttribute('aria-expanded', 'true');
  for (const name of ['Noise lab', 'Inspect pixel', 'Height function', 'Compare', 'Tours']) await expect(menu.getByRole('button', { name, exact: true })).toBeVisible();
  await expect(menu.getByRole('button', { name: 'Noise lab' })).toBeFocused();
  await page.keyboard.press('Tab');
  await expect(menu.getByRole('button', { name: 'Inspect pixel' })).toBeFocused();
  await page.keyboard.press('Escape');
  await expect(menu).toBeHidden();
  await expect(toggle).toBeFocused();
  // A click elsewhere closes it too.
  await toggle.click();
  await expect(menu).toBeVisible();
  await page.mouse.click(600, 700);
  await expect(menu).toBeHidden();
  await expect(toggle).toHaveAttribute('aria-expanded', 'false');
  // A tool that gives the focus back to its button when it closes finds it: the menu opens for it.
  await toggle.click();
  await menu.getByRole('button', { name: 'Compare' }).click();
  await expect(menu).toBeHidden();
  const chooser = page.getByRole('dialog', { name: 'Compare' });
  await expect(chooser).toBeVisible();
  await page.keyboard.press('Escape');
  await expect(chooser).toHaveCount(0);
  await expect(menu.getByRole('button', { name: 'Compare' })).toBeFocused();
});
