// What an exported chunk keeps: the top-level declarations of preprocessed GLSL (no directives,
// no comments: render/glsl-preprocess.ts) that its entry functions reach, so the file holds the
// functions, structs and constants of this variant only (no tiled noise, no periodic noise, no
// thesis bump when they are not used). Pure: no GL.

import type { ShaderSource, SourceLine } from '../gl/program';
import { PreprocessError } from '../render/glsl-preprocess';

/** An identifier that is not a member (`.fbm`) nor part of a number (`1e5`). */
const NAME = /(?<![.\w])[A-Za-z_]\w*/g;

/** One top-level declaration: a function, a struct, a global (const) variable. */
export interface Declaration {
  /** the name it declares (a function's, a struct's, a variable's) */
  readonly name: string;
  readonly kind: 'function' | 'struct' | 'variable';
  /** its text, from its first line to its last */
  readonly text: string;
  /** where its first line came from */
  readonly at: SourceLine;
}

const KEYWORDS = new Set(['const', 'uniform', 'in', 'out', 'inout', 'highp', 'mediump', 'lowp', 'precision', 'struct', 'invariant', 'flat', 'smooth', 'centroid', 'layout']);

/**
 * The top-level declarations of preprocessed code (no directives, no comments), in order. A
 * declaration ends with a `;` or, for a function, with the `}` that closes its body.
 */
export function declarations(src: ShaderSource): Declaration[] {
  const out: Declaration[] = [];
  const lines = src.code.split('\n');
  let start = -1;
  let text = '';
  let depth = 0;
  const finish = (end: number): void => {
    const body = text.trim();
    const first = start;
    text = '';
    start = -1;
    const at = src.lineMap[first] ?? { file: '<unknown>', line: first + 1 };
    const head = body.split(/[={]/, 1)[0]; // before an initialiser or a body
    const struct = /^struct\s+([A-Za-z_]\w*)/.exec(body);
    const call = /([A-Za-z_]\w*)\s*\(/.exec(head); // a function's name, in a definition or a prototype
    const variable = /([A-Za-z_]\w*)\s*(?:\[[^\]]*\])?\s*$/.exec(head.replace(/;$/, ''));
    const [name, kind]: [string | undefined, Declaration['kind']] = struct
      ? [struct[1], 'struct']
      : call
        ? [call[1], 'function']
        : [variable?.[1], 'variable'];
    if (!name || KEYWORDS.has(name)) throw new PreprocessError(`cannot tell what this declares: ${body.slice(0, 60)}`, at);
    out.push({ name, kind, text: lines.slice(first, end + 1).join('\n'), at });
  };
  lines.forEach((line, n) => {
    for (let c = 0; c < line.length; c++) {
      const ch = line[c];
      if (start < 0 && /\S/.test(ch)) start = n;
      text += ch;
      if (ch === '{' || ch === '(') depth++;
      else if (ch === '}' || ch === ')') depth--;
      if (depth < 0) throw new PreprocessError('unbalanced brackets', src.lineMap[n]);
      const structPending = /^\s*struct\b/.test(text);
      if (depth === 0 && (ch === ';' || (ch === '}' && !structPending))) {
        if (c !== line.trimEnd().length - 1) throw new PreprocessError('a declaration ends inside a line; put the next one on its own line', src.lineMap[n]);
        finish(n);
      }
    }
    text += '\n';
  });
  if (text.trim()) throw new PreprocessError('the code ends inside a declaration', src.lineMap[start]);
  return out;
}

/** The names a piece of code uses: identifiers, not member names (`s.fbm`). */
export function identifiers(text: string): Set<string> {
  return new Set(text.match(NAME) ?? []);
}

/** The names a declaration depends on: for a struct only its members' types, not their names. */
function dependencies(d: Declaration): Set<string> {
  if (d.kind !== 'struct') return identifiers(d.text);
  const body = d.text.slice(d.text.indexOf('{') + 1, d.text.lastIndexOf('}'));
  const types = body.split(';').map((member) => /^\s*(?:(?:highp|mediump|lowp)\s+)?([A-Za-z_]\w*)/.exec(member)?.[1]);
  return new Set(types.filter((t): t is string => !!t));
}

/**
 * The declarations that `roots` (function names) reach through the names they use, in source
 * order; every overload of a reached function is kept. Throws if a root is missing.
 */
export function reachable(decls: readonly Declaration[], roots: readonly string[]): Declaration[] {
  const byName = new Map<string, Declaration[]>();
  for (const d of decls) byName.set(d.name, [...(byName.get(d.name) ?? []), d]);
  const seen = new Set<string>();
  const todo = [...roots];
  for (const r of roots) if (!byName.has(r)) throw new PreprocessError(`the export's entry function ${r} is not defined`);
  while (todo.length) {
    const name = todo.pop()!;
    if (seen.has(name)) continue;
    seen.add(name);
    for (const d of byName.get(name) ?? []) for (const id of dependencies(d)) if (byName.has(id) && !seen.has(id)) todo.push(id);
  }
  return decls.filter((d) => seen.has(d.name));
}
