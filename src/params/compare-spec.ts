// The text of `?compare=` and `?sweep=` (and of patina.compare / patina.sweep): what side B of a
// split view is, and which parameter values a sweep sheet lays out. Pure (no DOM, no GL); values
// are read with the link's codec (url.ts) and checked by the schema (validate.ts), but where a
// link would clamp, a comparison refuses: a sheet labelled 1.5 that shows 1 would mislead.

import { PARAM_BY_ID, type ParamId, type ParamValue, type Params, type SchemaParam } from './schema';
import { decodeValue, encodeValue } from './url';
import { PRESET_BY_ID } from './presets';
import { presetBase } from './url-preset';

export type CompareSpec =
  | { kind: 'preset'; text: string; preset: string; label: string }
  | { kind: 'param'; text: string; id: ParamId; value: ParamValue; label: string };

export type Parsed<T> = { ok: true; spec: T } | { ok: false; error: string };

/** One value of a parameter as typed in a spec: decoded and refused when out of range. */
function readValue(def: SchemaParam, text: string): { ok: true; value: ParamValue } | { ok: false; error: string } {
  const c = decodeValue(def, text.trim());
  if (!c.ok) return { ok: false, error: c.error };
  if (c.clamped) {
    const range = 'min' in def ? ` (${def.min} to ${def.max}${'integer' in def && def.integer ? ', whole numbers' : ''})` : '';
    return { ok: false, error: `${def.id}=${text.trim()} is out of range${range}` };
  }
  return { ok: true, value: c.value };
}

function paramDef(id: string): SchemaParam | null {
  return PARAM_BY_ID.get(id.trim()) ?? null;
}

/** `fig12-phong` (a preset) or `shading:phong` (one parameter changed). */
export function parseCompareSpec(text: string): Parsed<CompareSpec> {
  const t = text.trim();
  if (!t) return { ok: false, error: 'compare needs a preset id (compare=fig12-phong) or one parameter change (compare=shading:phong)' };
  const colon = t.indexOf(':');
  if (colon < 0) {
    const preset = PRESET_BY_ID.get(t);
    if (!preset) return { ok: false, error: `unknown preset "${t}" to compare with (known: ${[...PRESET_BY_ID.keys()].join(', ')})` };
    return { ok: true, spec: { kind: 'preset', text: t, preset: t, label: preset.label } };
  }
  const id = t.slice(0, colon).trim();
  const def = paramDef(id);
  if (!def) return { ok: false, error: `unknown parameter "${id}" to compare` };
  const v = readValue(def, t.slice(colon + 1));
  if (!v.ok) return { ok: false, error: v.error };
  return { ok: true, spec: { kind: 'param', text: t, id: def.id, value: v.value, label: `${def.id} = ${encodeValue(def, v.value)}` } };
}

/** Side B's parameters: the preset's own (on the defaults), or the current ones with the one change. */
export function compareParams(spec: CompareSpec, current: Readonly<Params>): Params {
  if (spec.kind === 'preset') return presetBase(spec.preset);
  return { ...current, [spec.id]: spec.value } as Params;
}

export interface SweepAxis {
  id: ParamId;
  values: ParamValue[];
  /** The values as the spec wrote them (labels). */
  labels: string[];
}

export interface SweepSpec {
  text: string;
  /** One or two axes: the first runs across (columns), the second down (rows). */
  axes: SweepAxis[];
}

/** Most values on one axis, and tiles on a sheet: more would be too small to read. */
export const MAX_SWEEP_VALUES = 8;
export const MAX_SWEEP_TILES = 36;

/** `bumpThreshold:0.3,0.2,0.1` or `metallic:0,0.5,1;roughness:0.1,0.5,0.9`. */
export function parseSweepSpec(text: string): Parsed<SweepSpec> {
  const t = text.trim();
  const parts = t.split(';').map((p) => p.trim()).filter(Boolean);
  if (!parts.length) return { ok: false, error: 'sweep needs one or two parameters with their values, like sweep=bumpThreshold:0.3,0.2,0.1' };
  if (parts.length > 2) return { ok: false, error: `a sweep has one or two axes, not ${parts.length}` };
  const axes: SweepAxis[] = [];
  for (const part of parts) {
    const colon = part.indexOf(':');
    if (colon < 0) return { ok: false, error: `"${part}" needs its values after a colon, like ${part}:0,0.5,1` };
    const id = part.slice(0, colon).trim();
    const def = paramDef(id);
    if (!def) return { ok: false, error: `unknown parameter "${id}" to sweep` };
    if (def.type === 'vec3') return { ok: false, error: `${def.id} is a vector (x,y,z) and cannot be swept; sweep a number, switch, colour or choice` };
    if (axes.some((a) => a.id === def.id)) return { ok: false, error: `${def.id} is on both axes of the sweep` };
    const texts = part.slice(colon + 1).split(',').map((v) => v.trim());
    if (!texts.length || texts.some((v) => !v)) return { ok: false, error: `${def.id} needs a comma-separated list of values` };
    if (texts.length > MAX_SWEEP_VALUES) return { ok: false, error: `${def.id} has ${texts.length} values; a sweep takes at most ${MAX_SWEEP_VALUES} per axis` };
    const values: ParamValue[] = [];
    for (const v of texts) {
      const r = readValue(def, v);
      if (!r.ok) return { ok: false, error: r.error };
      values.push(r.value);
    }
    axes.push({ id: def.id, values, labels: texts });
  }
  const tiles = axes.reduce((n, a) => n * a.values.length, 1);
  if (tiles > MAX_SWEEP_TILES) return { ok: false, error: `the sweep has ${tiles} tiles; at most ${MAX_SWEEP_TILES} fit on a sheet` };
  return { ok: true, spec: { text: t, axes } };
}

export interface SweepCell {
  /** Column and row on the sheet. */
  column: number;
  row: number;
  values: Partial<Params>;
  /** "metallic 0.5 · roughness 0.1" */
  label: string;
  /** The values only, "0.5 · 0.1" (under the tile; the sheet's title names the parameters). */
  short: string;
}

/**
 * The sheet's cells, row by row. Two axes: the first across, the second down. One axis: its values
 * in reading order over `columns` columns (the sheet picks the count that gives the biggest tiles).
 */
export function sweepCells(spec: SweepSpec, columns?: number): SweepCell[] {
  const [a, b] = spec.axes;
  const cells: SweepCell[] = [];
  if (!b) {
    const cols = Math.max(1, Math.min(columns ?? a.values.length, a.values.length));
    a.values.forEach((v, i) => cells.push({ column: i % cols, row: Math.floor(i / cols), values: { [a.id]: v } as Partial<Params>, label: `${a.id} ${a.labels[i]}`, short: a.labels[i] }));
    return cells;
  }
  b.values.forEach((vb, row) =>
    a.values.forEach((va, column) =>
      cells.push({ column, row, values: { [a.id]: va, [b.id]: vb } as Partial<Params>, label: `${a.id} ${a.labels[column]} · ${b.id} ${b.labels[row]}`, short: `${a.labels[column]} · ${b.labels[row]}` }),
    ),
  );
  return cells;
}

/** The sheet's title: "metallic (across) × roughness (down)", or the one parameter. */
export function sweepTitle(spec: SweepSpec): string {
  const [a, b] = spec.axes;
  return b ? `${a.id} (across) × ${b.id} (down)` : a.id;
}

/** The sheet's grid size for a spec: two axes fix it; one axis fills `columns` columns. */
export function sweepGrid(spec: SweepSpec, columns?: number): { columns: number; rows: number } {
  const [a, b] = spec.axes;
  if (b) return { columns: a.values.length, rows: b.values.length };
  const cols = Math.max(1, Math.min(columns ?? a.values.length, a.values.length));
  return { columns: cols, rows: Math.ceil(a.values.length / cols) };
}
