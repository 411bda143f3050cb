import { defineConfig } from '@playwright/test';
import { browserTestSettings } from './tests/e2e/chromium';

// Conformance suite over ../shared/corpus (third-party glTF files; not part of the repo):
// `npm run test:corpus`. The production build is served with the corpus mounted at /corpus/.
// One page per kind of file (valid / edge / invalid), each loading its files one after another,
// because booting a page per file is too slow on SwiftShader. See README "Conformance".
const port = Number(process.env.PATINA_CORPUS_PORT ?? 4181);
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
  ...browserTestSettings(port, `node scripts/serve.mjs dist --port ${port} --mount /corpus/=../shared/corpus`),
});
