// A small model of the GLSL ES 3.00 preprocessor's conditionals, for tests that ask which
// source lines a set of defines compiles: #define / #undef (object-like macros), #if / #ifdef /
// #ifndef / #elif / #else / #endif, and #if expressions of integers, macros, `defined`, ! && ||
// == != < > <= >= and parentheses. As in GLSL ES (section 3.4), an identifier that is not a
// macro is an error, not 0: a misspelt constant throws.

export type MacroValue = string | number | boolean;

const TOKEN = /\s*(defined|[A-Za-z_]\w*|\d+|==|!=|<=|>=|&&|\|\||[()!<>])/y;

function tokenize(expr: string): string[] {
  const out: string[] = [];
  TOKEN.lastIndex = 0;
  let m: RegExpExecArray | null;
  while (TOKEN.lastIndex < expr.length && (m = TOKEN.exec(expr))) out.push(m[1]);
  if (expr.slice(TOKEN.lastIndex).trim()) throw new Error(`cannot parse #if expression: ${expr}`);
  return out;
}

/** Evaluates a #if expression; `macros` maps names to their replacement text. */
export function evaluateCondition(expr: string, macros: ReadonlyMap<string, string>): number {
  const tokens = tokenize(expr);
  let i = 0;
  const peek = (): string | undefined => tokens[i];
  const next = (): string => {
    const t = tokens[i++];
    if (t === undefined) throw new Error(`unexpected end of #if expression: ${expr}`);
    return t;
  };
  const value = (name: string, depth: number): number => {
    if (/^\d+$/.test(name)) return Number(name);
    const text = macros.get(name);
    if (text === undefined) throw new Error(`undefined identifier ${name} in #if ${expr}`);
    if (depth > 20) throw new Error(`recursive macro ${name}`);
    const t = text.trim();
    return /^[A-Za-z_]\w*$/.test(t) ? value(t, depth + 1) : evaluateCondition(t, macros);
  };
  const primary = (): number => {
    const t = next();
    if (t === '(') {
      const v = or();
      if (next() !== ')') throw new Error(`missing ) in #if ${expr}`);
      return v;
    }
    if (t === '!') return primary() ? 0 : 1;
    if (t === 'defined') {
      const paren = peek() === '(';
      if (paren) next();
      const name = next();
      if (paren && next() !== ')') throw new Error(`missing ) in #if ${expr}`);
      return macros.has(name) ? 1 : 0;
    }
    return value(t, 0);
  };
  /** A left-associative level of binary operators over `operand`. */
  const level = (operand: () => number, ops: Record<string, (a: number, b: number) => boolean>) => (): number => {
    let v = operand();
    for (let op = peek(); op !== undefined && op in ops; op = peek()) {
      next();
      v = Number(ops[op](v, operand()));
    }
    return v;
  };
  const relational = level(primary, { '<': (a, b) => a < b, '>': (a, b) => a > b, '<=': (a, b) => a <= b, '>=': (a, b) => a >= b });
  const equality = level(relational, { '==': (a, b) => a === b, '!=': (a, b) => a !== b });
  const and = level(equality, { '&&': (a, b) => a !== 0 && b !== 0 });
  const or: () => number = level(and, { '||': (a, b) => a !== 0 || b !== 0 });
  const result = or();
  if (i !== tokens.length) throw new Error(`trailing tokens in #if ${expr}`);
  return result;
}

interface Frame {
  /** this group's lines are compiled */
  active: boolean;
  /** some branch of this #if group has been taken */
  taken: boolean;
  /** the enclosing group is active */
  parent: boolean;
}

/**
 * The lines of `code` (directives removed) that the preprocessor keeps with `defines`
 * (false: not defined; true: defined as 1), in order.
 */
export function activeLines(code: string, defines: Readonly<Record<string, MacroValue>>): string[] {
  const macros = new Map<string, string>();
  for (const [k, v] of Object.entries(defines)) if (v !== false) macros.set(k, v === true ? '1' : String(v));
  const stack: Frame[] = [];
  const active = (): boolean => stack.length === 0 || stack[stack.length - 1].active;
  const out: string[] = [];
  for (const raw of code.split('\n')) {
    const line = raw.replace(/\/\/.*$/, '');
    const d = /^\s*#\s*(\w+)\s*(.*)$/.exec(line);
    if (!d) {
      if (active()) out.push(raw);
      continue;
    }
    const [, directive, rest] = d;
    const arg = rest.trim();
    switch (directive) {
      case 'if':
      case 'ifdef':
      case 'ifndef': {
        const parent = active();
        const cond = !parent
          ? false
          : directive === 'if'
            ? evaluateCondition(arg, macros) !== 0
            : macros.has(arg) === (directive === 'ifdef');
        stack.push({ active: parent && cond, taken: cond, parent });
        break;
      }
      case 'elif': {
        const f = stack[stack.length - 1];
        const cond = f.parent && !f.taken && evaluateCondition(arg, macros) !== 0;
        f.active = cond;
        f.taken = f.taken || cond;
        break;
      }
      case 'else': {
        const f = stack[stack.length - 1];
        f.active = f.parent && !f.taken;
        f.taken = true;
        break;
      }
      case 'endif':
        stack.pop();
        break;
      case 'define':
        if (active()) {
          const m = /^(\w+)\s*(.*)$/.exec(arg);
          if (!m) throw new Error(`bad #define ${arg}`);
          macros.set(m[1], m[2] === '' ? '' : m[2]);
        }
        break;
      case 'undef':
        if (active()) macros.delete(arg);
        break;
      default:
        if (active()) out.push(raw); // #version, #extension, #error, #pragma
    }
  }
  if (stack.length) throw new Error('unterminated #if');
  return out;
}
