// Schema entries of the placement masks (issue 10; the thesis' failure 2: it could not say where
// imperfections go). Four masks follow the geometry — convex edges, cavities, up-facing surfaces
// and height — computed once per model (src/masks/ on the CPU, src/render/masks/ for the ambient
// occlusion) and read per pixel (shaders/masks/placement.glsl). Each layer picks one, or its
// inverse, or none (`everywhere`, today's behaviour and what every thesis preset keeps); the
// layer's amount is multiplied by it. All distances are in units of R, the model's bounding
// radius, so a mask looks the same on a 2 cm ring and a 200 m building.

import type { ParamDef } from './schema';

const G = 'Placement';

/** Where a layer applies: everywhere, or one mask, or its inverse. Shared by every layer (MASK_* constants). */
export const MASK_OPTIONS = [
  { value: 'everywhere', label: 'Everywhere' },
  { value: 'edge', label: 'Edges (convex)' },
  { value: 'cavity', label: 'Cavities (concave, occluded)' },
  { value: 'up', label: 'Facing up (dust)' },
  { value: 'height', label: 'Height (from the bottom or top)' },
  { value: 'not-edge', label: 'Not edges' },
  { value: 'not-cavity', label: 'Not cavities' },
  { value: 'not-up', label: 'Not facing up' },
  { value: 'not-height', label: 'Not height' },
] as const;

function layerMask<Id extends string>(id: Id, group: string, what: string) {
  return {
    id, group, label: 'Where', type: 'enum', default: 'everywhere', define: `${id.replace(/Mask$/, '').toUpperCase()}_MASK`,
    defineConstants: 'MASK', proceduralOnly: true, options: MASK_OPTIONS,
    doc: `Where ${what} goes: everywhere (the thesis), or only where a placement mask says — convex edges, cavities, surfaces facing up, or a height band — or everywhere but there. The layer's amount is multiplied by the mask (see the Placement group).`,
  } as const;
}

export const LAYER_MASK_PARAMS = [
  layerMask('dirtMask', 'Dirt', 'the dirt'),
  layerMask('roughnessMask', 'Worn roughness', 'the worn roughness'),
  layerMask('albedoMask', 'Albedo noise', 'the albedo noise'),
  layerMask('metallicMask', 'Metallic noise', 'the metallic change'),
  layerMask('bumpMask', 'Bump', 'the bump'),
  layerMask('reliefMask', 'Relief colour', 'the relief colour'),
] as const satisfies readonly ParamDef[];

export const PLACEMENT_PARAMS = [
  {
    id: 'maskEdgeWidth', group: G, label: 'Edge width (R)', type: 'number', default: 0.02, min: 0.002, max: 0.05, step: 0.001,
    uniform: 'u_maskEdgeWidth',
    doc: 'How far from a sharp convex edge (a dihedral angle above 30°, as Blender’s auto-smooth) the edge mask reaches, and likewise the cavity mask from a concave crease, in units of the bounding radius R. 0.02 is a worn paint chip on a box; the thesis could not place wear at all.',
  },
  {
    id: 'maskCurvature', group: G, label: 'Rounded-edge curvature (R·H)', type: 'number', default: 1.2, min: 0.3, max: 30, step: 0.05,
    uniform: 'u_maskCurvature',
    doc: 'Smooth meshes have no sharp edges, only curvature: the edge mask also takes convex places whose mean curvature H times R exceeds this (fully at twice it), and the cavity mask concave ones from half of it (dirt settles in gentler hollows than wear finds edges). A sphere has R·H = 1 everywhere, so with the default it is never an edge; the rounded cube’s fillets have about 2, a bowl’s inside about −1.',
  },
  {
    id: 'maskBreakup', group: G, label: 'Break-up', type: 'number', default: 0.6, min: 0, max: 2, step: 0.05,
    uniform: 'u_maskBreakup',
    doc: 'Adds the layers’ own fBm to every mask before its level curve, so mask borders are ragged like real wear rather than smooth bands. 0 gives the smooth mask.',
  },
  {
    id: 'maskLevel', group: G, label: 'Level', type: 'number', default: 0.5, min: 0, max: 1, step: 0.01,
    uniform: 'u_maskLevel',
    doc: 'Grows (higher) or shrinks (lower) every mask: the wear level of Substance Painter’s edge-wear generator. 0.5 leaves the mask as computed.',
  },
  {
    id: 'maskContrast', group: G, label: 'Contrast', type: 'number', default: 2, min: 0.5, max: 10, step: 0.1,
    uniform: 'u_maskContrast',
    doc: 'How sharp the transition from masked to unmasked is, after the break-up. 1 keeps the mask’s own gradient.',
  },
  {
    id: 'maskUp', group: G, label: 'Up direction', type: 'vec3', default: [0, 1, 0], min: -1, max: 1, step: 0.01,
    uniform: 'u_maskUp',
    doc: 'The direction dust falls from, in world space: the up mask is high where the surface faces it, times the ambient occlusion, so tops under an overhang get none.',
  },
  {
    id: 'maskHeightFrom', group: G, label: 'Height from', type: 'enum', default: 'bottom', define: 'MASK_HEIGHT_FROM',
    proceduralOnly: true,
    options: [
      { value: 'bottom', label: 'Bottom (water marks, splash)' },
      { value: 'top', label: 'Top (drips, bleaching)' },
    ],
    doc: 'Which end of the model the height mask starts from.',
  },
  {
    id: 'maskHeightRange', group: G, label: 'Height band', type: 'number', default: 0.3, min: 0.02, max: 1, step: 0.01,
    uniform: 'u_maskHeightRange',
    doc: 'How far up (or down) the height mask reaches, as a fraction of the model’s height.',
  },
] as const satisfies readonly ParamDef[];

/** Each layer's switch and the mask it picks. */
export const LAYER_MASK_OF = [
  ['dirtOn', 'dirtMask'],
  ['roughnessNoiseOn', 'roughnessMask'],
  ['albedoNoiseOn', 'albedoMask'],
  ['metallicNoiseOn', 'metallicMask'],
  ['bumpOn', 'bumpMask'],
  ['reliefOn', 'reliefMask'],
] as const;

/** Whether the parameters draw a placement mask: a layer that is on picks one, or a mask view shows. */
export function masksWanted(params: Readonly<Record<string, unknown>>): boolean {
  const view = String(params.debugView ?? 'final');
  if (view === 'curvature' || view.startsWith('mask-')) return true;
  return LAYER_MASK_OF.some(([on, mask]) => params[on] === true && params[mask] !== 'everywhere' && params[mask] !== undefined);
}
