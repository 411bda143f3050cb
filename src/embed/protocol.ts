// The postMessage protocol between a host page and an embedded Patina, version 1. Pure (no DOM):
// message validation, the origin policy and the reply / event envelopes. Nothing in a message is
// ever evaluated; every field is checked against a fixed shape and the parameter schema.
//
// Request  host → Patina: { api: "patina", version: 1, id, type, …payload }
//   set        { params: { id: value } }   all-or-nothing; out-of-range is an error, not a clamp
//   get        {}                           → { params, model, preset, camera }
//   preset     { name }                     → { params, model, preset, camera }
//   load       { url }                      bundled id, relative or http(s) URL → { model }
//   camera     { camera?: {yaw?, pitch?, distance?, target?, fovY?} | "home" } → the camera
//   screenshot { scale?: 0.25…4 }           → { dataUrl: "data:image/png;base64,…", width, height }
//   height     { source: string | null }    the live height function (GLSL text ≤ 8 KiB, compiled
//                                           as GLSL only; null: the built-in) → { ok, errors: [{ line, message }] }
// Reply    Patina → host: { api: "patina", version: 1, id, ok: true, result } | { …, ok: false, error }
// Event    Patina → host: { api: "patina", version: 1, event: "ready"|"change"|"load"|"error", data }

import { PARAM_BY_ID, type Params } from '../params/schema';
import { checkPartial } from '../params/validate';
import { PRESET_BY_ID } from '../params/presets';
import { checkCameraPose, type CameraPose } from '../params/camera-pose';
import { normaliseOrigin } from '../params/page-options';
import { modelRefProblem } from '../model-url';
import { HEIGHT_SOURCE_MAX_BYTES } from '../params/height-source';

export const API_NAME = 'patina';
export const API_VERSION = 1;
export const MAX_SCREENSHOT_SCALE = 4;

export type RequestId = string | number;

export type Request =
  | { id: RequestId; type: 'set'; params: Partial<Params> }
  | { id: RequestId; type: 'get' }
  | { id: RequestId; type: 'preset'; name: string }
  | { id: RequestId; type: 'load'; url: string }
  | { id: RequestId; type: 'camera'; camera: Partial<CameraPose> | 'home' | null }
  | { id: RequestId; type: 'screenshot'; scale: number }
  | { id: RequestId; type: 'export'; size: number }
  | { id: RequestId; type: 'height'; source: string | null };

export type RequestType = Request['type'];

export type Parsed = { ok: true; request: Request } | { ok: false; id: RequestId | null; error: string };

export type EventName = 'ready' | 'change' | 'load' | 'error';

export interface Reply {
  api: typeof API_NAME;
  version: typeof API_VERSION;
  id: RequestId | null;
  ok: boolean;
  result?: unknown;
  error?: string;
}

export interface EventMessage {
  api: typeof API_NAME;
  version: typeof API_VERSION;
  event: EventName;
  data: unknown;
}

const ENVELOPE = ['api', 'version', 'id', 'type'];
const PAYLOAD: Record<RequestType, string[]> = {
  set: ['params'],
  get: [],
  preset: ['name'],
  load: ['url'],
  camera: ['camera'],
  screenshot: ['scale'],
  export: ['size'],
  height: ['source'],
};

/** Texture sizes an `export` request may ask for (as the page's Export worn GLB). */
export const EXPORT_REQUEST_SIZES: readonly number[] = [512, 1024, 2048, 4096];

const isPlainObject = (v: unknown): v is Record<string, unknown> =>
  typeof v === 'object' && v !== null && !Array.isArray(v) && (Object.getPrototypeOf(v) === Object.prototype || Object.getPrototypeOf(v) === null);

const finite = (v: unknown): v is number => typeof v === 'number' && Number.isFinite(v);

function validId(v: unknown): v is RequestId {
  return (typeof v === 'string' && v.length > 0 && v.length <= 200) || (finite(v) && Number.isSafeInteger(v));
}

/** Validates one incoming message. Never throws. */
export function parseRequest(data: unknown): Parsed {
  if (!isPlainObject(data)) return { ok: false, id: null, error: 'a request must be an object { api: "patina", version: 1, id, type, … }' };
  const id = validId(data.id) ? data.id : null;
  const fail = (error: string): Parsed => ({ ok: false, id, error });
  if (data.api !== API_NAME) return fail('a request must have api: "patina"');
  if (data.version !== API_VERSION) return fail(`unsupported API version ${JSON.stringify(data.version)}; this Patina speaks version ${API_VERSION}`);
  if (id === null) return fail('a request needs an id: a non-empty string (≤ 200 characters) or an integer');
  const type = data.type;
  if (typeof type !== 'string' || !Object.prototype.hasOwnProperty.call(PAYLOAD, type)) {
    return fail(`unknown request type ${JSON.stringify(type)}; known: ${Object.keys(PAYLOAD).join(', ')}`);
  }
  const allowed = new Set([...ENVELOPE, ...PAYLOAD[type as RequestType]]);
  for (const k of Object.keys(data)) if (!allowed.has(k)) return fail(`unknown key "${k}" in a ${type} request`);

  switch (type as RequestType) {
    case 'set': {
      const problem = checkStrict(data.params);
      return problem ? fail(problem) : { ok: true, request: { id, type: 'set', params: checkPartial(data.params).values } };
    }
    case 'get':
      return { ok: true, request: { id, type: 'get' } };
    case 'preset': {
      const name = data.name;
      if (typeof name !== 'string' || !PRESET_BY_ID.has(name)) {
        return fail(`unknown preset ${JSON.stringify(name)}; known: ${[...PRESET_BY_ID.keys()].join(', ')}`);
      }
      return { ok: true, request: { id, type: 'preset', name } };
    }
    case 'load': {
      const problem = modelRefProblem(data.url);
      return problem ? fail(problem) : { ok: true, request: { id, type: 'load', url: data.url as string } };
    }
    case 'camera': {
      if (data.camera === undefined) return { ok: true, request: { id, type: 'camera', camera: null } };
      if (data.camera === 'home') return { ok: true, request: { id, type: 'camera', camera: 'home' } };
      const c = checkCameraPose(data.camera, 'strict', { partial: true });
      return c.ok ? { ok: true, request: { id, type: 'camera', camera: c.camera } } : fail(c.error);
    }
    case 'screenshot': {
      const scale = data.scale ?? 1;
      if (!finite(scale) || scale < 0.25 || scale > MAX_SCREENSHOT_SCALE) return fail(`scale must be a number from 0.25 to ${MAX_SCREENSHOT_SCALE}`);
      return { ok: true, request: { id, type: 'screenshot', scale } };
    }
    case 'export': {
      const size = data.size ?? 2048;
      if (!finite(size) || !EXPORT_REQUEST_SIZES.includes(size)) return fail(`size must be one of ${EXPORT_REQUEST_SIZES.join(', ')}`);
      return { ok: true, request: { id, type: 'export', size } };
    }
    case 'height': {
      const source = data.source;
      if (source !== null && typeof source !== 'string') return fail('source must be the GLSL text of float height(vec3 p) { … }, or null for the built-in height');
      if (typeof source === 'string' && new TextEncoder().encode(source).length > HEIGHT_SOURCE_MAX_BYTES) return fail(`source is larger than ${HEIGHT_SOURCE_MAX_BYTES} bytes`);
      return { ok: true, request: { id, type: 'height', source } };
    }
  }
}

/**
 * `set` is all-or-nothing and strict: unknown ids, wrong types, numbers outside their range and
 * non-integers for integer parameters are all errors. Returns the error text or null.
 */
export function checkStrict(params: unknown): string | null {
  if (!isPlainObject(params)) return 'params must be an object of { id: value }';
  if (Object.keys(params).length === 0) return 'params is empty';
  const checked = checkPartial(params);
  const errors = [...checked.errors];
  for (const id of checked.clamped) {
    const def = PARAM_BY_ID.get(id)!;
    const v = params[id];
    if (def.type === 'number' && finite(v) && v >= def.min && v <= def.max) errors.push(`${id} must be an integer`);
    else if (def.type === 'number' || def.type === 'vec3') errors.push(`${id} is out of range: it must be between ${def.min} and ${def.max}`);
    else errors.push(`${id} is out of range`);
  }
  return errors.length ? errors.join('; ') : null;
}

export function reply(id: RequestId | null, result: { ok: true; result: unknown } | { ok: false; error: string }): Reply {
  return { api: API_NAME, version: API_VERSION, id, ...result };
}

export function eventMessage(event: EventName, data: unknown): EventMessage {
  return { api: API_NAME, version: API_VERSION, event, data };
}

/**
 * Who may talk to this embed. By default only the embedding parent window's origin (learnt from
 * location.ancestorOrigins or document.referrer, or else from the parent's first message);
 * `allowOrigin=` narrows that to a list. The caller also checks that the message's source is the
 * parent window. Opaque ("null") origins are never accepted: a reply could not be addressed.
 */
export class OriginPolicy {
  private parent: string | null;

  constructor(
    parentOrigin: string | null,
    private readonly allowList: readonly string[] = [],
  ) {
    this.parent = parentOrigin ? normaliseOrigin(parentOrigin) : null;
  }

  get parentOrigin(): string | null {
    return this.parent;
  }

  /** Whether a message from the parent window with this origin is accepted. */
  accepts(origin: string): boolean {
    if (!origin || origin === 'null') return false;
    if (this.allowList.length && !this.allowList.includes(origin)) return false;
    if (this.parent && origin !== this.parent) return false;
    return true;
  }

  /**
   * Whether this origin may ask for large results (the `export` request): only an origin the
   * embed's allowOrigin= lists by name, never merely the parent that happens to embed it.
   */
  allowsLargeResults(origin: string): boolean {
    return this.accepts(origin) && this.allowList.includes(origin);
  }

  /** Records the origin of an accepted message from the parent (when it was not known). */
  learn(origin: string): void {
    if (!this.parent && this.accepts(origin)) this.parent = origin;
  }

  /** targetOrigins for events: the parent's if known and allowed, else each allowed origin. */
  eventTargets(): string[] {
    if (this.parent) return this.accepts(this.parent) ? [this.parent] : [];
    return [...this.allowList];
  }
}
