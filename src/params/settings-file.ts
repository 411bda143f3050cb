// Export / import of all settings as a JSON file. Pure (no DOM).
//
// A file is { format: "patina-settings", version: 1, params: { id: value, … }, model, camera,
// preset, height } (height: the live height function's GLSL, or null; optional). Import is careful: anything that is not such a file, an unknown key, a value of the
// wrong type, a model URL that is not http(s)/relative, or a file over 1 MB rejects the whole file
// with a list of reasons (nothing is applied). Numbers outside their range are clamped and
// reported. Parameters the file does not mention (an older file) take their defaults.

import { PARAMS, defaults, type Params } from './schema';
import { checkPartial } from './validate';
import { PRESET_BY_ID } from './presets';
import { checkCameraPose, type CameraPose } from './camera-pose';
import { modelRefProblem } from '../model-url';
import { checkHeightSource } from './height-source';

export const SETTINGS_FORMAT = 'patina-settings';
export const SETTINGS_VERSION = 1;
export const MAX_SETTINGS_BYTES = 1024 * 1024;

export interface Settings {
  params: Params;
  model: string | null;
  camera: CameraPose | null;
  preset: string | null;
  /** The live height function's source, or null for the built-in (older files: null). */
  height?: string | null;
}

export type ParsedSettings =
  | { ok: true; settings: Settings; clamped: string[] }
  | { ok: false; errors: string[] };

export function serializeSettings(s: Settings): string {
  const params = Object.fromEntries(PARAMS.map((p) => [p.id, s.params[p.id]]));
  return `${JSON.stringify(
    { format: SETTINGS_FORMAT, version: SETTINGS_VERSION, params, model: s.model, camera: s.camera, preset: s.preset, height: s.height ?? null },
    null,
    2,
  )}\n`;
}

const TOP_KEYS = new Set(['format', 'version', 'params', 'model', 'camera', 'preset', 'height']);
const isPlainObject = (v: unknown): v is Record<string, unknown> =>
  typeof v === 'object' && v !== null && !Array.isArray(v);

export function parseSettings(text: string): ParsedSettings {
  if (text.length > MAX_SETTINGS_BYTES) return { ok: false, errors: [`the file is larger than ${MAX_SETTINGS_BYTES / 1024} KB; a settings file is a few KB`] };
  let data: unknown;
  try {
    data = JSON.parse(text);
  } catch (e) {
    return { ok: false, errors: [`the file is not JSON (${e instanceof Error ? e.message : String(e)})`] };
  }
  if (!isPlainObject(data)) return { ok: false, errors: ['the file is not a Patina settings object'] };
  if (data.format !== SETTINGS_FORMAT) return { ok: false, errors: [`the file is not a Patina settings file (its "format" must be "${SETTINGS_FORMAT}")`] };
  if (data.version !== SETTINGS_VERSION) {
    return { ok: false, errors: [`settings version ${JSON.stringify(data.version)} is not supported (this Patina reads version ${SETTINGS_VERSION})`] };
  }
  const errors: string[] = [];
  for (const k of Object.keys(data)) if (!TOP_KEYS.has(k)) errors.push(`unknown key "${k}"`);

  const checked = checkPartial(data.params);
  errors.push(...checked.errors);

  let model: string | null = null;
  if (data.model !== undefined && data.model !== null) {
    const problem = modelRefProblem(data.model);
    if (problem) errors.push(problem);
    else model = data.model as string;
  }

  let camera: CameraPose | null = null;
  const clamped: string[] = [...checked.clamped];
  if (data.camera !== undefined && data.camera !== null) {
    const c = checkCameraPose(data.camera, 'clamp');
    if (!c.ok) errors.push(c.error);
    else {
      camera = c.camera;
      if (c.clamped.length) clamped.push('camera');
    }
  }

  let preset: string | null = null;
  if (data.preset !== undefined && data.preset !== null) {
    if (typeof data.preset !== 'string' || !PRESET_BY_ID.has(data.preset)) errors.push(`unknown preset ${JSON.stringify(data.preset)}`);
    else preset = data.preset;
  }

  let height: string | null = null;
  if (data.height !== undefined && data.height !== null) {
    const problems = checkHeightSource(data.height);
    if (problems.length) errors.push(...problems.map((e) => `height, line ${e.line}: ${e.message}`));
    else height = data.height as string;
  }

  if (errors.length) return { ok: false, errors };
  return { ok: true, settings: { params: { ...defaults(), ...checked.values }, model, camera, preset, height }, clamped };
}
