// Global setup of the conformance suite: a fresh temporary folder for the workers' per-kind
// results (its path reaches the workers through the environment), read by summary.ts.

import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

export default function setup(): void {
  process.env.PATINA_CORPUS_RUN = mkdtempSync(join(tmpdir(), 'patina-corpus-'));
}
