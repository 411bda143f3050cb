// Accessibility: axe-core finds no serious or critical violations on the full app (desktop with
// the panel open and every folder expanded, and phone size), on an embed, on embed.html, and on
// the animation timeline.
import { expect, test, type Page } from '@playwright/test';
import AxeBuilder from '@axe-core/playwright';
import { boot, waitIdle } from './util';
import { animatedBoxDocument } from './anim-fixtures';
import { glb } from './fixtures';

async function seriousViolations(page: Page): Promise<string[]> {
  const results = await new AxeBuilder({ page }).analyze();
  return results.violations
    .filter((v) => v.impact === 'serious' || v.impact === 'critical')
    .map((v) => `${v.impact} ${v.id}: ${v.help} — ${v.nodes.slice(0, 3).map((n) => n.target.join(' ')).join(' | ')}`);
}

test('the full app on a desktop, every folder open and explanations shown', async ({ page }) => {
  await page.setViewportSize({ width: 1024, height: 768 });
  await boot(page);
  await page.locator('#controls').evaluate(() => {
    for (const b of document.querySelectorAll<HTMLButtonElement>('#controls .lil-title[aria-expanded="false"]')) b.click();
  });
  await page.locator('#controls .lil-controller').filter({ hasText: 'Show explanations' }).locator('input').check();
  await page.evaluate(() => window.patina.set({}));
  await waitIdle(page);
  expect(await seriousViolations(page)).toEqual([]);
});

test('the full app at phone size', async ({ page }) => {
  await page.setViewportSize({ width: 375, height: 667 });
  await boot(page);
  expect(await seriousViolations(page)).toEqual([]);
});

test('an embed (?embed=1)', async ({ page }) => {
  await boot(page, 'embed=1&preset=default');
  expect(await seriousViolations(page)).toEqual([]);
});

test('the example host page embed.html, with its iframe', async ({ page }) => {
  await page.setViewportSize({ width: 1024, height: 768 });
  await page.goto('./embed.html');
  await expect(page.locator('#status')).toContainText('ready', { timeout: 60_000 });
  await page.getByRole('button', { name: 'Get state' }).click();
  await expect(page.locator('#state')).toBeVisible();
  expect(await seriousViolations(page)).toEqual([]);
});

test('the animation timeline of an animated model', async ({ page }) => {
  await page.setViewportSize({ width: 1024, height: 768 });
  await boot(page, 't=0.5');
  const bytes = [...(await glb(animatedBoxDocument()))];
  await page.evaluate((b) => window.patina.load([{ name: 'box.glb', bytes: new Uint8Array(b) }]), bytes);
  await expect(page.locator('#timeline')).toBeVisible();
  await waitIdle(page);
  expect(await seriousViolations(page)).toEqual([]);
  // Reachable by keyboard: Tab lands on its controls in order.
  await page.locator('#timeline-play').focus();
  await page.keyboard.press('Enter');
  expect(await page.evaluate(() => window.patina.get().play)).toBe(true);
  await page.keyboard.press('Tab');
  await expect(page.locator('#timeline-clip')).toBeFocused();
  await page.keyboard.press('Tab');
  await expect(page.locator('#timeline-scrub')).toBeFocused();
});
