// A model of the GLSL ES 3.00 preprocessor (section 3.4), the subset Patina's chunks use: #define
// of object-like macros, #undef, #if / #ifdef / #ifndef / #elif / #else / #endif with integer
// expressions (defined, ! && || == != < > <= >= + - * / % and parentheses). As in GLSL ES, an
// identifier in #if that is not a macro is an error (it does not read as 0): a misspelt constant
// throws, with the file and line.
//
// Two uses. The shader export (src/export/shader-export.ts) turns an assembled chunk into plain
// GLSL that needs no preprocessor: the branches its defines take, its macros replaced by their
// values, no directive left, because the app's #defines (NOISE_OCTAVES, DIRT_LAYER, FRACTAL_FBM …)
// would leak into the host shader it is pasted into; there anything else (a function-like macro,
// #extension, #pragma, #line, #version) is refused, so a chunk that starts using one fails the
// unit tests instead of exporting wrong code. The unit tests (tests/unit/helpers/glsl-preprocessor.ts)
// ask which lines a variant compiles: `expand: false` keeps the lines as written and passes the
// other directives through. Pure: no GL.

import type { ShaderSource, SourceLine } from '../gl/program';
import { stripGlslComments } from '../render/glsl-comments';

export type DefineValues = Readonly<Record<string, string | number | boolean>>;

export class PreprocessError extends Error {
  constructor(message: string, at?: SourceLine) {
    super(at ? `${at.file}:${at.line}: ${message}` : message);
    this.name = 'PreprocessError';
  }
}

/** An identifier, not the tail of a number (`1e5`). */
const IDENT = /(?<!\w)[A-Za-z_]\w*/g;

/** Replaces every macro name in `text` by its value, recursively (a macro never expands inside itself). */
function expand(text: string, macros: ReadonlyMap<string, string>, active: ReadonlySet<string> = new Set()): string {
  return text.replace(IDENT, (name) => {
    const value = macros.get(name);
    if (value === undefined || active.has(name)) return name;
    return expand(value, macros, new Set([...active, name]));
  });
}

// ---- #if expressions ---------------------------------------------------------------------------

type Token = { kind: 'num'; value: number } | { kind: 'op'; value: string } | { kind: 'ident'; value: string };

function tokens(expr: string, at: SourceLine): Token[] {
  const out: Token[] = [];
  const re = /\s*(?:(\d+)[uU]?|([A-Za-z_]\w*)|(&&|\|\||==|!=|<=|>=|[()!<>+\-*/%]))/y;
  let i = 0;
  while (i < expr.length) {
    if (/^\s*$/.test(expr.slice(i))) break;
    re.lastIndex = i;
    const m = re.exec(expr);
    if (!m) throw new PreprocessError(`cannot read "${expr.slice(i).trim()}" in a #if expression`, at);
    if (m[1] !== undefined) out.push({ kind: 'num', value: Number(m[1]) });
    else if (m[2] !== undefined) out.push({ kind: 'ident', value: m[2] });
    else out.push({ kind: 'op', value: m[3] });
    i = re.lastIndex;
  }
  return out;
}

/** `defined X` and `defined(X)` → 1 or 0, before macro expansion (as the preprocessor does). */
function replaceDefined(expr: string, macros: ReadonlyMap<string, string>): string {
  return expr.replace(/\bdefined\s*(?:\(\s*([A-Za-z_]\w*)\s*\)|([A-Za-z_]\w*))/g, (_, a?: string, b?: string) => (macros.has((a ?? b)!) ? '1' : '0'));
}

const BINARY: readonly (readonly string[])[] = [['||'], ['&&'], ['==', '!='], ['<', '>', '<=', '>='], ['+', '-'], ['*', '/', '%']];

function apply(op: string, a: number, b: number, at: SourceLine): number {
  switch (op) {
    case '||': return a || b ? 1 : 0;
    case '&&': return a && b ? 1 : 0;
    case '==': return a === b ? 1 : 0;
    case '!=': return a !== b ? 1 : 0;
    case '<': return a < b ? 1 : 0;
    case '>': return a > b ? 1 : 0;
    case '<=': return a <= b ? 1 : 0;
    case '>=': return a >= b ? 1 : 0;
    case '+': return a + b;
    case '-': return a - b;
    case '*': return a * b;
  }
  if (b === 0) throw new PreprocessError('division by zero in a #if expression', at);
  return op === '/' ? Math.trunc(a / b) : a % b;
}

/** The value of a #if / #elif expression (integers; non-zero is true). */
export function evaluateCondition(expr: string, macros: ReadonlyMap<string, string>, at: SourceLine = { file: '<expr>', line: 1 }): number {
  const list = tokens(expand(replaceDefined(expr, macros), macros), at);
  let i = 0;
  const peek = (): Token | undefined => list[i];
  const binary = (level: number): number => {
    if (level === BINARY.length) return unary();
    let left = binary(level + 1);
    for (let t = peek(); t?.kind === 'op' && BINARY[level].includes(t.value); t = peek()) {
      i++;
      left = apply(t.value, left, binary(level + 1), at);
    }
    return left;
  };
  const unary = (): number => {
    const t = list[i++];
    if (!t) throw new PreprocessError(`incomplete #if expression "${expr.trim()}"`, at);
    if (t.kind === 'num') return t.value;
    if (t.kind === 'ident') throw new PreprocessError(`"${t.value}" is not defined (in #if ${expr.trim()})`, at);
    if (t.value === '!') return unary() ? 0 : 1;
    if (t.value === '-') return -unary();
    if (t.value === '+') return unary();
    if (t.value === '(') {
      const v = binary(0);
      if (list[i++]?.value !== ')') throw new PreprocessError(`missing ")" in #if ${expr.trim()}`, at);
      return v;
    }
    throw new PreprocessError(`unexpected "${t.value}" in #if ${expr.trim()}`, at);
  };
  const value = binary(0);
  if (i !== list.length) throw new PreprocessError(`unexpected "${list[i].value}" in #if ${expr.trim()}`, at);
  return value;
}

// ---- the preprocessor --------------------------------------------------------------------------

interface Branch {
  /** the enclosing code is kept */
  readonly outer: boolean;
  /** this branch is kept */
  active: boolean;
  /** some branch of this #if was kept already */
  taken: boolean;
  /** #else was seen */
  sawElse: boolean;
  readonly at: SourceLine;
}

export interface PreprocessOptions {
  /**
   * true (default): macros are replaced in the code and every directive is decided and removed
   * (one the model does not know is refused); false: lines are kept as written (their comments
   * removed), function-like macros only count as defined, other directives (#version, #extension,
   * #pragma, #error) stay in the output.
   */
  readonly expand?: boolean;
}

/**
 * `src` with its comments removed, its conditionals decided by `defines` (and by the #defines it
 * makes itself) and, with `expand` (the default), its macros expanded and no directive left. Lines keep their source in the
 * line map. `defines` are given as withDefines() would write them (true → 1, false: not defined).
 */
export function preprocess(src: ShaderSource, defines: DefineValues, options: PreprocessOptions = {}): ShaderSource {
  const expandMacros = options.expand ?? true;
  const macros = new Map<string, string>();
  for (const [k, v] of Object.entries(defines)) if (v !== false) macros.set(k, v === true ? '1' : String(v));
  const lines = stripGlslComments(src.code).split('\n');
  const code: string[] = [];
  const lineMap: SourceLine[] = [];
  const stack: Branch[] = [];
  const kept = (): boolean => stack.length === 0 || stack[stack.length - 1].active;

  lines.forEach((line, n) => {
    const at = src.lineMap[n] ?? { file: '<unknown>', line: n + 1 };
    const d = /^\s*#\s*(\w*)\s*(.*?)\s*$/.exec(line);
    if (!d) {
      if (kept()) {
        code.push(expandMacros ? expand(line, macros) : line);
        lineMap.push(at);
      }
      return;
    }
    const [, directive, rest] = d;
    const top = stack[stack.length - 1];
    switch (directive) {
      case 'ifdef':
      case 'ifndef': {
        const outer = kept();
        const yes = macros.has(rest) === (directive === 'ifdef');
        stack.push({ outer, active: outer && yes, taken: yes, sawElse: false, at });
        return;
      }
      case 'if': {
        const outer = kept();
        const yes = outer ? evaluateCondition(rest, macros, at) !== 0 : false;
        stack.push({ outer, active: outer && yes, taken: yes, sawElse: false, at });
        return;
      }
      case 'elif': {
        if (!top || top.sawElse) throw new PreprocessError('#elif without #if', at);
        const yes = top.outer && !top.taken && evaluateCondition(rest, macros, at) !== 0;
        top.active = yes;
        top.taken ||= yes;
        return;
      }
      case 'else':
        if (!top || top.sawElse) throw new PreprocessError('#else without #if', at);
        top.active = top.outer && !top.taken;
        top.taken = true;
        top.sawElse = true;
        return;
      case 'endif':
        if (!top) throw new PreprocessError('#endif without #if', at);
        stack.pop();
        return;
      case 'define': {
        if (!kept()) return;
        const m = /^([A-Za-z_]\w*)(\(?)\s*(.*)$/.exec(rest);
        if (!m) throw new PreprocessError(`cannot read #define ${rest}`, at);
        if (m[2] && expandMacros) throw new PreprocessError(`function-like macro ${m[1]}(…) is not supported`, at);
        macros.set(m[1], m[3]); // a function-like one (expand: false) only needs to count as defined
        return;
      }
      case 'undef':
        if (kept()) macros.delete(rest);
        return;
      case '':
        return; // the null directive
      default:
        if (!kept()) return;
        if (expandMacros) throw new PreprocessError(directive === 'error' ? `#error ${rest}` : `#${directive} is not supported`, at);
        code.push(line);
        lineMap.push(at);
    }
  });
  if (stack.length) throw new PreprocessError('#if without #endif', stack[stack.length - 1].at);
  return { code: code.join('\n'), lineMap };
}
