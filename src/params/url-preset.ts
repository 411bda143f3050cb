// `preset=<id>` in a link: which preset, the values it starts from and the model it implies.
// Reading is defaults → preset → explicit parameters, so explicit values override the preset.

import { defaults, type Params } from './schema';
import { PRESET_BY_ID, presetParams } from './presets';

/** Values of a preset on top of the defaults (unknown preset → the defaults). */
export function presetBase(presetId: string | null): Params {
  const preset = presetId ? PRESET_BY_ID.get(presetId) : undefined;
  return preset ? presetParams(preset) : defaults();
}

/** The preset a query names, or null (an unknown one is ignored with a warning). */
export function readPreset(search: URLSearchParams, warnings: string[]): string | null {
  const preset = search.get('preset');
  if (preset === null || PRESET_BY_ID.has(preset)) return preset;
  warnings.push(`Unknown preset "${preset}" in the link; using the defaults. Known presets: ${[...PRESET_BY_ID.keys()].join(', ')}.`);
  return null;
}

/** The bundled model a preset is meant for, if it names one. */
export function presetModel(presetId: string | null): string | undefined {
  return presetId ? PRESET_BY_ID.get(presetId)?.model : undefined;
}
