// patina.setLabLine()'s argument and lab().line: the lab's line (lab-line.ts) to and from the
// plain objects a script passes. In the lab's lazy chunk (current-series.ts), not first paint.

import type { LabLine } from './lab-line';

const finite = (v: unknown): v is number => typeof v === 'number' && Number.isFinite(v);
const pair = (v: unknown): v is [number, number] => Array.isArray(v) && v.length === 2 && v.every(finite);
const triple = (v: unknown): v is [number, number, number] => Array.isArray(v) && v.length === 3 && v.every(finite);

/**
 * patina.setLabLine()'s argument checked and turned into a line: `{ scanline: y, x? }`,
 * `{ from: [x, y], to: [x, y] }` (canvas CSS px), `{ a: [x, y, z], b: [x, y, z] }` (normalised model
 * space) or null (the default). Throws a TypeError naming what is wrong.
 */
export function parseLabLine(spec: unknown): LabLine | null {
  if (spec === null || spec === undefined) return null;
  if (typeof spec !== 'object') throw new TypeError('setLabLine takes { scanline: y, x? }, { from: [x, y], to: [x, y] }, { a: [x, y, z], b: [x, y, z] } or null');
  const s = spec as Record<string, unknown>;
  if ('scanline' in s) {
    if (!finite(s.scanline)) throw new TypeError('setLabLine({ scanline }) takes a canvas row in CSS pixels');
    if (s.x !== undefined && !finite(s.x)) throw new TypeError('setLabLine({ scanline, x }): x is a canvas column in CSS pixels');
    return { kind: 'scanline', y: s.scanline, ...(finite(s.x) ? { x: s.x } : {}) };
  }
  if ('from' in s || 'to' in s) {
    if (!pair(s.from) || !pair(s.to)) throw new TypeError('setLabLine({ from, to }) takes two canvas points [x, y] in CSS pixels');
    return { kind: 'screen', from: [s.from[0], s.from[1]], to: [s.to[0], s.to[1]] };
  }
  if (!triple(s.a) || !triple(s.b)) throw new TypeError('setLabLine({ a, b }) takes two points [x, y, z] in normalised model space');
  return { a: [s.a[0], s.a[1], s.a[2]], b: [s.b[0], s.b[1], s.b[2]] };
}

/** The line as setLabLine takes it back (lab().line). */
export function describeLabLine(line: LabLine): Record<string, unknown> {
  if (line.kind === 'scanline') return { kind: 'scanline', scanline: line.y, ...(line.x !== undefined ? { x: line.x } : {}) };
  if (line.kind === 'screen') return { kind: 'screen', from: [...line.from], to: [...line.to] };
  return { kind: 'plane', a: [...line.a], b: [...line.b] };
}
