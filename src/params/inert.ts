// When a parameter changes nothing: its switch is off. Read from the schema's own structure, so a
// new parameter follows without a table: a parameter `xOn` is the switch of `x` (bumpThresholdOn
// → bumpThreshold); a group whose first parameter is a boolean named `…On` is switched by it (a
// layer's dirtOn, a light's light1On); the Noise parameters matter only when the procedural block
// is compiled in: some layer on, a pipeline view, or a nature study (render/procedural-defines.ts).
// The sweep sheet warns with these (a sweep of an inert parameter draws identical tiles). Pure.

import { LAYER_PARAMS, PARAM_BY_ID, PARAMS, type ParamId, type Params, type SchemaParam } from './schema';
import { sweepCells, type SweepSpec } from './compare-spec';

const isSwitch = (p: SchemaParam | undefined): p is SchemaParam => !!p && p.type === 'boolean' && /On$/.test(p.id);

/** The group's switch: its first parameter, when that is a boolean `…On`. */
const GROUP_SWITCH: ReadonlyMap<string, SchemaParam> = new Map(
  [...new Set(PARAMS.map((p) => p.group))].flatMap((g) => {
    const first = PARAMS.find((p) => p.group === g);
    return isSwitch(first) ? [[g, first] as const] : [];
  }),
);

/** The switches that must be on for `id` to matter: its own `idOn`, then its group's. */
export function switchesOf(id: ParamId): SchemaParam[] {
  const def = PARAM_BY_ID.get(id);
  if (!def) return [];
  const out: SchemaParam[] = [];
  const own = PARAM_BY_ID.get(`${id}On` as ParamId);
  if (isSwitch(own)) out.push(own);
  const group = GROUP_SWITCH.get(def.group);
  if (group && group.id !== id) out.push(group);
  return out;
}

/** Whether the procedural block is compiled in for these parameters (as withDerivedDefines decides). */
export function proceduralActive(params: Readonly<Params>): boolean {
  return params.debugView !== 'final' || params.study !== 'none' || LAYER_PARAMS.some((id) => params[id] === true);
}

/** Why `id` changes nothing under `params` (naming the switch that is off), or null when it matters. */
export function inertReason(id: ParamId, params: Readonly<Params>): string | null {
  const off = switchesOf(id).filter((s) => params[s.id] === false);
  if (off.length) return `${off.map((s) => `${s.id} (${s.group} › ${s.label})`).join(' and ')} ${off.length > 1 ? 'are' : 'is'} off`;
  const def = PARAM_BY_ID.get(id);
  if (def?.group === 'Noise' && !proceduralActive(params)) {
    return `no procedural layer is on (${LAYER_PARAMS.join(', ')}), and the view is the final image`;
  }
  return null;
}

/**
 * Warnings for a sweep's axes that change nothing on its sheet: inert in every tile (with the
 * tile's own values: a sweep of the switch too is fine). Each names the switch that is off.
 */
export function sweepWarnings(spec: SweepSpec, current: Readonly<Params>): string[] {
  const cells = sweepCells(spec);
  return spec.axes.flatMap((axis) => {
    const reasons = cells.map((c) => inertReason(axis.id, { ...current, ...c.values } as Params));
    if (reasons.some((r) => r === null)) return [];
    return [`${axis.id} changes nothing here: ${reasons[0]}, so every tile is the same picture. Turn it on, or sweep it too.`];
  });
}
