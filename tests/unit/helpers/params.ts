// Schema-generic helpers for the parameter tests.

import { type ParamDef, type ParamId, type ParamValue, type ParamValues, type Params } from '../../../src/params/schema';

/** A valid value different from the default, for every kind of parameter. */
export function otherValue(def: ParamDef, k = 0): ParamValue {
  switch (def.type) {
    case 'number': {
      const span = def.max - def.min;
      let v = def.min + span * (k % 2 ? 0.3 : 0.7);
      if (def.integer) v = Math.round(v);
      if (v === def.default) v = def.default === def.max ? def.min : def.max;
      return v;
    }
    case 'boolean':
      return !def.default;
    case 'color':
      return def.default === '#123abc' ? '#456def' : '#123abc';
    case 'enum':
      return def.options.find((o) => o.value !== def.default)?.value ?? def.default;
    case 'vec3':
      return [def.min, def.max, (def.min + def.max) / 2 + def.step] as [number, number, number];
  }
}

/** Writes a value by id (a test picks ids generically; the value is valid for that id by construction). */
export function setValue(params: Params, id: ParamId, value: ParamValue): void {
  (params as ParamValues)[id] = value;
}

/** Reads a value by an id known only as a string (from Object.entries of a preset). */
export function valueOf(params: Readonly<Params>, id: string): ParamValue {
  return (params as Readonly<Record<string, ParamValue>>)[id];
}
