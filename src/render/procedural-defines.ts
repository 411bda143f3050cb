// Defines that follow from other defines: the procedural block is compiled in only when a
// layer or a pipeline view needs it, and the gradient loop only when the analytic bump does.
// A layer that is off costs nothing. Which defines are which comes from the schema's fields.

import { PARAMS } from '../params/schema';
import type { Defines } from './program-cache';
import { ENUM_CONSTANTS } from './enum-defines';

const definesWhere = (pick: (p: (typeof PARAMS)[number]) => boolean | undefined): string[] =>
  PARAMS.filter((p) => pick(p) && p.define).map((p) => p.define!);

/** Defines of the parameters that switch a layer on (schema field `layer`). */
export const LAYER_DEFINES: readonly string[] = definesWhere((p) => p.layer);

/** Defines that only matter inside the procedural block (schema field `proceduralOnly`). */
export const PROCEDURAL_KEYS: ReadonlySet<string> = new Set(definesWhere((p) => p.proceduralOnly));

export function withDerivedDefines(d: Defines): Defines {
  const out = { ...d };
  const debug = out.DEBUG_VIEW !== undefined && out.DEBUG_VIEW !== ENUM_CONSTANTS.DEBUG_VIEW_FINAL;
  const study = out.STUDY !== undefined && out.STUDY !== ENUM_CONSTANTS.STUDY_NONE;
  const anyLayer = study || LAYER_DEFINES.some((k) => out[k] === true);
  if (!anyLayer && !debug) {
    // Nothing reads the noise: drop every procedural switch so all such variants share one program.
    for (const k of Object.keys(out)) if (PROCEDURAL_KEYS.has(k)) delete out[k];
    delete out.HAS_MESH_MASKS;
    return out;
  }
  out.PROCEDURAL = true;
  placementDefines(out);
  if (out.BUMP_LAYER === true && (out.BUMP_METHOD ?? ENUM_CONSTANTS.BUMP_METHOD_ANALYTIC) === ENUM_CONSTANTS.BUMP_METHOD_ANALYTIC) out.NOISE_GRADIENT = true;
  return out;
}

/** Each layer's switch and the define of the placement mask it picks (schema: params/placement.ts). */
const LAYER_MASKS: readonly (readonly [layer: string, mask: string])[] = [
  ['DIRT_LAYER', 'DIRT_MASK'],
  ['ROUGHNESS_LAYER', 'ROUGHNESS_MASK'],
  ['ALBEDO_LAYER', 'ALBEDO_MASK'],
  ['METALLIC_LAYER', 'METALLIC_MASK'],
  ['BUMP_LAYER', 'BUMP_MASK'],
  ['RELIEF_LAYER', 'RELIEF_MASK'],
];

/** The debug views that show a mask or its inputs: they need the mask data too. */
const MASK_VIEWS: ReadonlySet<number> = new Set(
  Object.entries(ENUM_CONSTANTS)
    .filter(([name]) => /^DEBUG_VIEW_(MASK_|CURVATURE$)/.test(name))
    .map(([, index]) => index),
);

/**
 * PLACEMENT_MASKS when a layer that is on picks a mask, or a mask view shows; a layer that is off
 * loses its *_MASK define (it changes no code), so such variants share one program.
 */
function placementDefines(out: Defines): void {
  let any = MASK_VIEWS.has(out.DEBUG_VIEW as number);
  for (const [layer, mask] of LAYER_MASKS) {
    if (out[layer] !== true || out[mask] === ENUM_CONSTANTS.MASK_EVERYWHERE) delete out[mask];
    else if (out[mask] !== undefined) any = true;
  }
  if (any) out.PLACEMENT_MASKS = true;
  else {
    // Nothing draws a mask: the mask data and its height end change no code.
    delete out.MASK_HEIGHT_FROM;
    delete out.HAS_MESH_MASKS;
  }
}
