// Shared by compare.spec and sweep.spec: a bad spec makes patina.compare / patina.sweep reject
// with the reason, and the page shows the same reason.
import { expect, type Page } from '@playwright/test';

export async function expectRefused(page: Page, api: 'compare' | 'sweep', cases: readonly (readonly [spec: string, reason: string])[]): Promise<void> {
  for (const [spec, reason] of cases) {
    const message = await page.evaluate(([which, s]) => window.patina[which](s).then(() => 'resolved', (e: Error) => e.message), [api, spec] as const);
    expect(message, spec).toContain(reason);
    await expect(page.locator('#messages .message.error').last()).toContainText(reason);
  }
}
