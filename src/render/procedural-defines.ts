// Defines that follow from other defines: the procedural block is compiled in only when a
// layer or a pipeline view needs it, and the gradient loop only when the analytic bump does.
// A layer that is off costs nothing. Which defines are which comes from the schema's fields.

import { PARAMS, type EnumParam } from '../params/schema';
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
    delete out.USER_HEIGHT; // the live height function is read only by the procedural block
    return out;
  }
  out.PROCEDURAL = true;
  qualityDefines(out);
  placementDefines(out);
  if (out.BUMP_LAYER === true && (out.BUMP_METHOD ?? ENUM_CONSTANTS.BUMP_METHOD_ANALYTIC) === ENUM_CONSTANTS.BUMP_METHOD_ANALYTIC) out.NOISE_GRADIENT = true;
  return out;
}

/**
 * NOISE_QUALITY becomes NOISE_TILED (the field read from the tiled volume: fast, tiled-exact) and
 * TILED_REFERENCE (tiled-exact: the same pattern computed), so the exact variants of every quality
 * are one program.
 */
function qualityDefines(out: Defines): void {
  const quality = out.NOISE_QUALITY ?? ENUM_CONSTANTS.NOISE_QUALITY_EXACT;
  delete out.NOISE_QUALITY;
  if (quality === ENUM_CONSTANTS.NOISE_QUALITY_EXACT) return;
  out.NOISE_TILED = true;
  if (quality === ENUM_CONSTANTS.NOISE_QUALITY_TILED_EXACT) out.TILED_REFERENCE = true;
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

/** Schema defines this module replaces by others (a layer's *_MASK becomes *_MASK_OF and *_MASK_NOT). */
export const REWRITTEN_DEFINES: ReadonlyMap<string, string> = new Map([
  ...LAYER_MASKS.map(([, mask]): [string, string] => [mask, `${mask}_OF`]),
  ['NOISE_QUALITY', 'NOISE_TILED'],
]);

/** The option values of the layer masks, by index (every *_MASK enum shares them: MASK_* constants). */
const MASK_VALUES: readonly string[] = (PARAMS.find((p) => p.define === 'DIRT_MASK') as EnumParam).options.map((o) => o.value);

/** DEBUG_VIEW_MASK_EDGE … → the mask it shows; DEBUG_VIEW_MASK_DIRT … → the layer's *_MASK define. */
const MASK_VIEWS: ReadonlyMap<number, { kind?: string; layerMask?: string }> = new Map(
  Object.entries(ENUM_CONSTANTS).flatMap(([name, index]): [number, { kind?: string; layerMask?: string }][] => {
    const m = /^DEBUG_VIEW_(?:MASK_(\w+)|CURVATURE)$/.exec(name);
    if (!m) return [];
    const what = m[1]?.toLowerCase();
    if (!what) return [[index, {}]];
    if (['edge', 'cavity', 'up', 'height'].includes(what)) return [[index, { kind: what }]];
    return [[index, { layerMask: `${what.toUpperCase()}_MASK` }]];
  }),
);

/**
 * PLACEMENT_MASKS when a layer that is on picks a mask, or a mask view shows. Each such layer's
 * *_MASK becomes *_MASK_OF (the mask it reads: edge, cavity, up or height, a field name) and
 * *_MASK_NOT (1 for an inverse), and PLACEMENT_EDGE … PLACEMENT_HEIGHT say which masks to compute
 * at all, so a variant evaluates only the masks it uses and selects them without a branch. A layer
 * that is off, or applies everywhere, loses its *_MASK (it changes no code).
 */
function placementDefines(out: Defines): void {
  const view = MASK_VIEWS.get(out.DEBUG_VIEW as number);
  let any = view !== undefined;
  const kinds = new Set<string>(view?.kind ? [view.kind] : []);
  for (const [layer, mask] of LAYER_MASKS) {
    const value = MASK_VALUES[out[mask] as number];
    delete out[mask];
    if (out[layer] !== true || value === undefined || value === 'everywhere') continue;
    const kind = value.replace(/^not-/, '');
    out[`${mask}_OF`] = kind;
    out[`${mask}_NOT`] = value.startsWith('not-') ? 1 : 0;
    if (!view?.layerMask || view.layerMask === mask) kinds.add(kind);
    any = true;
  }
  if (view?.layerMask) {
    // A layer's final mask is shown: only its own mask is computed (it reads 1 when it has none).
    for (const [, mask] of LAYER_MASKS) if (mask !== view.layerMask) delete out[`${mask}_OF`], delete out[`${mask}_NOT`];
  }
  for (const kind of kinds) out[`PLACEMENT_${kind.toUpperCase()}`] = true;
  if (any) out.PLACEMENT_MASKS = true;
  else delete out.HAS_MESH_MASKS; // nothing draws a mask: the mask data changes no code
  if (!kinds.has('height')) delete out.MASK_HEIGHT_FROM;
}
