// The Khronos glTF-Validator's findings on a model that is already on screen, as a few plain
// sentences for the page's warnings (as the Khronos Sample Viewer shows the validator report).
// The validator (~300 KB of compiled Dart) is imported only here, and this module only through
// the dynamic import in app.ts, so it never weighs on the main bundle. It is given exactly the
// bytes the loader used (loadModel's `files`): nothing is read or downloaded a second time.

import type { ModelFiles } from './load';

/** The part of the validator's report used here (validation.schema.json in the package). */
interface ValidatorIssue {
  code: string;
  message: string;
  severity: number; // 0 error, 1 warning, 2 information, 3 hint
  pointer?: string;
  offset?: number;
}

interface ValidatorReport {
  issues: {
    numErrors: number;
    numWarnings: number;
    messages: ValidatorIssue[];
    truncated?: boolean;
  };
}

interface ValidatorOptions {
  uri?: string;
  format?: 'glb' | 'gltf';
  externalResourceFunction?: (uri: string) => Promise<Uint8Array>;
  writeTimestamp?: boolean;
  maxIssues?: number;
}

interface ValidatorModule {
  validateBytes(data: Uint8Array, options?: ValidatorOptions): Promise<ValidatorReport>;
}

/** At most this many sentences reach the page. */
const MAX_SENTENCES = 5;
/** Enough for the summary; stops a pathological file from producing millions of issues. */
const MAX_ISSUES = 500;

let validatorModule: Promise<ValidatorModule> | null = null;

function loadValidator(): Promise<ValidatorModule> {
  validatorModule ??= (async () => {
    const mod = (await import(
      // @ts-expect-error gltf-validator ships no type declarations; the shape used is declared above.
      'gltf-validator'
    )) as Partial<ValidatorModule> & { default?: Partial<ValidatorModule> };
    const validateBytes = mod.validateBytes ?? mod.default?.validateBytes;
    if (typeof validateBytes !== 'function') throw new Error('the gltf-validator module has no validateBytes');
    return { validateBytes };
  })().catch((e: unknown) => {
    validatorModule = null; // let a later model retry (e.g. the chunk failed to download)
    throw e;
  });
  return validatorModule;
}

/**
 * Runs the Khronos validator on the files the loader read (loadModel's `files`: the same main
 * file and the same resolver, which answers from the loader's downloads) and returns its errors
 * and warnings as at most five sentences (information and hints are left out); [] when it finds none.
 */
export async function validatorWarnings(files: ModelFiles): Promise<string[]> {
  const validator = await loadValidator();
  const report = await validator.validateBytes(files.bytes, {
    uri: files.name,
    writeTimestamp: false,
    maxIssues: MAX_ISSUES,
    externalResourceFunction: (uri) => files.resolve(uri, 'resource'),
  });
  return summarise(report);
}

const plural = (n: number, word: string) => `${n} ${word}${n === 1 ? '' : 's'}`;

/** Pure: the report as sentences. Exported for tests. */
export function summarise(report: ValidatorReport): string[] {
  const messages = (report.issues?.messages ?? []).filter((m) => m.severity === 0 || m.severity === 1);
  if (messages.length === 0) return [];
  const errors = report.issues.numErrors ?? messages.filter((m) => m.severity === 0).length;
  const warnings = report.issues.numWarnings ?? messages.filter((m) => m.severity === 1).length;

  // One sentence per issue code (first occurrence, "+n more" for the rest); errors before warnings.
  const byCode = new Map<string, { first: ValidatorIssue; count: number }>();
  for (const m of [...messages].sort((a, b) => a.severity - b.severity)) {
    const entry = byCode.get(m.code);
    if (entry) entry.count++;
    else byCode.set(m.code, { first: m, count: 1 });
  }
  const describe = ({ first, count }: { first: ValidatorIssue; count: number }) => {
    const where = first.pointer ? ` at ${first.pointer}` : first.offset !== undefined ? ` at byte ${first.offset}` : '';
    const text = first.message.trim().replace(/\s+/g, ' ');
    return `${first.code}${where}: ${text}${count > 1 ? ` (+${count - 1} more)` : ''}`;
  };

  const counts = [errors ? plural(errors, 'error') : '', warnings ? plural(warnings, 'warning') : '']
    .filter(Boolean)
    .join(' and ');
  const entries = [...byCode.values()];
  const out = [
    `validator: ${report.issues.truncated ? 'at least ' : ''}${counts || plural(messages.length, 'issue')} — ${describe(entries[0])}`,
  ];
  const rest = entries.slice(1);
  const shown = rest.length > MAX_SENTENCES - 1 ? rest.slice(0, MAX_SENTENCES - 2) : rest;
  for (const e of shown) out.push(`validator: ${describe(e)}`);
  const hidden = rest.slice(shown.length);
  if (hidden.length) {
    const n = hidden.reduce((sum, e) => sum + e.count, 0);
    out.push(`validator: ${plural(n, 'more issue')} (${hidden.map((e) => e.first.code).join(', ')}).`);
  }
  return out;
}
