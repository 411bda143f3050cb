// The value codec of links: parameter values ↔ query strings. Pure (no DOM, no GL):
// URLSearchParams exists in Node too. Keys are the schema ids, which never change:
//   numbers as JavaScript prints them (exact round trip), booleans 1/0, colours as 6 hex digits
//   without '#', enums by value, vec3 as "x,y,z".
// The whole link (model, camera, preset, page keys) is put together in link.ts.

import { PARAMS, PARAM_BY_ID, type ParamDef, type ParamId, type ParamValue, type ParamValues, type Params } from './schema';
import { checkValue, type Checked } from './validate';

/** Formats a parameter value for the query. */
export function encodeValue(def: ParamDef, value: ParamValue): string {
  switch (def.type) {
    case 'number':
      return String(value);
    case 'boolean':
      return value ? '1' : '0';
    case 'color':
      return String(value).replace(/^#/, '').toLowerCase();
    case 'enum':
      return String(value);
    case 'vec3':
      return (value as number[]).map((x) => String(x)).join(',');
  }
}

/** A decimal number as a person would type it; null for anything else (hex, "Infinity", ""). */
export function parseNumber(text: string): number | null {
  if (!/^\s*[-+]?(\d+\.?\d*|\.\d+)(e[-+]?\d+)?\s*$/i.test(text)) return null;
  const n = Number(text);
  return Number.isFinite(n) ? n : null;
}

/** Parses a query value against its schema entry; out-of-range numbers are clamped (and say so). */
export function decodeValue(def: ParamDef, text: string): Checked {
  switch (def.type) {
    case 'number': {
      const n = parseNumber(text);
      return n === null ? { ok: false, error: `${def.id} must be a number` } : checkValue(def, n);
    }
    case 'boolean':
      if (text === '1' || text === 'true') return { ok: true, value: true, clamped: false };
      if (text === '0' || text === 'false') return { ok: true, value: false, clamped: false };
      return { ok: false, error: `${def.id} must be 1 or 0` };
    case 'color': {
      const hex = text.replace(/^#/, '');
      if (!/^[0-9a-f]{6}$/i.test(hex)) return { ok: false, error: `${def.id} must be a colour of 6 hex digits, like ff8800` };
      return checkValue(def, `#${hex}`);
    }
    case 'enum':
      return checkValue(def, text);
    case 'vec3': {
      const parts = text.split(',').map(parseNumber);
      if (parts.length !== 3 || parts.some((p) => p === null)) return { ok: false, error: `${def.id} must be three numbers "x,y,z"` };
      return checkValue(def, parts as number[]);
    }
  }
}

export function sameValue(a: ParamValue, b: ParamValue): boolean {
  if (Array.isArray(a) && Array.isArray(b)) return a.length === b.length && a.every((x, i) => x === b[i]);
  return a === b;
}

/** The parameters a query gives explicitly (checked, clamped), with one warning per ignored or clamped key. */
export function readParamValues(search: URLSearchParams): { explicit: Partial<Params>; warnings: string[] } {
  const warnings: string[] = [];
  const explicit: Partial<ParamValues> = {};
  for (const def of PARAMS) {
    const text = search.get(def.id);
    if (text === null) continue;
    const c = decodeValue(def, text);
    if (!c.ok) warnings.push(`Ignored ${def.id}=${text} in the link: ${c.error}.`);
    else {
      explicit[def.id] = c.value;
      if (c.clamped) warnings.push(`${def.id}=${text} in the link is outside its range; using ${encodeValue(def, c.value)}.`);
    }
  }
  // bg=<hex> is a short alias of the `background` colour (bg=transparent is a page option).
  const bg = search.get('bg');
  const bgDef = PARAM_BY_ID.get('background');
  if (bg !== null && bg !== 'transparent' && bgDef && explicit[bgDef.id] === undefined) {
    const c = decodeValue(bgDef, bg.length === 3 || bg.length === 4 ? expandShortHex(bg) : bg);
    if (c.ok) explicit[bgDef.id] = c.value;
    else warnings.push(`Ignored bg=${bg} in the link: it must be a hex colour like 202020, or "transparent".`);
  }
  return { explicit: explicit as Partial<Params>, warnings };
}

function expandShortHex(text: string): string {
  const h = text.replace(/^#/, '');
  return h.length === 3 ? h.split('').map((c) => c + c).join('') : text;
}

/**
 * Writes into `out` every parameter that differs from any of `bases` (the defaults, the preset's
 * values: so that resetting a preset's parameter to the default survives the reload that
 * re-applies the preset).
 */
export function writeParamValues(out: URLSearchParams, params: Readonly<Params>, bases: readonly Readonly<Params>[]): void {
  for (const def of PARAMS) {
    const v = params[def.id];
    if (v === undefined) continue;
    if (bases.some((b) => !sameValue(v, b[def.id]))) out.set(def.id, encodeValue(def, v));
  }
}

/** Every key the value codec owns. */
export const PARAM_KEYS: readonly ParamId[] = PARAMS.map((p) => p.id);
