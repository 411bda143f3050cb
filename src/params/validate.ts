// Checks one incoming value against its schema entry. Used by the store, the URL reader,
// settings import and the postMessage API, so all of them refuse the same things the same way.

import { PARAM_BY_ID, type ParamDef, type ParamId, type ParamValue, type ParamValues, type Params, type Vec3Value } from './schema';

export type Checked = { ok: true; value: ParamValue; clamped: boolean } | { ok: false; error: string };

const HEX = /^#[0-9a-f]{6}$/i;

function clampNumber(def: { min: number; max: number }, n: number): number {
  return Math.min(def.max, Math.max(def.min, n));
}

export function checkValue(def: ParamDef, value: unknown): Checked {
  switch (def.type) {
    case 'number': {
      if (typeof value !== 'number' || !Number.isFinite(value)) return { ok: false, error: `${def.id} must be a finite number` };
      let n = clampNumber(def, value);
      if (def.integer) n = Math.round(n);
      return { ok: true, value: n, clamped: n !== value };
    }
    case 'boolean':
      if (typeof value !== 'boolean') return { ok: false, error: `${def.id} must be true or false` };
      return { ok: true, value, clamped: false };
    case 'color':
      if (typeof value !== 'string' || !HEX.test(value)) return { ok: false, error: `${def.id} must be a colour like "#ff8800"` };
      return { ok: true, value: value.toLowerCase(), clamped: false };
    case 'enum':
      if (typeof value !== 'string' || !def.options.some((o) => o.value === value)) {
        return { ok: false, error: `${def.id} must be one of ${def.options.map((o) => o.value).join(', ')}` };
      }
      return { ok: true, value, clamped: false };
    case 'vec3': {
      if (!Array.isArray(value) || value.length !== 3 || !value.every((x) => typeof x === 'number' && Number.isFinite(x))) {
        return { ok: false, error: `${def.id} must be three finite numbers` };
      }
      const v = value.map((x: number) => clampNumber(def, x)) as Vec3Value;
      return { ok: true, value: v, clamped: v.some((x, i) => x !== value[i]) };
    }
  }
}

export interface CheckedPartial {
  /** The accepted values (each checked against its own entry, so it has its parameter's type). */
  values: Partial<Params>;
  errors: string[];
  clamped: ParamId[];
}

/** Validates a whole partial object; unknown keys are errors, never silently dropped. */
export function checkPartial(input: unknown): CheckedPartial {
  const values: Partial<ParamValues> = {};
  const out: CheckedPartial = { values: values as Partial<Params>, errors: [], clamped: [] };
  if (typeof input !== 'object' || input === null || Array.isArray(input)) {
    out.errors.push('parameters must be an object of { id: value }');
    return out;
  }
  for (const [id, value] of Object.entries(input)) {
    const def = PARAM_BY_ID.get(id);
    if (!def) {
      out.errors.push(`unknown parameter "${id}"`);
      continue;
    }
    const c = checkValue(def, value);
    if (c.ok) {
      values[def.id] = c.value;
      if (c.clamped) out.clamped.push(def.id);
    } else out.errors.push(c.error);
  }
  return out;
}
