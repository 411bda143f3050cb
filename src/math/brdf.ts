// CPU mirror of src/shaders/brdf/*.glsl and src/shaders/common/{constants,color,tonemap}.glsl:
// change both together. Same formulas, same names in camelCase, used by the unit tests
// (energy conservation, normalisation, reciprocity) and by any CPU-side preview code.
// No DOM, no GL: plain numbers and [r, g, b] tuples (gl-matrix vec3 accepted as input).
//
// Citations (see the GLSL chunk headers for the full list):
//   Fresnel:        Schlick 1994, "An Inexpensive BRDF Model for Physically-Based Rendering"
//   GGX NDF:        Walter et al. 2007, "Microfacet Models for Refraction through Rough Surfaces"
//   Smith-Schlick:  Smith 1967; Schlick 1994; k = (r+1)^2/8 from Karis 2013 (UE4)
//   Cook-Torrance:  Cook and Torrance 1982; LearnOpenGL, PBR/Lighting (exact combination)
//   Blinn-Phong:    Blinn 1977; Phong<->Beckmann mapping Walter et al. 2007 / Karis 2013
//   sRGB:           IEC 61966-2-1:1999
//   Tone maps:      Reinhard et al. 2002; Stephen Hill's ACES fit (as in KhronosGroup/
//                   glTF-Sample-Viewer tonemapping.glsl); Khronos PBR Neutral (KhronosGroup/ToneMapping)

import type { ReadonlyVec3 } from 'gl-matrix';

/** Linear RGB triple or direction, returned by every vector-valued function here. */
export type RGB = [number, number, number];

// --- common/constants.glsl ---------------------------------------------------------------
export const PI = 3.14159265359;
export const INV_PI = 0.31830988618;
export const EPSILON = 1e-4;

// --- small vector helpers (private) -------------------------------------------------------
function dot(a: ReadonlyVec3, b: ReadonlyVec3): number {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

function normalize(a: ReadonlyVec3): RGB {
  const len = Math.hypot(a[0], a[1], a[2]);
  return len > 0 ? [a[0] / len, a[1] / len, a[2] / len] : [0, 0, 0];
}

function clamp(x: number, lo: number, hi: number): number {
  return Math.min(Math.max(x, lo), hi);
}

function mix(a: number, b: number, t: number): number {
  return a * (1 - t) + b * t;
}

// --- brdf/fresnel.glsl --------------------------------------------------------------------

/** F_Schlick: f0 + (1 − f0)(1 − VdotH)^5. */
export function fresnelSchlick(VdotH: number, f0: ReadonlyVec3): RGB {
  const m = clamp(1 - VdotH, 0, 1);
  const m2 = m * m;
  const m5 = m2 * m2 * m;
  return [f0[0] + (1 - f0[0]) * m5, f0[1] + (1 - f0[1]) * m5, f0[2] + (1 - f0[2]) * m5];
}

/** F0_metallic: mix(vec3(0.04), albedo, metallic). */
export function f0Metallic(albedo: ReadonlyVec3, metallic: number): RGB {
  return [mix(0.04, albedo[0], metallic), mix(0.04, albedo[1], metallic), mix(0.04, albedo[2], metallic)];
}

// --- brdf/distribution.glsl ---------------------------------------------------------------

/** D_GGX with alpha = roughness² (perceptual roughness): a²/(π((NdotH²)(a²−1)+1)²). */
export function distributionGGX(NdotH: number, roughness: number): number {
  const a = roughness * roughness;
  const a2 = a * a;
  const NdotH2 = NdotH * NdotH;
  const denom = NdotH2 * (a2 - 1) + 1;
  return a2 / (PI * denom * denom);
}

// --- brdf/geometry.glsl -------------------------------------------------------------------

/** G_SchlickGGX: x / (x(1 − k) + k). */
export function geometrySchlickGGX(NdotX: number, k: number): number {
  return NdotX / (NdotX * (1 - k) + k);
}

/** G_Smith with k = (roughness + 1)² / 8 (direct lighting). */
export function geometrySmith(NdotV: number, NdotL: number, roughness: number): number {
  const r = roughness + 1;
  const k = (r * r) / 8;
  return geometrySchlickGGX(NdotV, k) * geometrySchlickGGX(NdotL, k);
}

// --- brdf/cook-torrance.glsl --------------------------------------------------------------

/**
 * cookTorrance: returns f_r · NdotL, with
 * f_r = kD·albedo/π + D·G·F / (4·NdotV·NdotL + EPSILON), kD = (1 − F)(1 − metallic).
 * N, V, L are unit vectors (V and L point away from the surface). Returns [0,0,0] when NdotL ≤ 0.
 */
export function cookTorrance(
  N: ReadonlyVec3,
  V: ReadonlyVec3,
  L: ReadonlyVec3,
  albedo: ReadonlyVec3,
  metallic: number,
  roughness: number,
): RGB {
  const { diffuse, specular } = cookTorranceTerms(N, V, L, albedo, metallic, roughness);
  return [diffuse[0] + specular[0], diffuse[1] + specular[1], diffuse[2] + specular[2]];
}

// --- brdf/terms.glsl -----------------------------------------------------------------------

/** cookTorranceTerms: the terms of one light, kept apart (diffuse + specular = cookTorrance). */
export interface BrdfTerms {
  NdotL: number;
  NdotV: number;
  NdotH: number;
  VdotH: number;
  D: number;
  G: number;
  F: RGB;
  kd: RGB;
  /** kd·albedo/π·NdotL, 0 where NdotL ≤ 0 */
  diffuse: RGB;
  /** D·G·F/(4·NdotV·NdotL + EPSILON)·NdotL, 0 where NdotL ≤ 0 */
  specular: RGB;
}

export function cookTorranceTerms(
  N: ReadonlyVec3,
  V: ReadonlyVec3,
  L: ReadonlyVec3,
  albedo: ReadonlyVec3,
  metallic: number,
  roughness: number,
): BrdfTerms {
  const H = normalize([V[0] + L[0], V[1] + L[1], V[2] + L[2]]);
  const NdotL = Math.max(dot(N, L), 0);
  const NdotV = Math.max(dot(N, V), 0);
  const NdotH = Math.max(dot(N, H), 0);
  const VdotH = Math.max(dot(V, H), 0);
  const D = distributionGGX(NdotH, roughness);
  const G = geometrySmith(NdotV, NdotL, roughness);
  const F = fresnelSchlick(VdotH, f0Metallic(albedo, metallic));
  const kd: RGB = [(1 - F[0]) * (1 - metallic), (1 - F[1]) * (1 - metallic), (1 - F[2]) * (1 - metallic)];
  const lit = NdotL > 0 ? 1 : 0;
  const specDenom = 4 * NdotV * NdotL + EPSILON;
  const diffuse = kd.map((k, i) => (lit * k * albedo[i] * NdotL) / PI) as RGB;
  const specular = F.map((f) => (lit * D * G * f * NdotL) / specDenom) as RGB;
  return { NdotL, NdotV, NdotH, VdotH, D, G, F, kd, diffuse, specular };
}

// --- brdf/blinn-phong.glsl ----------------------------------------------------------------

/**
 * blinnPhong: classic, deliberately non-energy-conserving Blinn-Phong (thesis' Phong comparison,
 * Figures 11–12): albedo·NdotL + specularStrength·pow(NdotH, shininess); [0,0,0] when NdotL ≤ 0.
 */
export function blinnPhong(
  N: ReadonlyVec3,
  V: ReadonlyVec3,
  L: ReadonlyVec3,
  albedo: ReadonlyVec3,
  shininess: number,
  specularStrength: number,
): RGB {
  const NdotL = Math.max(dot(N, L), 0);
  if (NdotL <= 0) return [0, 0, 0];
  const H = normalize([V[0] + L[0], V[1] + L[1], V[2] + L[2]]);
  const NdotH = Math.max(dot(N, H), 0);
  const specular = specularStrength * Math.pow(NdotH, shininess);
  return [albedo[0] * NdotL + specular, albedo[1] * NdotL + specular, albedo[2] * NdotL + specular];
}

/** shininessFromRoughness: 2 / max(roughness⁴, 1e-4) − 2, clamped to [1, 2048]. */
export function shininessFromRoughness(roughness: number): number {
  const r2 = roughness * roughness;
  const a2 = Math.max(r2 * r2, 1e-4);
  return clamp(2 / a2 - 2, 1, 2048);
}

// --- common/color.glsl (scalar) -----------------------------------------------------------

/** Exact IEC 61966-2-1 sRGB decode. */
export function srgbToLinear(c: number): number {
  return c <= 0.04045 ? c / 12.92 : Math.pow((Math.max(c, 0) + 0.055) / 1.055, 2.4);
}

/** Exact IEC 61966-2-1 sRGB encode. */
export function linearToSrgb(c: number): number {
  return c <= 0.0031308 ? c * 12.92 : 1.055 * Math.pow(Math.max(c, 0), 1 / 2.4) - 0.055;
}

// --- common/tonemap.glsl ------------------------------------------------------------------

/** Reinhard: c / (1 + c) per channel. */
export function toneMapReinhard(c: ReadonlyVec3): RGB {
  return [c[0] / (1 + c[0]), c[1] / (1 + c[1]), c[2] / (1 + c[2])];
}

/** Three columns of a GLSL-style (column-major) mat3. */
export type Mat3Columns = readonly [Readonly<RGB>, Readonly<RGB>, Readonly<RGB>];

/** ACES input matrix (sRGB → XYZ → D65_2_D60 → AP1 → RRT_SAT), columns as in the GLSL mat3(). */
export const ACES_INPUT_COLUMNS: Mat3Columns = [
  [0.59719, 0.076, 0.0284],
  [0.35458, 0.90834, 0.13383],
  [0.04823, 0.01566, 0.83777],
];
/** ACES output matrix (ODT_SAT → XYZ → D60_2_D65 → sRGB), columns as in the GLSL mat3(). */
export const ACES_OUTPUT_COLUMNS: Mat3Columns = [
  [1.60475, -0.10208, -0.00327],
  [-0.53108, 1.10813, -0.07276],
  [-0.07367, -0.00605, 1.07602],
];

function mulColumnMajor(cols: Mat3Columns, v: ReadonlyVec3): RGB {
  const [c0, c1, c2] = cols;
  return [
    c0[0] * v[0] + c1[0] * v[1] + c2[0] * v[2],
    c0[1] * v[0] + c1[1] * v[1] + c2[1] * v[2],
    c0[2] * v[0] + c1[2] * v[1] + c2[2] * v[2],
  ];
}

/** ACES filmic fit (Stephen Hill): input matrix, RRT+ODT rational fit, output matrix, clamp [0,1]. */
export function toneMapACES(c: ReadonlyVec3): RGB {
  const v = mulColumnMajor(ACES_INPUT_COLUMNS, c);
  const fit = v.map((x) => (x * (x + 0.0245786) - 0.000090537) / (x * (0.983729 * x + 0.432951) + 0.238081)) as RGB;
  const o = mulColumnMajor(ACES_OUTPUT_COLUMNS, fit);
  return [clamp(o[0], 0, 1), clamp(o[1], 0, 1), clamp(o[2], 0, 1)];
}

/** Khronos PBR Neutral tone mapper (reference code: startCompression 0.8 − 0.04, desaturation 0.15). */
export function toneMapPbrNeutral(color: ReadonlyVec3): RGB {
  const startCompression = 0.8 - 0.04;
  const desaturation = 0.15;

  const x = Math.min(color[0], color[1], color[2]);
  const offset = x < 0.08 ? x - 6.25 * x * x : 0.04;
  let c: RGB = [color[0] - offset, color[1] - offset, color[2] - offset];

  const peak = Math.max(c[0], c[1], c[2]);
  if (peak < startCompression) return c;

  const d = 1 - startCompression;
  const newPeak = 1 - (d * d) / (peak + d - startCompression);
  const s = newPeak / peak;
  c = [c[0] * s, c[1] * s, c[2] * s];

  const g = 1 - 1 / (desaturation * (peak - newPeak) + 1);
  return [mix(c[0], newPeak, g), mix(c[1], newPeak, g), mix(c[2], newPeak, g)];
}

/** Values of the GLSL `TONEMAP` define. */
export const TONEMAP_NONE = 0;
export const TONEMAP_REINHARD = 1;
export const TONEMAP_ACES = 2;
export const TONEMAP_PBR_NEUTRAL = 3;
export type ToneMapMode = typeof TONEMAP_NONE | typeof TONEMAP_REINHARD | typeof TONEMAP_ACES | typeof TONEMAP_PBR_NEUTRAL;

/** toneMap: multiply by exposure, then apply the operator `mode` (GLSL: the TONEMAP define, default 1). */
export function toneMap(c: ReadonlyVec3, exposure: number, mode: ToneMapMode = TONEMAP_REINHARD): RGB {
  const e: RGB = [c[0] * exposure, c[1] * exposure, c[2] * exposure];
  switch (mode) {
    case TONEMAP_REINHARD:
      return toneMapReinhard(e);
    case TONEMAP_ACES:
      return toneMapACES(e);
    case TONEMAP_PBR_NEUTRAL:
      return toneMapPbrNeutral(e);
    default:
      return e;
  }
}
