// The first-paint budget (issue 8): the module scripts and modulepreloads dist/index.html loads
// stay within 100 kB gzip. Runs on the production build, after `npm run build` in test:e2e
// (plain node:test, no browser), so CI fails when a change breaks the budget.

import assert from 'node:assert/strict';
import { test } from 'node:test';
import { readFileSync } from 'node:fs';
import { BUDGET_GZIP_BYTES, formatTable, measure, pageScripts } from '../../scripts/size.mjs';

test('first-paint JavaScript is within the gzip budget', () => {
  const sizes = measure();
  assert.ok(sizes.rows.some((r) => r.firstPaint && /\/main-[^/]*\.js$/.test(r.file)), 'index.html loads the main chunk');
  assert.ok(sizes.firstPaintGzip <= BUDGET_GZIP_BYTES, formatTable(sizes));
});

test('first paint counts module scripts and modulepreloads, not other tags', () => {
  const html = `
    <script type="module" crossorigin src="./assets/main-abc.js"></script>
    <link rel="modulepreload" crossorigin href="./assets/shared-def.js">
    <link rel="stylesheet" href="./assets/main-xyz.css">
    <script src="./assets/classic.js"></script>
    <script type="module" src="https://cdn.example/remote.js"></script>`;
  assert.deepEqual(pageScripts(html), ['assets/main-abc.js', 'assets/shared-def.js']);
});

test('three.js (only the interop suite runs it, from ../shared/bench) is in no built chunk', () => {
  // three's module build registers itself as window.__THREE__ and names its classes in messages.
  const withThree = measure().rows.filter((r) => /__THREE__|THREE\.WebGLRenderer/.test(readFileSync(new URL(`../../dist/${r.file}`, import.meta.url), 'latin1')));
  assert.deepEqual(withThree.map((r) => r.file), []);
});
