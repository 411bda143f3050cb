import { defineConfig } from '@playwright/test';
import { browserTestSettings } from './tests/e2e/chromium';

// Interop suite: the README's three.js example run with the three.js of ../shared/bench (not a
// dependency of Patina): `npm run test:interop`, run by .ci/run when that folder exists.
const port = Number(process.env.PATINA_INTEROP_PORT ?? 4183);
export default defineConfig({
  testDir: 'tests/interop',
  testMatch: '**/*.spec.ts',
  outputDir: 'test-results/interop',
  globalSetup: './tests/interop/setup.ts',
  timeout: 120_000,
  expect: { timeout: 20_000 },
  workers: 1,
  retries: 0,
  ...browserTestSettings(port, `node scripts/serve.mjs dist --port ${port}`),
});
