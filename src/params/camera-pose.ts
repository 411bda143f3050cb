// The one check of a camera pose from outside. postMessage is strict (out of range is an error, so
// a host learns of its mistake); links and settings files clamp (an old or hand-edited link still
// opens) and say which fields moved. The limits are the camera's own (scene/camera.ts). Also the
// pose's URL form, `cam=yaw,pitch,distance,tx,ty,tz[,fovY]`. Pure (no DOM).

import {
  DEFAULT_CAMERA, MAX_DISTANCE, MAX_FOV, MIN_DISTANCE, MIN_FOV, PITCH_LIMIT, TARGET_LIMIT, YAW_LIMIT, wrapDegrees,
} from '../scene/camera';
import { parseNumber } from './url';

/** The camera as links, settings files and messages carry it (fovY is optional: the default is 45°). */
export interface CameraPose {
  yaw: number;
  pitch: number;
  distance: number;
  target: [number, number, number];
  fovY?: number;
}

export type PoseMode = 'strict' | 'clamp';

/** `clamped` names the fields a clamping check moved into range (yaw wrapping is not a change). */
export type PoseCheck<T> = { ok: true; camera: T; clamped: string[] } | { ok: false; error: string };

type Scalar = 'yaw' | 'pitch' | 'distance' | 'fovY';

/** The range of each field; yaw is only bounded against nonsense (it wraps). */
export const POSE_LIMITS: Readonly<Record<Scalar | 'target', readonly [number, number]>> = {
  yaw: [-YAW_LIMIT, YAW_LIMIT],
  pitch: [-PITCH_LIMIT, PITCH_LIMIT],
  distance: [MIN_DISTANCE, MAX_DISTANCE],
  fovY: [MIN_FOV, MAX_FOV],
  target: [-TARGET_LIMIT, TARGET_LIMIT],
};

const SCALARS: readonly Scalar[] = ['yaw', 'pitch', 'distance', 'fovY'];
const REQUIRED: readonly (keyof CameraPose)[] = ['yaw', 'pitch', 'distance', 'target'];

const isPlainObject = (v: unknown): v is Record<string, unknown> =>
  typeof v === 'object' && v !== null && !Array.isArray(v) && [Object.prototype, null].includes(Object.getPrototypeOf(v));

const finite = (v: unknown): v is number => typeof v === 'number' && Number.isFinite(v);

const clamp = (v: number, [lo, hi]: readonly [number, number]): number => Math.min(hi, Math.max(lo, v));

/**
 * Checks a pose: keys, types and ranges. A full pose needs yaw, pitch, distance and target;
 * `{ partial: true }` accepts any subset (a postMessage `camera` request moves only what it names).
 */
export function checkCameraPose(input: unknown, mode: PoseMode): PoseCheck<CameraPose>;
export function checkCameraPose(input: unknown, mode: PoseMode, options: { partial: true }): PoseCheck<Partial<CameraPose>>;
export function checkCameraPose(input: unknown, mode: PoseMode, options: { partial?: boolean } = {}): PoseCheck<Partial<CameraPose>> {
  const fail = (error: string): PoseCheck<never> => ({ ok: false, error });
  if (!isPlainObject(input)) {
    return fail(options.partial
      ? 'camera must be an object { yaw?, pitch?, distance?, target?, fovY? } or "home"'
      : 'camera must be an object { yaw, pitch, distance, target: [x, y, z] }');
  }
  for (const k of Object.keys(input)) if (k !== 'target' && !(SCALARS as readonly string[]).includes(k)) return fail(`unknown camera key "${k}"`);
  if (!options.partial) for (const k of REQUIRED) if (input[k] === undefined) return fail(`camera ${k} is missing`);

  const out: Partial<CameraPose> = {};
  const clamped: string[] = [];
  for (const k of SCALARS) {
    const v = input[k];
    if (v === undefined) continue;
    if (!finite(v)) return fail(`camera ${k} must be a finite number`);
    const [lo, hi] = POSE_LIMITS[k];
    if (mode === 'strict') {
      if (v < lo || v > hi) return fail(`camera ${k} is out of range: it must be between ${lo} and ${hi}`);
      out[k] = v;
    } else if (k === 'yaw') out.yaw = wrapDegrees(v);
    else {
      out[k] = clamp(v, POSE_LIMITS[k]);
      if (out[k] !== v) clamped.push(k);
    }
  }
  const t = input.target;
  if (t !== undefined) {
    const [lo, hi] = POSE_LIMITS.target;
    if (!Array.isArray(t) || t.length !== 3 || !t.every(finite)) return fail('camera target must be three finite numbers');
    if (mode === 'strict' && t.some((x) => x < lo || x > hi)) return fail(`camera target must be three numbers between ${lo} and ${hi}`);
    out.target = [clamp(t[0], POSE_LIMITS.target), clamp(t[1], POSE_LIMITS.target), clamp(t[2], POSE_LIMITS.target)];
    if (out.target.some((x, i) => x !== t[i])) clamped.push('target');
  }
  return { ok: true, camera: out, clamped };
}

const round = (x: number, digits: number): number => {
  const r = Number(x.toFixed(digits));
  return r === 0 ? 0 : r; // no "-0"
};

/** `yaw,pitch,distance,tx,ty,tz` rounded to 4 decimals (≤ 0.0001° or unit: invisible), then fovY if not 45°. */
export function encodeCamera(c: CameraPose): string {
  const parts = [c.yaw, c.pitch, c.distance, ...c.target].map((x) => String(round(x, 4)));
  if (c.fovY !== undefined && Math.abs(c.fovY - DEFAULT_CAMERA.fovY) > 1e-6) parts.push(String(round(c.fovY, 4)));
  return parts.join(',');
}

/** Reads `cam=`; out-of-range fields are clamped (named in `clamped`, for the link's warning). */
export function decodeCamera(text: string): PoseCheck<CameraPose> {
  const parts = text.split(',').map(parseNumber);
  if ((parts.length !== 6 && parts.length !== 7) || parts.some((p) => p === null)) {
    return { ok: false, error: 'cam must be six numbers "yaw,pitch,distance,tx,ty,tz"' };
  }
  const [yaw, pitch, distance, tx, ty, tz, fovY] = parts as number[];
  return checkCameraPose({ yaw, pitch, distance, target: [tx, ty, tz], ...(fovY !== undefined ? { fovY } : {}) }, 'clamp');
}
