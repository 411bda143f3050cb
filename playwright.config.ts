import { defineConfig } from '@playwright/test';
import { browserTestSettings } from './tests/e2e/chromium';

// Browser tests run against the production build (`npm run build` runs first in
// `npm run test:e2e`), served by scripts/serve.mjs, at a small canvas size because SwiftShader
// renders on the CPU.
// PATINA_TEST_PORT lets two checkouts run their browser tests at once.
const port = Number(process.env.PATINA_TEST_PORT ?? 4179);
export default defineConfig({
  testDir: 'tests/e2e',
  testMatch: '**/*.spec.ts',
  timeout: 90_000,
  expect: { timeout: 20_000 },
  fullyParallel: false,
  workers: 2,
  retries: 0,
  ...browserTestSettings(port, `node scripts/serve.mjs dist --port ${port}`),
});
