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
    return out;
  }
  out.PROCEDURAL = true;
  if (out.BUMP_LAYER === true && (out.BUMP_METHOD ?? ENUM_CONSTANTS.BUMP_METHOD_ANALYTIC) === ENUM_CONSTANTS.BUMP_METHOD_ANALYTIC) out.NOISE_GRADIENT = true;
  return out;
}
