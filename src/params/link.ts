// Shareable state ↔ the page's query: the link that reproduces the picture. Pure (no DOM, no GL).
//
// The query holds every parameter that differs from its default (url.ts, the value codec), the
// model (`model=<bundled id or URL>`), the camera (`cam=`, camera-pose.ts) and the preset
// (`preset=<id>`, url-preset.ts) and the live height function (`height=<base64url>`,
// height-source.ts). Page options (page-options.ts) and every other key the link does
// not own (page-keys.ts) are kept as they were by a rewrite.

import { defaults, type Params } from './schema';
import { decodeCamera, encodeCamera, type CameraPose } from './camera-pose';
import { PARAM_KEYS, readParamValues, writeParamValues } from './url';
import { presetBase, presetModel, readPreset } from './url-preset';
import { WRITTEN_KEYS } from './page-keys';
import { checkHeightSource, decodeHeightParam, encodeHeightParam } from './height-source';

export interface ShareState {
  params: Readonly<Params>;
  /** Bundled id or URL; null for a model opened from local files (not linkable). */
  model: string | null;
  /** null when the camera is at the model's home view. */
  camera: CameraPose | null;
  preset: string | null;
  /** The live height function's source; null for the built-in (absent: null). */
  height?: string | null;
}

export interface UrlRead {
  preset: string | null;
  /** Parameters given explicitly in the query (checked, clamped). */
  explicit: Partial<Params>;
  /** defaults ← preset ← explicit. */
  params: Params;
  /** The model to open: explicit `model=`, else the preset's model, else null (the app's default). */
  model: string | null;
  camera: CameraPose | null;
  /** The live height function from `height=` (checked, not yet compiled), or null. */
  height: string | null;
  /** Plain-language problems, one per ignored or clamped key (shown in the page). */
  warnings: string[];
}

export function readUrl(search: URLSearchParams): UrlRead {
  const warnings: string[] = [];
  const preset = readPreset(search, warnings);
  const values = readParamValues(search);
  warnings.push(...values.warnings);
  const params = { ...presetBase(preset), ...values.explicit };

  // A model the policy refuses is still handed on: loading it fails with the policy's reason in
  // the page's error state (model-url.ts, applied by the fetcher), rather than silently opening another.
  const model = search.get('model') ?? presetModel(preset) ?? null;

  let camera: CameraPose | null = null;
  const cam = search.get('cam');
  if (cam !== null) {
    const c = decodeCamera(cam);
    if (!c.ok) warnings.push(`Ignored cam=${cam} in the link: ${c.error}.`);
    else {
      camera = c.camera;
      if (c.clamped.length) warnings.push(`cam=${cam} in the link is outside the camera's range (${c.clamped.join(', ')}); using ${encodeCamera(camera)}.`);
    }
  }
  return { preset, explicit: values.explicit, params, model, camera, height: readHeight(search.get('height'), warnings), warnings };
}

function readHeight(raw: string | null, warnings: string[]): string | null {
  if (raw === null) return null;
  const source = decodeHeightParam(raw);
  const problems = source === null ? ['it is not base64url of a text'] : checkHeightSource(source).map((e) => `line ${e.line}: ${e.message}`);
  if (!problems.length) return source;
  warnings.push(`Ignored height= in the link (the built-in height is used): ${problems.join('; ')}.`);
  return null;
}

/**
 * Writes `state` into a copy of `base`, keeping the keys this module does not own. A parameter is
 * written when it differs from its default, or from the preset's value.
 */
export function writeUrl(base: URLSearchParams, state: ShareState, options: { defaultModel?: string } = {}): URLSearchParams {
  const out = new URLSearchParams();
  const owned = new Set<string>([...WRITTEN_KEYS, ...PARAM_KEYS]);
  for (const [k, v] of base) {
    if (owned.has(k)) continue;
    if (k === 'bg' && v !== 'transparent') continue; // a colour alias: the background parameter carries it now
    out.append(k, v);
  }
  if (state.preset) out.set('preset', state.preset);
  // Without `model=` the reader opens the preset's model, else the app's default.
  const implied = presetModel(state.preset) ?? options.defaultModel;
  if (state.model && state.model !== implied) out.set('model', state.model);
  writeParamValues(out, state.params, [defaults(), presetBase(state.preset)]);
  if (state.camera) out.set('cam', encodeCamera(state.camera));
  if (state.height) out.set('height', encodeHeightParam(state.height));
  return out;
}

/** `?a=1&b=2` (or '' when empty), with commas and colons left readable. */
export function queryString(search: URLSearchParams): string {
  const s = search.toString().replace(/%2C/gi, ',').replace(/%3A/gi, ':').replace(/%2F/gi, '/');
  return s ? `?${s}` : '';
}
