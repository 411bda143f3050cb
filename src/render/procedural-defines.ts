// Defines that follow from other defines: the procedural block is compiled in only when a
// layer or a pipeline view needs it, and the gradient loop only when the analytic bump does.
// A layer that is off costs nothing.

import type { Defines } from './program-cache';

const LAYERS = ['DIRT_LAYER', 'ROUGHNESS_LAYER', 'ALBEDO_LAYER', 'METALLIC_LAYER', 'BUMP_LAYER', 'RELIEF_LAYER'];

export function withDerivedDefines(d: Defines): Defines {
  const out = { ...d };
  const debug = Number(out.DEBUG_VIEW ?? 0) > 0;
  const study = Number(out.STUDY ?? 0) > 0;
  const anyLayer = study || LAYERS.some((k) => out[k] === true);
  if (!anyLayer && !debug) {
    // Nothing reads the noise: drop every procedural switch so all such variants share one program.
    for (const k of Object.keys(out)) if (PROCEDURAL_KEYS.has(k)) delete out[k];
    return out;
  }
  out.PROCEDURAL = true;
  if (out.BUMP_LAYER === true && Number(out.BUMP_METHOD ?? 0) === 0) out.NOISE_GRADIENT = true;
  return out;
}

/** Defines that only matter inside the procedural block. */
const PROCEDURAL_KEYS = new Set([
  'NOISE_SPACE', 'NOISE_OCTAVES', 'BAND_LIMIT', 'MARBLE_AXIS', 'DIRT_FRACTAL', 'ROUGHNESS_FRACTAL', 'ALBEDO_FRACTAL', 'METALLIC_FRACTAL',
  'BUMP_FRACTAL', 'BUMP_THRESHOLD', 'BUMP_INVERT', 'BUMP_METHOD', 'DEBUG_VIEW', 'STUDY', 'WATER_NORMALS',
]);
