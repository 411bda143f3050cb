// Global teardown of the conformance suite: gathers the per-kind results (written by corpus.spec.ts
// after every file into the run folder of setup.ts), prints the counts per kind and every wrongly handled file,
// and writes test-results/corpus-summary.json.

import { existsSync, mkdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { KINDS, resultsDir, runDir, type Kind } from './manifest';
import type { FileResult } from './corpus.spec';

interface KindFile {
  kind: Kind;
  total: number;
  results: FileResult[];
}

export default function summary(): void {
  const rows: Record<string, { files: number; checked: number; rendered: number; refused: number; nothingToDraw: number; wrong: number }> = {};
  const files: FileResult[] = [];
  for (const kind of KINDS) {
    const path = join(runDir(), `${kind}.json`);
    if (!existsSync(path)) continue;
    const data = JSON.parse(readFileSync(path, 'utf8')) as KindFile;
    const count = (o: FileResult['outcome']) => data.results.filter((r) => r.outcome === o).length;
    rows[kind] = {
      files: data.total,
      checked: data.results.length,
      rendered: count('rendered'),
      refused: count('refused'),
      nothingToDraw: count('nothing-to-draw'),
      wrong: count('wrong'),
    };
    files.push(...data.results);
  }
  rmSync(runDir(), { recursive: true, force: true });
  if (files.length === 0) {
    console.log('corpus: no results (is ../shared/corpus present?)');
    return;
  }
  const total = { files: 0, checked: 0, rendered: 0, refused: 0, nothingToDraw: 0, wrong: 0 };
  for (const r of Object.values(rows)) for (const k of Object.keys(total) as (keyof typeof total)[]) total[k] += r[k];

  const header = ['kind', 'files', 'rendered', 'refused', 'nothing to draw', 'wrong'];
  const lines = [...Object.entries(rows), ['total', total] as const].map(([kind, r]) => [
    kind,
    r.checked === r.files ? String(r.files) : `${r.checked}/${r.files}`,
    String(r.rendered),
    String(r.refused),
    String(r.nothingToDraw),
    String(r.wrong),
  ]);
  const widths = header.map((h, i) => Math.max(h.length, ...lines.map((l) => l[i].length)));
  const fmt = (cells: string[]) => cells.map((c, i) => (i === 0 ? c.padEnd(widths[i]) : c.padStart(widths[i]))).join('  ');
  const out = ['', 'glTF corpus conformance', fmt(header), widths.map((w) => '-'.repeat(w)).join('  '), ...lines.map(fmt)];
  const wrong = files.filter((f) => f.outcome === 'wrong');
  if (wrong.length) {
    out.push('', `wrong (${wrong.length}):`);
    for (const w of wrong) out.push(`  [${w.kind}] ${w.path}: ${w.reason}`);
  }
  mkdirSync(resultsDir, { recursive: true });
  const summaryPath = join(resultsDir, 'corpus-summary.json');
  out.push('', `details: ${summaryPath}`, '');
  console.log(out.join('\n'));
  writeFileSync(
    summaryPath,
    JSON.stringify({ generated: new Date().toISOString(), counts: rows, total, wrong: wrong.map((w) => ({ kind: w.kind, path: w.path, reason: w.reason })), files }, null, 2),
  );
}
