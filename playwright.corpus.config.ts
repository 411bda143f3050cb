import { defineConfig } from '@playwright/test';
import { chromiumArgs, chromiumPath } from './tests/e2e/chromium';

// Conformance suite over ../shared/corpus (third-party glTF files; not part of the repo):
// `npm run test:corpus`. The production build is served with the corpus mounted at /corpus/.
// One page per kind of file (valid / edge / invalid), each loading its files one after another,
// because booting a page per file is too slow on SwiftShader. See README "Conformance".
const port = 4181;
export default defineConfig({
  testDir: 'tests/corpus',
  testMatch: '**/*.spec.ts',
  outputDir: 'test-results/corpus',
  globalSetup: './tests/corpus/setup.ts',
  globalTeardown: './tests/corpus/summary.ts',
  timeout: 300_000,
  expect: { timeout: 20_000 },
  fullyParallel: true,
  workers: 2,
  retries: 0,
  reporter: [['list']],
  use: {
    baseURL: `http://127.0.0.1:${port}/`,
    viewport: { width: 320, height: 240 },
    deviceScaleFactor: 1,
    launchOptions: { executablePath: chromiumPath, args: chromiumArgs },
  },
  webServer: {
    command: `node scripts/serve.mjs dist --port ${port} --mount /corpus/=../shared/corpus`,
    url: `http://127.0.0.1:${port}/`,
    reuseExistingServer: !process.env.CI,
    timeout: 60_000,
  },
});
