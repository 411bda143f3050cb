// Guided tours: a step's link applies its preset and points at its control; the task's check
// turns ✓ when the store meets it (through the panel's own control and through "Show me"); the
// step links move in the page; keyboard and axe.

import { expect, test } from '@playwright/test';
import { boot, collectErrors, openLearnMenu, waitIdle } from './util';
import { seriousViolationsIn } from './axe-util';

test('a tour step link sets its preset and the check turns ✓ when the threshold is lowered', async ({ page }) => {
  const errors = collectErrors(page);
  await page.setViewportSize({ width: 900, height: 700 });
  await boot(page, 'tour=3&step=3');
  const panel = page.locator('#tour-panel');
  await expect(panel.locator('.tour-step-title')).toHaveText('Scratches from a low threshold');
  await expect(page.locator('#preset-select')).toHaveValue('fig17b');
  await expect.poll(() => page.evaluate(() => window.patina.get().bumpThreshold)).toBe(0.3);
  await expect(page.locator('#panel [data-param="bumpThreshold"]')).toHaveClass(/tour-focus/);
  await expect(page.locator('#panel [data-param="bumpThreshold"]')).toBeVisible();
  await expect(panel).toHaveAttribute('data-done', 'false');
  await expect(panel.locator('.tour-check')).toHaveText('○');
  await expect(panel.locator('blockquote[lang="pt"]')).toContainText('arranhões');

  // Not yet: 0.2 is still above the task's 0.1.
  await page.evaluate(() => window.patina.set({ bumpThreshold: 0.2 }));
  await expect(panel).toHaveAttribute('data-done', 'false');
  // Through the panel's own control, as a learner would.
  const field = page.locator('#panel [data-param="bumpThreshold"] input').last();
  await field.fill('0.08');
  await field.press('Enter');
  await expect(panel).toHaveAttribute('data-done', 'true');
  await expect(panel.locator('.tour-check')).toHaveText('✓');
  await expect(panel.getByRole('status')).toHaveText(/Done/);
  // And back up: the check follows the store.
  await page.evaluate(() => window.patina.set({ bumpThreshold: 0.3 }));
  await expect(panel).toHaveAttribute('data-done', 'false');
  await waitIdle(page);
  expect(errors).toEqual([]);
});

test('step links move through the tour in the page; Show me meets the task; the address bar carries the step', async ({ page }) => {
  await page.setViewportSize({ width: 900, height: 700 });
  await boot(page, 'tour=2&step=1');
  const panel = page.locator('#tour-panel');
  await expect(panel.locator('.tour-step-title')).toHaveText('Phong against PBR');
  await expect(page.locator('#preset-select')).toHaveValue('fig12-phong');
  await expect(panel.getByRole('link', { name: 'Next →' })).toHaveAttribute('href', '?tour=2&step=2');

  await panel.getByRole('button', { name: 'Show me' }).click();
  await expect(panel).toHaveAttribute('data-done', 'true');
  expect(await page.evaluate(() => window.patina.get().shading)).toBe('pbr');

  await panel.getByRole('link', { name: 'Next →' }).focus();
  await page.keyboard.press('Enter');
  await expect(panel.locator('.tour-step-title')).toHaveText('Roughness: microfacets');
  await expect(page.locator('#preset-select')).toHaveValue('fig11-pbr');
  await expect.poll(() => page.evaluate(() => window.patina.get().roughness)).toBe(0.2);
  await expect(panel).toHaveAttribute('data-done', 'false');
  await expect(page).toHaveURL(/[?&]tour=2&step=2/);
  await expect(page.locator('#panel [data-param="roughness"]')).toHaveClass(/tour-focus/);
  expect(await page.evaluate(() => window.patina.info().model)).toMatch(/earring/i);
  await page.evaluate(() => window.patina.set({ roughness: 0.9 }));
  await expect(panel).toHaveAttribute('data-done', 'true');

  await panel.getByRole('link', { name: 'All tours' }).click();
  await expect(panel.getByRole('link', { name: /Chapter 1/ })).toBeVisible();
  await expect(page).not.toHaveURL(/[?&]tour=/);
});

test('the Tours button lists the tours; axe finds no serious violation in the tour panel', async ({ page }) => {
  await page.setViewportSize({ width: 900, height: 700 });
  await boot(page);
  const button = page.locator('#tour-open');
  await openLearnMenu(page);
  await button.focus();
  await page.keyboard.press('Enter');
  const panel = page.locator('#tour-panel');
  await expect(panel.getByRole('link', { name: /Chapter 1/ })).toBeFocused();
  await expect(button).toHaveAttribute('aria-pressed', 'true');
  await panel.getByRole('link', { name: /Chapter 1/ }).click();
  await expect(panel.locator('.tour-step-title')).toHaveText('Octaves: detail on detail');
  await expect(page.locator('#preset-select')).toHaveValue('marble-vase');
  await waitIdle(page);
  expect(await seriousViolationsIn(page, '#tour-panel', '#toolbar')).toEqual([]);
  await panel.getByRole('button', { name: 'Close the tour' }).click();
  await expect(panel).toHaveCount(0);
  await expect(button).toHaveAttribute('aria-pressed', 'false');
  await expect(button).toBeFocused();
});

test('the tour and lab panels open under the toolbar, however many rows it wraps to', async ({ page }) => {
  await page.setViewportSize({ width: 800, height: 600 });
  await boot(page, 'tour=1&step=1&lab=1');
  const toolbar = (await page.locator('#toolbar').boundingBox())!;
  expect(toolbar.height).toBeGreaterThan(60); // more than one row at this width
  for (const id of ['#tour-panel', '#lab-panel']) {
    await expect(page.locator(id)).toBeVisible();
    expect((await page.locator(id).boundingBox())!.y, id).toBeGreaterThanOrEqual(toolbar.y + toolbar.height);
  }
});
