// Shareable state ↔ URL query. Pure (no DOM, no GL): URLSearchParams exists in Node too.
//
// The query holds every parameter that differs from its default (keys are the schema ids, which
// never change), the model, the camera and the preset:
//   numbers as JavaScript prints them (exact round trip), booleans 1/0, colours as 6 hex digits
//   without '#', enums by value, vec3 as "x,y,z", `model=<bundled id or URL>`,
//   `cam=yaw,pitch,distance,tx,ty,tz`, `preset=<id>`.
// Reading is defaults → preset → explicit parameters, so explicit values override the preset.
// Page options (`embed`, `controls`, `zoom`, `bg`, `allowOrigin`, …) are read here too but never
// written: a URL rewrite keeps them, and every other key it does not own, as they were.

import { PARAMS, PARAM_BY_ID, defaults, type ParamDef, type ParamValue, type Params } from './schema';
import { checkValue, type Checked } from './validate';
import { PRESET_BY_ID, presetParams } from './presets';
import { DEFAULT_CAMERA, MAX_DISTANCE, MAX_FOV, MIN_DISTANCE, MIN_FOV, PITCH_LIMIT, wrapDegrees } from '../scene/camera';

/** Query keys that are not schema ids. A schema id must never take one of these names. */
export const RESERVED_KEYS: readonly string[] = [
  'model', 'cam', 'preset', 'embed', 'controls', 'zoom', 'bg', 'allowOrigin', 'bench', 'w', 'h', 't',
];

/** The camera as the URL and the settings file carry it (fovY is optional: the default is 45°). */
export interface CameraPose {
  yaw: number;
  pitch: number;
  distance: number;
  target: [number, number, number];
  fovY?: number;
}

export interface ShareState {
  params: Readonly<Params>;
  /** Bundled model id or URL; null for a model opened from local files (not linkable). */
  model: string | null;
  /** null when the camera is at the model's home view. */
  camera: CameraPose | null;
  preset: string | null;
}

// --- values -----------------------------------------------------------------------------------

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

function parseNumber(text: string): number | null {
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

function sameValue(a: ParamValue, b: ParamValue): boolean {
  if (Array.isArray(a) && Array.isArray(b)) return a.length === b.length && a.every((x, i) => x === b[i]);
  return a === b;
}

// --- model and camera ---------------------------------------------------------------------------

/**
 * A model reference from outside (URL, settings file, postMessage): a bundled id or a relative or
 * http(s) URL. Returns an error text, or null when it is acceptable.
 */
export function checkModelRef(ref: unknown): string | null {
  if (typeof ref !== 'string' || !ref.trim()) return 'the model must be a bundled model id or a URL';
  if (ref.length > 2048) return 'the model URL is longer than 2048 characters';
  // eslint-disable-next-line no-control-regex
  if (/[\u0000-\u001f\u007f]/.test(ref)) return 'the model URL contains control characters';
  const scheme = /^([a-z][a-z0-9+.-]*):/i.exec(ref.trim());
  if (scheme && !/^https?$/i.test(scheme[1])) return `the model URL must be http(s) or relative, not "${scheme[1]}:"`;
  return null;
}

const round = (x: number, digits: number): number => {
  const r = Number(x.toFixed(digits));
  return r === 0 ? 0 : r; // no "-0"
};

/** `yaw,pitch,distance,tx,ty,tz` rounded to 4 decimals (≤ 0.0001° or unit: invisible). */
export function encodeCamera(c: CameraPose): string {
  const parts = [c.yaw, c.pitch, c.distance, ...c.target].map((x) => String(round(x, 4)));
  if (c.fovY !== undefined && Math.abs(c.fovY - DEFAULT_CAMERA.fovY) > 1e-6) parts.push(String(round(c.fovY, 4)));
  return parts.join(',');
}

export function decodeCamera(text: string): { ok: true; camera: CameraPose } | { ok: false; error: string } {
  const parts = text.split(',').map(parseNumber);
  if ((parts.length !== 6 && parts.length !== 7) || parts.some((p) => p === null)) {
    return { ok: false, error: 'cam must be six numbers "yaw,pitch,distance,tx,ty,tz"' };
  }
  const [yaw, pitch, distance, tx, ty, tz, fovY] = parts as number[];
  return { ok: true, camera: clampCamera({ yaw, pitch, distance, target: [tx, ty, tz], ...(fovY !== undefined ? { fovY } : {}) }) };
}

/** The camera's own limits, applied to a pose from outside. */
export function clampCamera(c: CameraPose): CameraPose {
  const clamp = (v: number, lo: number, hi: number): number => Math.min(hi, Math.max(lo, v));
  const out: CameraPose = {
    yaw: wrapDegrees(c.yaw),
    pitch: clamp(c.pitch, -PITCH_LIMIT, PITCH_LIMIT),
    distance: clamp(c.distance, MIN_DISTANCE, MAX_DISTANCE),
    target: [clamp(c.target[0], -1000, 1000), clamp(c.target[1], -1000, 1000), clamp(c.target[2], -1000, 1000)],
  };
  if (c.fovY !== undefined) out.fovY = clamp(c.fovY, MIN_FOV, MAX_FOV);
  return out;
}

// --- the whole query --------------------------------------------------------------------------

export interface UrlRead {
  preset: string | null;
  /** Parameters given explicitly in the query (checked, clamped). */
  explicit: Partial<Params>;
  /** defaults ← preset ← explicit. */
  params: Params;
  /** The model to open: explicit `model=`, else the preset's model, else null (the app's default). */
  model: string | null;
  camera: CameraPose | null;
  /** Plain-language problems, one per ignored or clamped key (shown in the page). */
  warnings: string[];
}

/** Values of a preset on top of the defaults (unknown preset → the defaults). */
export function presetBase(presetId: string | null): Params {
  const preset = presetId ? PRESET_BY_ID.get(presetId) : undefined;
  return preset ? presetParams(preset) : defaults();
}

export function readUrl(search: URLSearchParams): UrlRead {
  const warnings: string[] = [];
  let preset: string | null = search.get('preset');
  if (preset !== null && !PRESET_BY_ID.has(preset)) {
    warnings.push(`Unknown preset "${preset}" in the link; using the defaults. Known presets: ${[...PRESET_BY_ID.keys()].join(', ')}.`);
    preset = null;
  }
  const explicit: Partial<Params> = {};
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
  const params = { ...presetBase(preset), ...explicit } as Params;

  let model: string | null = search.get('model');
  if (model === null && preset) model = PRESET_BY_ID.get(preset)?.model ?? null;

  let camera: CameraPose | null = null;
  const cam = search.get('cam');
  if (cam !== null) {
    const c = decodeCamera(cam);
    if (c.ok) camera = c.camera;
    else warnings.push(`Ignored cam=${cam} in the link: ${c.error}.`);
  }
  return { preset, explicit, params, model, camera, warnings };
}

function expandShortHex(text: string): string {
  const h = text.replace(/^#/, '');
  return h.length === 3 ? h.split('').map((c) => c + c).join('') : text;
}

/**
 * Writes `state` into a copy of `base`, keeping the keys this module does not own. A parameter is
 * written when it differs from its default, or from the preset's value (so that resetting a
 * preset's parameter to the default survives the reload that re-applies the preset).
 */
export function writeUrl(base: URLSearchParams, state: ShareState, options: { defaultModel?: string } = {}): URLSearchParams {
  const out = new URLSearchParams();
  const owned = new Set<string>(['model', 'cam', 'preset', ...PARAMS.map((p) => p.id)]);
  for (const [k, v] of base) {
    if (owned.has(k)) continue;
    if (k === 'bg' && v !== 'transparent') continue; // a colour alias: the background parameter carries it now
    out.append(k, v);
  }
  const d = defaults();
  const presetValues = presetBase(state.preset);
  if (state.preset) out.set('preset', state.preset);
  // Without `model=` the reader opens the preset's model, else the app's default.
  const implied = (state.preset ? PRESET_BY_ID.get(state.preset)?.model : undefined) ?? options.defaultModel;
  if (state.model && state.model !== implied) out.set('model', state.model);
  for (const def of PARAMS) {
    const v = state.params[def.id];
    if (v === undefined) continue;
    if (!sameValue(v, d[def.id]) || !sameValue(v, presetValues[def.id])) out.set(def.id, encodeValue(def, v));
  }
  if (state.camera) out.set('cam', encodeCamera(state.camera));
  return out;
}

/** `?a=1&b=2` (or '' when empty), with commas and colons left readable. */
export function queryString(search: URLSearchParams): string {
  const s = search.toString().replace(/%2C/gi, ',').replace(/%3A/gi, ':').replace(/%2F/gi, '/');
  return s ? `?${s}` : '';
}

// --- page options -----------------------------------------------------------------------------

export interface PageOptions {
  /** `embed=1`: no panel, a small overlay. */
  embed: boolean;
  /** `controls=0`: no UI at all (panel, toolbar, overlay). */
  controls: boolean;
  /** `zoom=0`: the wheel scrolls the host page. */
  zoom: boolean;
  /** `bg=transparent`. */
  transparent: boolean;
  /** `t=<seconds>`: the animation clock frozen at that moment (null: running from 0). */
  time: number | null;
  /** `allowOrigin=a,b`: origins the postMessage API accepts (empty = the embedding parent's). */
  allowOrigins: string[];
  warnings: string[];
}

export function readPageOptions(search: URLSearchParams): PageOptions {
  const warnings: string[] = [];
  const allowOrigins: string[] = [];
  for (const raw of search.getAll('allowOrigin').flatMap((v) => v.split(/[\s,]+/)).filter(Boolean)) {
    const origin = normaliseOrigin(raw);
    if (origin) allowOrigins.push(origin);
    else warnings.push(`Ignored allowOrigin "${raw}": it must be an origin like https://example.com.`);
  }
  return {
    embed: search.get('embed') === '1',
    controls: search.get('controls') !== '0',
    zoom: search.get('zoom') !== '0',
    transparent: search.get('bg') === 'transparent',
    time: readTime(search.get('t'), warnings),
    allowOrigins,
    warnings,
  };
}

function readTime(raw: string | null, warnings: string[]): number | null {
  if (raw === null) return null;
  const t = Number(raw);
  if (raw.trim() !== '' && Number.isFinite(t) && t >= 0) return t;
  warnings.push(`Ignored t="${raw}": it must be a time in seconds, 0 or more.`);
  return null;
}

/** "https://Example.com:443/" → "https://example.com"; null unless http(s) with a host. */
export function normaliseOrigin(text: string): string | null {
  try {
    const u = new URL(text);
    if ((u.protocol !== 'http:' && u.protocol !== 'https:') || !u.host) return null;
    return u.origin;
  } catch {
    return null;
  }
}
