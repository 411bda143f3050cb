// Conformance against real third-party files (../shared/corpus: Khronos sample models and the
// glTF-Validator test suite). One page per kind; for every file: show the bundled robot, then
// load the corpus file through window.patina.load() and classify what the user would see:
//
//   rendered         the promise resolved, state "ready", triangles > 0, pixels on screen
//                    (an `invalid` file must also show a warning naming one of the issue codes
//                    its expected validator report lists)
//   refused          the promise rejected; `.message.error` shows that message, naming the file
//                    and a specific problem; the robot is still the model and the picture
//   nothing-to-draw  refused because the file has no meshes / no triangles (a specific message)
//   wrong            anything else: pageerror or console error, timeout, blank picture, silent
//                    success of an invalid file, a generic message, a replaced picture, …
//
// Rules per kind: valid → rendered (or nothing-to-draw when the file has no meshes at all: points
// and lines are drawn);
// edge → rendered or refused; invalid → refused or rendered with a warning. Results go to
// a temporary folder (setup.ts); summary.ts (global teardown) prints the table and writes
// test-results/corpus-summary.json.

import { expect, test, type Page } from '@playwright/test';
import { mkdirSync, readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { PNG } from 'pngjs';
import { coverage, screenshotPng } from '../e2e/util';
import { corpusAvailable, corpusDir, readManifest, runDir, type CorpusAsset, type Kind } from './manifest';

export type Outcome = 'rendered' | 'refused' | 'nothing-to-draw' | 'wrong';

export interface FileResult {
  path: string;
  kind: Kind;
  outcome: Outcome;
  /** Why it is "wrong" (empty otherwise). */
  reason: string;
  /** The error shown for a refused file. */
  message: string | null;
  /** Warnings shown for a rendered file (loader notes and the validator's findings). */
  warnings: string[];
  triangles: number;
  ms: number;
}

const LOAD_TIMEOUT_MS = 45_000;
/** How long a drawn invalid file may take to show the validator's warnings. */
const WARNING_TIMEOUT_MS = 20_000;
/** Share of the picture that must differ from the background for "rendered". */
const MIN_COVERAGE = 0.001;
const BASE_MODEL = 'robot';
const BASE_NAME = 'robot.glb';

const NOTHING_TO_DRAW = /has no meshes|contains nothing to draw|contains no triangles to draw/;
/** The one reason a valid file may give for drawing nothing: it has no meshes at all (points and lines are drawn). */
const NO_MESHES = /has no meshes/;
const ZERO_AREA = /every triangle has zero area/;
/** Messages that are a leaked exception rather than an explanation. */
const GENERIC = [
  /\b(TypeError|ReferenceError|RangeError|SyntaxError|InternalError)\b/,
  /Cannot read propert|Cannot set propert|is not a function|is not iterable|is not defined|of undefined|of null/i,
  /\bundefined\b/,
  /\[object Object\]/,
  /unknown error|something went wrong/i,
];

const basename = (p: string) => p.slice(p.lastIndexOf('/') + 1);

// `npm run test:corpus` is for machines that have the corpus (.ci/run calls it only then):
// without it the suite fails with one clear line instead of passing vacuously.
if (!corpusAvailable()) throw new Error(`the glTF corpus is not at ${corpusDir}: run this suite only where ../shared/corpus exists`);
const assets = readManifest();

test.describe.configure({ mode: 'parallel' });

// Largest group first so the two workers finish at about the same time.
for (const kind of ['invalid', 'valid', 'edge'] as Kind[]) {
  test(`${kind} corpus files`, async ({ page }) => {
    const files = assets.filter((a) => a.kind === kind);
    expect(files.length, `MANIFEST.tsv lists ${kind} assets`).toBeGreaterThan(0);
    test.setTimeout(60_000 + files.length * 20_000);

    const results: FileResult[] = [];
    const save = () => {
      mkdirSync(runDir(), { recursive: true });
      writeFileSync(join(runDir(), `${kind}.json`), JSON.stringify({ kind, total: files.length, results }, null, 2));
    };

    // Nothing leaves the machine: a file pointing at http://example.com/… fails the same way
    // everywhere (and the suite does not depend on the network).
    await page.route((url) => url.hostname !== '127.0.0.1', (route) => route.abort('internetdisconnected'));

    const problems: string[] = []; // page errors and console errors since the last file
    page.on('pageerror', (e) => problems.push(`uncaught exception: ${e.message}`));
    page.on('console', (m) => {
      if (m.type() !== 'error') return;
      // The browser's own network log for a 404 a file deliberately points at is not the app's doing.
      if (/^Failed to load resource|^Access to fetch at .* blocked by CORS policy/.test(m.text())) return;
      problems.push(`console error: ${m.text()}`);
    });

    let baseline = await bootWithBase(page);
    expect(problems, 'errors while booting the page').toEqual([]);
    for (const asset of files) {
      const started = Date.now();
      const before = problems.length;
      let result: FileResult;
      try {
        if ((await page.evaluate(() => window.patina.info().model)) !== BASE_NAME) await loadBase(page);
        result = await classify(page, asset, baseline);
      } catch (e) {
        result = blank(asset, 'wrong', `test harness: ${e instanceof Error ? e.message : String(e)}`);
      }
      const fresh = problems.slice(before);
      if (fresh.length && result.outcome !== 'wrong') {
        result = { ...result, outcome: 'wrong', reason: fresh.join('; ') };
      } else if (fresh.length) result.reason += `; ${fresh.join('; ')}`;
      result.ms = Date.now() - started;
      results.push(result);
      save();
      if (result.reason.startsWith('timed out') || result.reason.startsWith('test harness')) {
        // A hung load blocks the page's load queue: start over with a fresh page.
        baseline = await bootWithBase(page);
      }
    }

    const wrong = results.filter((r) => r.outcome === 'wrong');
    expect(
      wrong.map((r) => `${r.path}: ${r.reason}`),
      `${wrong.length} of ${files.length} ${kind} files were handled wrongly`,
    ).toEqual([]);
  });
}

test('dropped files: the validator checks the same files the loader used', async ({ page }) => {
  // BoxTextured (.gltf + .bin + .png) dropped as a folder. The validator's only finding on it is
  // IMAGE_FEATURES_UNSUPPORTED; a resource it could not get would add an IO_ERROR.
  const dir = 'sample-models/2.0/BoxTextured/glTF';
  const files = readdirSync(join(corpusDir, dir)).map((n) => ({ name: `BoxTextured/${n}`, b64: readFileSync(join(corpusDir, dir, n)).toString('base64') }));
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await bootWithBase(page);
  await page.evaluate(async (list) => {
    const bytes = (b64: string) => Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
    await window.patina.load(list.map((f) => ({ name: f.name, bytes: bytes(f.b64) })));
  }, files);
  expect(await page.evaluate(() => window.patina.info().model)).toBe('BoxTextured.gltf');
  const warning = page.locator('.message.warning .message-text', { hasText: 'validator:' });
  await expect(warning).toHaveCount(1, { timeout: WARNING_TIMEOUT_MS });
  await expect(warning).toHaveText(/^validator: 1 warning — IMAGE_FEATURES_UNSUPPORTED at \/images\/0: /);
  expect(errors).toEqual([]);
});

function blank(asset: CorpusAsset, outcome: Outcome, reason = ''): FileResult {
  return { path: asset.path, kind: asset.kind, outcome, reason, message: null, warnings: [], triangles: 0, ms: 0 };
}

async function bootWithBase(page: Page): Promise<PNG> {
  await page.goto(`./?model=${BASE_MODEL}`);
  await page.waitForFunction(() => !!window.patina, undefined, { timeout: 60_000 });
  await page.evaluate(() => window.patina.ready);
  if ((await page.evaluate(() => window.patina.info().model)) !== BASE_NAME) await loadBase(page);
  return screenshotPng(page);
}

async function loadBase(page: Page): Promise<void> {
  await page.evaluate((id) => window.patina.load(id), BASE_MODEL);
  const model = await page.evaluate(() => window.patina.info().model);
  if (model !== BASE_NAME) throw new Error(`the bundled ${BASE_MODEL} did not load (model is ${model})`);
}

interface LoadOutcome {
  ok: boolean;
  timedOut: boolean;
  error: string | null;
  state: string | undefined;
  errorsShown: string[];
  warningsShown: string[];
  model: string | null;
  triangles: number;
  lineSets: number;
}

async function classify(page: Page, asset: CorpusAsset, baseline: PNG): Promise<FileResult> {
  const r = await page.evaluate(
    async ({ url, timeoutMs }): Promise<LoadOutcome> => {
      const texts = (sel: string) => [...document.querySelectorAll(sel)].map((e) => e.textContent ?? '');
      let ok = false;
      let timedOut = false;
      let error: string | null = null;
      let timer = 0;
      try {
        await Promise.race([
          window.patina.load(url),
          new Promise((_, reject) => {
            timer = window.setTimeout(() => reject(new Error('timeout')), timeoutMs);
          }),
        ]);
        ok = true;
      } catch (e) {
        if (e instanceof Error && e.message === 'timeout') timedOut = true;
        error = e instanceof Error ? e.message : `a non-Error was thrown: ${String(e)}`;
      } finally {
        clearTimeout(timer);
      }
      const info = window.patina.info();
      return {
        ok,
        timedOut,
        error,
        state: document.body.dataset.state,
        errorsShown: texts('.message.error .message-text'),
        warningsShown: texts('.message.warning .message-text'),
        model: info.model,
        triangles: info.triangles,
        lineSets: info.lineSets,
      };
    },
    { url: `corpus/${asset.path}`, timeoutMs: LOAD_TIMEOUT_MS },
  );

  const result: FileResult = { ...blank(asset, 'wrong'), message: r.error, warnings: r.warningsShown, triangles: r.triangles };
  const wrong = (reason: string): FileResult => ({ ...result, outcome: 'wrong', reason });
  const name = basename(asset.path);

  if (r.timedOut) return wrong(`timed out after ${LOAD_TIMEOUT_MS / 1000} s`);

  if (r.ok) {
    if (r.state !== 'ready') return wrong(`load resolved but the page state is "${r.state}"`);
    if (r.model !== name) return wrong(`load resolved but the model on screen is "${r.model}"`);
    if (!(r.triangles > 0) && !(r.lineSets > 0)) return wrong(`load resolved with ${r.triangles} triangles and no points or lines`);
    const png = await screenshotPng(page);
    const covered = coverage(png);
    if (covered < MIN_COVERAGE) return wrong(`blank picture (${(covered * 100).toFixed(3)} % non-background pixels)`);
    const flagged = asset.validator ? asset.validator.errors + asset.validator.warnings > 0 : asset.expectedCodes.length > 0;
    if (asset.kind === 'invalid' || flagged) {
      // Drawn although the validator objects: the page must say what is wrong. Its report
      // arrives a moment after the model is shown; it must name a code the expected report
      // lists (or, without a report, be there at all).
      const codes = asset.expectedCodes;
      const named = await page
        .waitForFunction(
          (c: string[]) =>
            [...document.querySelectorAll('.message.warning .message-text')].some((e) => {
              const t = e.textContent ?? '';
              return t.startsWith('validator:') && (c.length === 0 || c.some((code) => t.includes(code)));
            }),
          codes,
          { timeout: WARNING_TIMEOUT_MS, polling: 100 },
        )
        .then(
          () => true,
          () => false,
        );
      result.warnings = await page.evaluate(() =>
        [...document.querySelectorAll('.message.warning .message-text')].map((e) => e.textContent ?? ''),
      );
      if (!named) {
        return wrong(
          `${asset.kind} file drawn without a validator warning naming the problem (expected ${codes.length ? `one of ${codes.join(', ')}` : 'any validator finding'}; shown: ${JSON.stringify(result.warnings)})`,
        );
      }
      // The first validator sentence states the counts, e.g. "validator: 2 errors and 1 warning — …".
      if (asset.validator) {
        const { errors, warnings } = asset.validator;
        const counts = [errors ? `${errors} error${errors === 1 ? '' : 's'}` : '', warnings ? `${warnings} warning${warnings === 1 ? '' : 's'}` : '']
          .filter(Boolean)
          .join(' and ');
        if (!result.warnings.some((w) => w.startsWith(`validator: ${counts} — `))) {
          return wrong(`the validator warning does not say "${counts}": ${JSON.stringify(result.warnings)}`);
        }
      }
    }
    return { ...result, outcome: 'rendered' };
  }

  // Refused.
  const message = r.error ?? '';
  if (r.state !== 'error') return wrong(`load rejected ("${message}") but the page state is "${r.state}"`);
  if (!r.errorsShown.some((t) => t.includes(message))) {
    return wrong(`load rejected with "${message}" but the page shows ${JSON.stringify(r.errorsShown)}`);
  }
  if (!message.includes(name)) return wrong(`error message does not name the file: "${message}"`);
  const generic = GENERIC.find((re) => re.test(message));
  if (generic) return wrong(`generic error message: "${message}"`);
  if (message.replace(`${name}:`, '').trim().split(/\s+/).length < 2) return wrong(`error message too vague: "${message}"`);
  if (r.model !== BASE_NAME) return wrong(`refused, but the model on screen changed to "${r.model}"`);
  const after = await screenshotPng(page);
  if (Buffer.compare(after.data, baseline.data) !== 0) return wrong('refused, but the picture on screen changed');

  if (NOTHING_TO_DRAW.test(message)) {
    if (asset.kind === 'valid' && asset.hasTriangles) return wrong(`valid file with triangles refused: "${message}"`);
    // The one other reason: meshes whose POSITION accessors hold no data (all zeros, legal glTF),
    // so every triangle collapses to a point; the page says so and keeps the model it showed.
    const noGeometry = !asset.hasTriangles && ZERO_AREA.test(message);
    if (asset.kind === 'valid' && !NO_MESHES.test(message) && !noGeometry) return wrong(`valid file refused although it has meshes: "${message}"`);
    return { ...result, outcome: 'nothing-to-draw' };
  }
  if (asset.kind === 'valid') return wrong(`valid file refused: "${message}"`);
  return { ...result, outcome: 'refused' };
}
