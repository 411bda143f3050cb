// Named presets: one per thesis figure, plus a few of our own. A preset is a partial parameter
// set on top of the defaults, and optionally a model. Loadable by API, URL (?preset=) and panel.

import type { Params } from './schema';

export interface Preset {
  id: string; // stable, used in URLs
  label: string;
  /** Picker group, e.g. "Figure 17 — turbulence bump (scratches)". */
  group: string;
  /** What to look at, one or two sentences (shown in the panel). */
  doc: string;
  /** Bundled model id the preset is meant for, if any. */
  model?: string;
  params: Partial<Params>;
}

export const PRESETS: readonly Preset[] = [
  {
    id: 'default',
    label: 'Default',
    group: 'Patina',
    doc: "The model's own material under four white point lights.",
    params: {},
  },
  {
    id: 'fig12-robot-pbr',
    label: 'Robot, PBR',
    group: 'Figures 11–12 — Phong vs PBR',
    doc: 'The plain metal robot with Cook-Torrance shading: highlights widen and dim with roughness.',
    model: 'robot',
    params: { materialOverride: true, shading: 'pbr' },
  },
  {
    id: 'fig12-robot-phong',
    label: 'Robot, Phong',
    group: 'Figures 11–12 — Phong vs PBR',
    doc: 'The same robot with Blinn-Phong: a plastic-looking highlight and no energy conservation.',
    model: 'robot',
    params: { materialOverride: true, shading: 'phong' },
  },
];

export const PRESET_BY_ID: ReadonlyMap<string, Preset> = new Map(PRESETS.map((p) => [p.id, p]));
