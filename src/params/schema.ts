// THE parameter table. The UI panel, the URL, presets, the embed API and the shader uniforms all
// read it, so adding a parameter here is all it takes to expose it everywhere.
//
// A parameter is either a uniform (cheap to change every frame) or a define (switches shader
// variant). Values are stored in UI space — sRGB hex colours, degrees — and converted once at
// upload (see render/uniforms.ts).

import { PROCEDURAL_PARAMS } from './procedural';
import { STUDY_PARAMS } from './studies';

export type Vec3Value = [number, number, number];

interface Base {
  /** Stable id, also the URL key and the postMessage key. Never rename. */
  id: string;
  group: string;
  label: string;
  /** One or two sentences in the thesis' terms: what it does and what to look for. */
  doc: string;
  /** GLSL uniform it feeds (`u_…`), if any. */
  uniform?: string;
  /** GLSL #define it switches, if any (for enums: the define gets the option's index). */
  define?: string;
}

export interface NumberParam extends Base {
  type: 'number';
  default: number;
  min: number;
  max: number;
  step: number;
  /** Integer-valued (octaves…); stored and sent as an int. */
  integer?: boolean;
}
export interface BooleanParam extends Base {
  type: 'boolean';
  default: boolean;
}
export interface ColorParam extends Base {
  type: 'color';
  /** sRGB "#rrggbb". Uploaded as linear RGB. */
  default: string;
}
export interface EnumParam extends Base {
  type: 'enum';
  default: string;
  options: readonly { value: string; label: string }[];
  /** Prefix of the options' GLSL constants when several enums share one set (`FRACTAL` → FRACTAL_FBM); default: `define`. */
  defineConstants?: string;
}
export interface Vec3Param extends Base {
  type: 'vec3';
  default: Vec3Value;
  min: number;
  max: number;
  step: number;
}

export type ParamDef = NumberParam | BooleanParam | ColorParam | EnumParam | Vec3Param;
export type ParamValue = number | boolean | string | Vec3Value;

// ---------------------------------------------------------------------------------------------

const MATERIAL: ParamDef[] = [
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
];

const LIGHT_POSITIONS: Vec3Value[] = [
  [-10, 10, 10],
  [10, 10, 10],
  [-10, -10, 10],
  [10, -10, 10],
];

function lightParams(i: number): ParamDef[] {
  const n = i + 1;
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
  ];
}

const RENDERING: ParamDef[] = [
  {
    id: 'shading', group: 'Rendering', label: 'Shading model', type: 'enum', default: 'pbr', define: 'SHADING',
    options: [
      { value: 'pbr', label: 'Cook-Torrance PBR' },
      { value: 'phong', label: 'Blinn-Phong' },
    ],
    doc: 'Cook-Torrance conserves energy and reacts to metallic and roughness; Blinn-Phong is the classic model the thesis compares it with (Figures 11–12).',
  },
  {
    id: 'toneMapping', group: 'Rendering', label: 'Tone mapping', type: 'enum', default: 'reinhard', define: 'TONEMAP',
    options: [
      { value: 'none', label: 'None (clamp)' },
      { value: 'reinhard', label: 'Reinhard' },
      { value: 'aces', label: 'ACES filmic' },
      { value: 'neutral', label: 'Khronos PBR Neutral' },
    ],
    doc: 'Maps the unbounded light sum into displayable 0–1. Reinhard (c / (1 + c)) is what the thesis uses.',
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
    id: 'background', group: 'Rendering', label: 'Background', type: 'color', default: '#0d0d0d',
    doc: 'Colour behind the model.',
  },
];

const VIEW: ParamDef[] = [
  {
    id: 'autorotate', group: 'View', label: 'Auto-rotate (°/s)', type: 'number', default: 0, min: -180, max: 180, step: 1,
    doc: 'Turns the camera around the model at this many degrees per second. 0 stops it.',
  },
];

const TIME: ParamDef[] = [
  {
    id: 'play', group: 'Time', label: 'Play', type: 'boolean', default: true,
    doc: 'Runs the clock of animated noise (flowing layers, water, clouds, the boiling sun). Paused, nothing is redrawn.',
  },
  {
    id: 'timeSpeed', group: 'Time', label: 'Speed', type: 'number', default: 1, min: 0, max: 5, step: 0.05,
    doc: 'How fast the clock runs: 1 is real time.',
  },
];

export const PARAMS: readonly ParamDef[] = [
  ...MATERIAL,
  ...PROCEDURAL_PARAMS,
  ...STUDY_PARAMS,
  ...[0, 1, 2, 3].flatMap(lightParams),
  ...RENDERING,
  ...VIEW,
  ...TIME,
];

export const PARAM_BY_ID: ReadonlyMap<string, ParamDef> = new Map(PARAMS.map((p) => [p.id, p]));

export type Params = Record<string, ParamValue>;

export function defaults(): Params {
  return Object.fromEntries(PARAMS.map((p) => [p.id, cloneValue(p.default)]));
}

export function cloneValue<T extends ParamValue>(v: T): T {
  return (Array.isArray(v) ? [...v] : v) as T;
}

/** Typed read helpers: the store holds ParamValue, these narrow it at the use site. */
export const num = (p: Params, id: string): number => p[id] as number;
export const bool = (p: Params, id: string): boolean => p[id] as boolean;
export const str = (p: Params, id: string): string => p[id] as string;
export const vec3 = (p: Params, id: string): Vec3Value => p[id] as Vec3Value;

/** Index of an enum's value, for its #define. */
export function enumIndex(def: EnumParam, value: string): number {
  return Math.max(0, def.options.findIndex((o) => o.value === value));
}
