// THE parameter table. The UI panel, the URL, presets, the embed API and the shader uniforms all
// read it, so adding a parameter here is all it takes to expose it everywhere.
//
// A parameter is either a uniform (cheap to change every frame) or a define (switches shader
// variant). Values are stored in UI space — sRGB hex colours, degrees — and converted once at
// upload (see render/uniforms.ts).
//
// The table is typed `as const satisfies`, so its ids stay literal: `ParamId` is their union and
// `Params` maps each id to its value type. A mistyped id anywhere in src/ fails `tsc`; ids that
// come from outside (URL, postMessage, settings files, patina.set) are checked at run time.

import { PROCEDURAL_PARAMS } from './procedural';
import { STUDY_PARAMS } from './studies';
import { ENVIRONMENT_PARAMS } from './environment';
import { LAYER_MASK_PARAMS, PLACEMENT_PARAMS } from './placement';

export type Vec3Value = [number, number, number];

interface Base<Id extends string> {
  /** Stable id, also the URL key and the postMessage key. Never rename. */
  id: Id;
  group: string;
  label: string;
  /** One or two sentences in the thesis' terms: what it does and what to look for. */
  doc: string;
  /** GLSL uniform it feeds (`u_…`), if any. */
  uniform?: string;
  /** GLSL #define it switches, if any (for enums: the define gets the option's index). */
  define?: string;
  /** Switches a procedural layer on: the noise block is compiled in, and flowing noise animates. */
  layer?: boolean;
  /** Its define matters only inside the procedural block (dropped when nothing reads the noise). */
  proceduralOnly?: boolean;
  /** Read by the water study's height pass: a change recomputes the height map. */
  waterPass?: boolean;
}

export interface NumberParam<Id extends string = string> extends Base<Id> {
  type: 'number';
  default: number;
  min: number;
  max: number;
  step: number;
  /** Integer-valued (octaves…); stored and sent as an int. */
  integer?: boolean;
}
export interface BooleanParam<Id extends string = string> extends Base<Id> {
  type: 'boolean';
  default: boolean;
}
export interface ColorParam<Id extends string = string> extends Base<Id> {
  type: 'color';
  /** sRGB "#rrggbb". Uploaded as linear RGB. */
  default: string;
}
export interface EnumOption {
  value: string;
  label: string;
}
export interface EnumParam<Id extends string = string> extends Base<Id> {
  type: 'enum';
  default: string;
  options: readonly EnumOption[];
  /** Prefix of the named option constants (`FRACTAL_FBM`…); the define's own name when absent. */
  defineConstants?: string;
}
export interface Vec3Param<Id extends string = string> extends Base<Id> {
  type: 'vec3';
  default: readonly [number, number, number];
  min: number;
  max: number;
  step: number;
}

export type ParamDef<Id extends string = string> = NumberParam<Id> | BooleanParam<Id> | ColorParam<Id> | EnumParam<Id> | Vec3Param<Id>;
export type ParamValue = number | boolean | string | Vec3Value;

// ---------------------------------------------------------------------------------------------

const MATERIAL = [
  {
    id: 'materialOverride', group: 'Material', label: 'Override material', type: 'boolean', default: false,
    define: 'MATERIAL_OVERRIDE',
    doc: "Ignore the file's own material and use the plain one below, like the thesis' metal objects. Turn off to see the model's textures.",
  },
  {
    id: 'albedo', group: 'Material', label: 'Albedo', type: 'color', default: '#f2f2f2', uniform: 'u_albedo',
    doc: 'Base colour of the surface (the diffuse colour of a dielectric, the reflection tint of a metal).',
  },
  {
    id: 'metallic', group: 'Material', label: 'Metallic', type: 'number', default: 1, min: 0, max: 1, step: 0.01, uniform: 'u_metallic',
    doc: '0 is a dielectric (plastic, stone, paint) with a 4 % reflection; 1 is a metal whose reflection takes the albedo colour and which has no diffuse part.',
  },
  {
    id: 'roughness', group: 'Material', label: 'Roughness', type: 'number', default: 0.35, min: 0.02, max: 1, step: 0.01, uniform: 'u_roughness',
    doc: 'How rough the microfacets are: low values give small sharp highlights, high values wide dull ones. GGX uses α = roughness².',
  },
  {
    id: 'ao', group: 'Material', label: 'Ambient occlusion', type: 'number', default: 1, min: 0, max: 1, step: 0.01, uniform: 'u_ao',
    doc: 'Scales the ambient term: 1 means fully open to the surroundings, lower darkens the whole surface as if in a cavity.',
  },
] as const satisfies readonly ParamDef[];

const LIGHT_POSITIONS = [
  [-10, 10, 10],
  [10, 10, 10],
  [-10, -10, 10],
  [10, -10, 10],
] as const;

/** The four parameters of point light n (1–4); the ids stay literal (`light${n}On`…). */
function lightParams<N extends 1 | 2 | 3 | 4>(n: N) {
  const i = n - 1;
  const group = `Light ${n}`;
  return [
    {
      id: `light${n}On`, group, label: 'On', type: 'boolean', default: true, uniform: `u_lightOn[${i}]`,
      doc: `Switches point light ${n}. The thesis lights every object with four white point lights.`,
    },
    {
      id: `light${n}Position`, group, label: 'Position', type: 'vec3', default: LIGHT_POSITIONS[i], min: -30, max: 30, step: 0.5,
      uniform: `u_lightPosition[${i}]`,
      doc: 'Where the light is, in the model frame (the model fits a sphere of radius 1 at the origin).',
    },
    {
      id: `light${n}Color`, group, label: 'Colour', type: 'color', default: '#ffffff', uniform: `u_lightColor[${i}]`,
      doc: 'Colour of the light.',
    },
    {
      id: `light${n}Intensity`, group, label: 'Intensity', type: 'number', default: 300, min: 0, max: 2000, step: 1,
      uniform: `u_lightIntensity[${i}]`,
      doc: 'Radiance at distance 1. It falls off as 1/d², so lights 17 units away need a few hundred.',
    },
  ] as const satisfies readonly ParamDef[];
}

const RENDERING = [
  {
    id: 'shading', group: 'Rendering', label: 'Shading model', type: 'enum', default: 'pbr', define: 'SHADING',
    options: [
      { value: 'pbr', label: 'Cook-Torrance PBR' },
      { value: 'phong', label: 'Blinn-Phong' },
    ],
    doc: 'Cook-Torrance conserves energy and reacts to metallic and roughness; Blinn-Phong is the classic model the thesis compares it with (Figures 11–12).',
  },
  {
    id: 'toneMapping', group: 'Rendering', label: 'Tone mapping', type: 'enum', default: 'neutral', define: 'TONEMAP',
    options: [
      { value: 'none', label: 'None (clamp)' },
      { value: 'reinhard', label: 'Reinhard' },
      { value: 'aces', label: 'ACES filmic' },
      { value: 'neutral', label: 'Khronos PBR Neutral' },
    ],
    doc: 'Maps the unbounded light sum into displayable 0–1. Khronos PBR Neutral (the default) leaves colours up to 0.76 untouched, so a white albedo reads white and base colours keep their hue; Reinhard (c / (1 + c)) is what the thesis uses (every thesis preset), and it greys a white albedo to about 0.7.',
  },
  {
    id: 'exposure', group: 'Rendering', label: 'Exposure', type: 'number', default: 1, min: 0.05, max: 8, step: 0.05, uniform: 'u_exposure',
    doc: 'Multiplies the light before tone mapping, like a camera exposure.',
  },
  {
    id: 'ambient', group: 'Rendering', label: 'Ambient strength', type: 'number', default: 0.03, min: 0, max: 1, step: 0.005, uniform: 'u_ambient',
    doc: 'The constant ambient light: ambient = strength · albedo · AO. The thesis uses 0.03.',
  },
  {
    id: 'background', group: 'Rendering', label: 'Background', type: 'color', default: '#45484d',
    doc: "Colour behind the model: a mid grey backdrop in the studio look, the thesis' near-black (#0d0d0d) in its presets.",
  },
] as const satisfies readonly ParamDef[];

const VIEW = [
  {
    id: 'autorotate', group: 'View', label: 'Auto-rotate (°/s)', type: 'number', default: 0, min: -180, max: 180, step: 1,
    doc: 'Turns the camera around the model at this many degrees per second. 0 stops it.',
  },
] as const satisfies readonly ParamDef[];

const TIME = [
  {
    id: 'play', group: 'Time', label: 'Play', type: 'boolean', default: true,
    doc: 'Runs the clock of animated noise (flowing layers, water, clouds, the boiling sun). Paused, nothing is redrawn.',
  },
  {
    id: 'timeSpeed', group: 'Time', label: 'Speed', type: 'number', default: 1, min: 0, max: 5, step: 0.05,
    doc: 'How fast the clock runs: 1 is real time.',
  },
  {
    id: 'animationClip', group: 'Time', label: 'Animation', type: 'number', integer: true, default: 0, min: -1, max: 1023, step: 1,
    doc: "Which of the model's glTF animations plays, 0 being the first (the picker on the timeline names them); −1 shows the rest pose. Models without animations ignore it.",
  },
  {
    id: 'animationLoop', group: 'Time', label: 'Loop animation', type: 'boolean', default: true,
    doc: 'Starts the animation again at its end. Off, it stops on its last frame and nothing more is drawn.',
  },
  {
    id: 'noiseAnchor', group: 'Time', label: 'Noise on moving surfaces', type: 'enum', default: 'surface', define: 'NOISE_ANCHOR', proceduralOnly: true,
    options: [
      { value: 'surface', label: 'Follows the surface' },
      { value: 'space', label: 'Fixed in space' },
    ],
    doc: 'Where the noise of a moving, skinned or morphing mesh is evaluated. Following the surface, it reads the rest pose, so dirt and rust stay on the skin; fixed in space, the surface moves through a still noise field and the wear swims over it.',
  },
] as const satisfies readonly ParamDef[];

const TABLE = [
  ...MATERIAL,
  ...PROCEDURAL_PARAMS,
  ...LAYER_MASK_PARAMS,
  ...PLACEMENT_PARAMS,
  ...STUDY_PARAMS,
  ...lightParams(1),
  ...lightParams(2),
  ...lightParams(3),
  ...lightParams(4),
  ...RENDERING,
  ...ENVIRONMENT_PARAMS,
  ...VIEW,
  ...TIME,
] as const satisfies readonly ParamDef[];

type Entry = (typeof TABLE)[number];

/** Every parameter id, as a union of string literals. */
export type ParamId = Entry['id'];

/** A schema entry whose id is one of the schema's own. */
export type SchemaParam = ParamDef<ParamId>;

type ValueOf<D> = D extends { type: 'number' }
  ? number
  : D extends { type: 'boolean' }
    ? boolean
    : D extends { type: 'color' }
      ? string
      : D extends { type: 'enum'; options: readonly (infer O)[] }
        ? O extends { value: infer V } ? V : never
        : D extends { type: 'vec3' }
          ? Vec3Value
          : never;

/** The value of every parameter: number, boolean, "#rrggbb", the enum's option values, or [x, y, z]. */
export type Params = { [D in Entry as D['id']]: ValueOf<D> };

/**
 * The same values seen as id → any parameter value: for generic code that writes by id
 * (the store, the validators), where the id's own value type is checked at run time.
 */
export type ParamValues = Record<ParamId, ParamValue>;

/** Ids whose value is of type T (e.g. ParamIdOf<number>). */
export type ParamIdOf<T> = { [K in ParamId]: Params[K] extends T ? K : never }[ParamId];

export const PARAMS: readonly SchemaParam[] = TABLE;

export const PARAM_BY_ID: ReadonlyMap<string, SchemaParam> = new Map(PARAMS.map((p) => [p.id, p]));

/** Run-time check for an id that came from outside (URL, postMessage, a file, the console). */
export function isParamId(id: string): id is ParamId {
  return PARAM_BY_ID.has(id);
}

export function defaults(): Params {
  return Object.fromEntries(PARAMS.map((p) => [p.id, cloneValue(p.default)])) as Params;
}

export function cloneValue<T extends ParamValue | readonly [number, number, number]>(v: T): T {
  return (Array.isArray(v) ? [...v] : v) as T;
}

/** Typed read helpers for generic code: the id must be a parameter of that type. */
export const num = (p: Readonly<Params>, id: ParamIdOf<number>): number => p[id];
export const bool = (p: Readonly<Params>, id: ParamIdOf<boolean>): boolean => p[id];
export const str = (p: Readonly<Params>, id: ParamIdOf<string>): string => p[id];
export const vec3 = (p: Readonly<Params>, id: ParamIdOf<Vec3Value>): Vec3Value => p[id];

/** Index of an enum's value, for its #define. */
export function enumIndex(def: EnumParam, value: string): number {
  return Math.max(0, def.options.findIndex((o) => o.value === value));
}

// --- lists that follow from the schema's fields ----------------------------------------------

const idsWhere = (pick: (p: SchemaParam) => boolean | undefined): readonly ParamId[] => PARAMS.filter(pick).map((p) => p.id);

/** Parameters that switch a procedural layer on (dirt, worn roughness, …). */
export const LAYER_PARAMS = idsWhere((p) => p.layer);

/** Parameters the water study's height pass reads: the key of its cached height map. */
export const WATER_PASS_PARAMS = idsWhere((p) => p.waterPass);
