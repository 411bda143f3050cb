// `npm run size`: what the production build (dist/, from `npm run build`) costs a visitor.
// First paint = the module scripts and modulepreloads that dist/index.html loads; everything
// else in dist/assets (.js, .wasm) is fetched later, only when needed (decoders, the glTF
// validator) or by another page (embed.html). Prints a Markdown table and the first-paint
// total against the budget; tests/size/budget.test.mjs fails the build over budget.

import { readFileSync, readdirSync } from 'node:fs';
import { basename, dirname, join, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { gzipSync } from 'node:zlib';

/** First-paint JavaScript budget, gzip bytes (kB = 1000 bytes, as Vite prints them). */
export const BUDGET_GZIP_BYTES = 100_000;

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');

/** Files (relative to dist/) that an HTML page loads as module scripts or modulepreloads. */
export function pageScripts(html) {
  const out = [];
  const tag = /<(script|link)\b[^>]*>/gi;
  for (const [t, name] of html.matchAll(tag)) {
    const attr = (a) => new RegExp(`\\b${a}\\s*=\\s*["']([^"']+)["']`, 'i').exec(t)?.[1];
    const isModule = name.toLowerCase() === 'script' ? attr('type') === 'module' : attr('rel') === 'modulepreload';
    const src = attr(name.toLowerCase() === 'script' ? 'src' : 'href');
    if (isModule && src && !/^[a-z]+:/i.test(src)) out.push(src.replace(/^\.?\//, ''));
  }
  return out;
}

/**
 * The scripts plus every chunk they import statically (`import"./x.js"`, `from"./x.js"`; not
 * `import("./x.js")`): Vite lists those as modulepreloads anyway, this only makes sure.
 */
function withStaticImports(dist, scripts) {
  const seen = new Set();
  const visit = (file) => {
    if (seen.has(file) || !file.endsWith('.js')) return;
    seen.add(file);
    const code = readFileSync(join(dist, file), 'utf8');
    for (const [, spec] of code.matchAll(/\bimport\s*(?:[\w$*{},\s]+?\s*from\s*)?["'](\.{1,2}\/[^"']+)["']/g)) {
      visit(join(dirname(file), spec).replace(/\\/g, '/'));
    }
  };
  scripts.forEach(visit);
  return seen;
}

/** Sizes of every .js / .wasm in dist/assets, each marked first paint (index.html) or not. */
export function measure(dist = join(root, 'dist')) {
  const firstPaint = withStaticImports(dist, pageScripts(readFileSync(join(dist, 'index.html'), 'utf8')));
  // The example host page's own scripts are not lazy, but they are not the app's first paint either.
  const otherPage = new Map(
    readdirSync(dist)
      .filter((f) => f.endsWith('.html') && f !== 'index.html')
      .flatMap((f) => pageScripts(readFileSync(join(dist, f), 'utf8')).map((s) => [s, f])),
  );
  const rows = readdirSync(join(dist, 'assets'))
    .filter((f) => /\.(js|wasm)$/.test(f))
    .map((f) => {
      const path = `assets/${f}`;
      const bytes = readFileSync(join(dist, path));
      const loaded = firstPaint.has(path) ? 'first paint' : otherPage.has(path) ? otherPage.get(path) : 'lazy';
      return { file: path, raw: bytes.length, gzip: gzipSync(bytes, { level: 9 }).length, firstPaint: firstPaint.has(path), loaded };
    })
    .sort((a, b) => Number(b.firstPaint) - Number(a.firstPaint) || b.gzip - a.gzip);
  const missing = [...firstPaint].filter((f) => !rows.some((r) => r.file === f));
  if (missing.length) throw new Error(`dist/index.html loads ${missing.join(', ')}, which dist/ does not have`);
  const first = rows.filter((r) => r.firstPaint);
  return {
    rows,
    firstPaintRaw: first.reduce((n, r) => n + r.raw, 0),
    firstPaintGzip: first.reduce((n, r) => n + r.gzip, 0),
    budget: BUDGET_GZIP_BYTES,
  };
}

const kB = (n) => (n / 1000).toFixed(2);

/** Content hashes change every build; the table names chunks without them. */
const label = (file) => basename(file).replace(/-[A-Za-z0-9_-]{8}(?=\.(js|wasm)$)/, '');

export function formatTable({ rows, firstPaintRaw, firstPaintGzip, budget }) {
  const lines = [
    '| file | raw kB | gzip kB | loaded |',
    '| --- | ---: | ---: | --- |',
    ...rows.map((r) => `| ${label(r.file)} | ${kB(r.raw)} | ${kB(r.gzip)} | ${r.loaded} |`),
    `| **first paint total** | **${kB(firstPaintRaw)}** | **${kB(firstPaintGzip)}** | budget ${kB(budget)} gzip |`,
  ];
  const verdict =
    firstPaintGzip > budget
      ? `OVER BUDGET: first-paint JavaScript is ${kB(firstPaintGzip)} kB gzip, ${kB(firstPaintGzip - budget)} kB over the ${kB(budget)} kB budget.`
      : `First-paint JavaScript: ${kB(firstPaintGzip)} kB gzip, within the ${kB(budget)} kB budget (${kB(budget - firstPaintGzip)} kB to spare).`;
  return `${lines.join('\n')}\n\n${verdict}`;
}

if (import.meta.url === pathToFileURL(process.argv[1] ?? '').href) {
  console.log(formatTable(measure()));
}
