// The pixel inspector's CPU side: the shading of one fragment recomputed in float64 from the
// inputs the GPU's read-back gives (noise-space position and footprint, world position, view
// vector, the normal before the bump, the material before the layers, the placement masks),
// with the CPU mirrors of the noise (math/noise.ts) and the BRDF (math/brdf.ts), the nature
// studies' colours (studies/*.glsl) and the glTF emissive term. What it cannot
// mirror it takes from the GPU and says so (`fromGpu`): the environment light's term, and the bump
// normal of the thesis method (screen-space neighbours) or of UV / deformed noise spaces.

import { cookTorranceTerms, blinnPhong, fresnelSchlick, shininessFromRoughness, linearToSrgb, toneMap, INV_PI, TONEMAP_ACES, TONEMAP_NONE, TONEMAP_PBR_NEUTRAL, TONEMAP_REINHARD, type RGB, type ToneMapMode } from '../math/brdf';
import { marbleGradient, octaveSumsGrad, octaveWeight, cnoise, seedLattice, type FractalOptions, type MarbleOptions, type NoiseGrad } from '../math/noise';
import { hexToLinear } from '../render/uniforms';
import type { Params } from '../params/schema';

export type Vec3 = [number, number, number];

export interface MirrorInputs {
  p: Vec3;
  footprint: number;
  world: Vec3;
  view: Vec3;
  /** The normal before the bump (normal map applied). */
  normal: Vec3;
  base: { albedo: Vec3; roughness: number; metallic: number; ao: number };
  masks: { dirt: number; roughness: number; albedo: number; metallic: number; bump: number; relief: number };
  /** Whether the variant has the procedural block (GPU slot COVER.y) and a deformed (animated) mesh (COVER.w). */
  procedural: boolean;
  deformed: boolean;
  /** The glTF emissive term's inputs: emissiveFactor · emissive_strength, and the emissive texture's sample. */
  emissive: { factor: Vec3; texel: Vec3 };
  /** The GPU's bumped normal and ambient term, used where the mirror cannot follow. */
  gpuBumped: Vec3;
  gpuAmbient: Vec3;
}

export interface MirrorOctave { frequency: number; amplitude: number; weight: number; value: number }
export interface MirrorLight { light: number; on: boolean; NdotL: number; D: number; G: number; F: Vec3; kd: Vec3; contribution: Vec3 }

export interface MirrorResult {
  noise: { octaves: MirrorOctave[]; fbm: number; turbulence: number; marble: number } | null;
  fractal: number | null;
  height: number | null;
  clamped: boolean | null;
  layers: { dirt: number; roughness: number; albedo: number; metallic: number; relief: number };
  normal: { bumped: Vec3 };
  material: { albedo: Vec3; roughness: number; metallic: number; ao: number };
  lights: MirrorLight[];
  ambient: Vec3;
  /** The glTF emissive term, factor × texel (linear). */
  emissive: Vec3;
  /** The nature study's part (studies/*.glsl), null without one: clouds and sun replace the lit colour by their `emission`; marble and water set the albedo (and water adds the sky's Fresnel `reflection`). */
  study: { kind: string; emission: Vec3 | null; reflection: Vec3 | null } | null;
  /** For clouds and sun, `linear` is the emission and `toneMapped` what is encoded (the clouds' colour is not tone-mapped). */
  color: { linear: Vec3; toneMapped: Vec3; srgb: Vec3 };
  /** The values taken from the GPU instead of recomputed. */
  fromGpu: string[];
}

const TONEMAPS: Record<string, ToneMapMode> = { none: TONEMAP_NONE, reinhard: TONEMAP_REINHARD, aces: TONEMAP_ACES, neutral: TONEMAP_PBR_NEUTRAL };
const AXES: Record<string, Vec3> = { x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, 1] };

const clamp01 = (x: number): number => Math.min(1, Math.max(0, x));
const mix = (a: number, b: number, t: number): number => a * (1 - t) + b * t;
const mix3 = (a: Vec3, b: Vec3, t: number): Vec3 => [mix(a[0], b[0], t), mix(a[1], b[1], t), mix(a[2], b[2], t)];
const dot = (a: Vec3, b: Vec3): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
function normalize(a: Vec3): Vec3 {
  const l = Math.hypot(a[0], a[1], a[2]) || 1;
  return [a[0] / l, a[1] / l, a[2] / l];
}

const smoothstep = (e0: number, e1: number, x: number): number => {
  const t = clamp01((x - e0) / (e1 - e0));
  return t * t * (3 - 2 * t);
};
/** studies/clouds.glsl cloudsColor. */
function cloudsColor(fbm: number, sky: Vec3, cloud: Vec3, cover: number, softness: number): Vec3 {
  const level = 1 - cover;
  const w = 0.5 * softness;
  return mix3(sky, cloud, smoothstep(level - w, level + w, fbm * 0.5 + 0.5));
}
/** studies/sun.glsl sunColor × limbDarkening. */
function sunColor(turbulence: number, cool: Vec3, hot: Vec3, intensity: number, NdotV: number, u: number): Vec3 {
  const limb = 1 - u * (1 - clamp01(NdotV));
  return mix3(cool, hot, clamp01(2 * turbulence)).map((c) => intensity * c * limb) as Vec3;
}
/** studies/marble.glsl marbleAlbedo. */
const marbleAlbedo = (marble: number, stone: Vec3, vein: Vec3, sharpness: number): Vec3 => mix3(stone, vein, Math.pow(clamp01(1 - marble), sharpness));

/** material/layers.glsl layerWeight. */
const layerWeight = (f: number, amount: number, contrast: number, bias: number): number => amount * clamp01(contrast * f + bias);

export function mirrorShading(params: Readonly<Params>, g: MirrorInputs): MirrorResult {
  const fromGpu: string[] = [];
  const fractal: FractalOptions = {
    frequency: params.frequency, amplitude: params.amplitude, persistence: params.persistence,
    lacunarity: params.lacunarity, octaves: params.octaves, seed: params.noiseSeed,
  };
  const marble: MarbleOptions = { axis: AXES[params.marbleAxis] ?? AXES.x, k: params.marbleFrequency, s: params.marbleDistortion };
  const footprint = params.bandLimit ? g.footprint : 0;
  const [x, y, z] = g.p;

  let noise: MirrorResult['noise'] = null;
  let fields: Record<string, NoiseGrad> | null = null;
  if (g.procedural) {
    const { shift, phase } = seedLattice(params.noiseSeed);
    const octaves: MirrorOctave[] = [];
    let f = fractal.frequency;
    let a = fractal.amplitude;
    for (let i = 0; i < params.octaves; i++) {
      const value = cnoise(f * x + phase[0], f * y + phase[1], f * z + phase[2], shift);
      octaves.push({ frequency: f, amplitude: a, weight: footprint > 0 ? octaveWeight(f, footprint) : 1, value });
      f *= fractal.lacunarity;
      a *= fractal.persistence;
    }
    const sums = octaveSumsGrad(x, y, z, fractal, footprint);
    const m = marbleGradient(sums.fbm, x, y, z, marble);
    fields = { fbm: sums.fbm, turbulence: sums.turbulence, marble: m };
    noise = { octaves, fbm: sums.fbm[0], turbulence: sums.turbulence[0], marble: m[0] };
  }
  const fieldOf = (which: string): NoiseGrad => fields?.[which] ?? [0, 0, 0, 0];

  // Layers (material/layers.glsl applyMaterialLayers), in the shader's order.
  let albedo: Vec3 = [...g.base.albedo];
  let roughness = g.base.roughness;
  let metallic = g.base.metallic;
  const weights = { dirt: 0, roughness: 0, albedo: 0, metallic: 0, relief: 0 };
  if (fields) {
    if (params.dirtOn) {
      weights.dirt = g.masks.dirt * layerWeight(fieldOf(params.dirtFractal)[0], params.dirtAmount, params.dirtContrast, params.dirtBias);
      albedo = mix3(albedo, hexToLinear(params.dirtColor) as Vec3, weights.dirt);
    }
    if (params.albedoNoiseOn) {
      const amount = g.masks.albedo * params.albedoAmount;
      weights.albedo = amount;
      const k = mix(1, clamp01(params.albedoContrast * fieldOf(params.albedoFractal)[0] + params.albedoBias), amount);
      albedo = [albedo[0] * k, albedo[1] * k, albedo[2] * k];
    }
    if (params.roughnessNoiseOn) {
      weights.roughness = g.masks.roughness * layerWeight(fieldOf(params.roughnessFractal)[0], params.roughnessAmount, params.roughnessContrast, params.roughnessBias);
      roughness = mix(roughness, params.roughnessTarget, weights.roughness);
    }
    if (params.metallicNoiseOn) {
      weights.metallic = g.masks.metallic * layerWeight(fieldOf(params.metallicFractal)[0], params.metallicAmount, params.metallicContrast, params.metallicBias);
      metallic = mix(metallic, params.metallicTarget, weights.metallic);
    }
  }

  // Height (bump/height.glsl, bump/procedural-bump.glsl): h = min(threshold, f) as a clamp.
  let height: number | null = null;
  let clamped: boolean | null = null;
  let fractalValue: number | null = null;
  let N = g.normal;
  if (fields) {
    const source = fieldOf(params.bumpFractal);
    const threshold = params.bumpThresholdOn ? params.bumpThreshold : 1e9;
    fractalValue = source[0];
    clamped = !(source[0] < threshold);
    let h: NoiseGrad = clamped ? [threshold, 0, 0, 0] : [...source];
    if (params.bumpInvert) h = h.map((v) => -v) as NoiseGrad;
    height = h[0];
    if (params.bumpOn) {
      const analytic = params.bumpMethod === 'analytic' && params.noiseSpace !== 'uv' && !g.deformed;
      if (analytic) {
        const grad: Vec3 = [h[1], h[2], h[3]];
        const gN = dot(grad, N);
        const bumped = normalize([N[0] - params.bumpStrength * (grad[0] - gN * N[0]), N[1] - params.bumpStrength * (grad[1] - gN * N[1]), N[2] - params.bumpStrength * (grad[2] - gN * N[2])]);
        N = normalize(mix3(N, bumped, g.masks.bump));
      } else {
        N = g.gpuBumped;
        fromGpu.push('normal.bumped');
      }
    }
    if (params.reliefOn) {
      const level = params.bumpThresholdOn ? threshold : 0;
      weights.relief = g.masks.relief * params.reliefAmount * clamp01((level - source[0]) * params.reliefSharpness);
      albedo = mix3(albedo, hexToLinear(params.reliefColor) as Vec3, weights.relief);
      roughness = mix(roughness, params.reliefRoughness, weights.relief);
      metallic = mix(metallic, params.reliefMetallic, weights.relief);
    }
  }

  // Nature studies (studies/nature-study.glsl), after the relief colour.
  const kind = fields && params.study !== 'none' ? String(params.study) : null;
  const toneMapping = TONEMAPS[params.toneMapping] ?? TONEMAP_REINHARD;
  const emissive = g.emissive.factor.map((f, i) => f * g.emissive.texel[i]) as Vec3;
  const base = { noise, fractal: fractalValue, height, clamped, layers: weights, normal: { bumped: N }, material: { albedo, roughness, metallic, ao: g.base.ao }, emissive, fromGpu };
  if (kind === 'clouds' || kind === 'sun') {
    // Emissive studies: their colour replaces the lit surface (no light, no ambient, no emissive term).
    const emission = kind === 'clouds'
      ? cloudsColor(fieldOf('fbm')[0], hexToLinear(params.skyColor) as Vec3, hexToLinear(params.cloudColor) as Vec3, params.cloudCover, params.cloudSoftness)
      : sunColor(fieldOf('turbulence')[0], hexToLinear(params.sunColorA) as Vec3, hexToLinear(params.sunColorB) as Vec3, params.sunIntensity, dot(N, g.view), params.limbDarkening);
    const shown = kind === 'clouds' ? emission : (toneMap(emission, params.exposure, toneMapping) as Vec3);
    return {
      ...base, lights: [], ambient: [0, 0, 0], study: { kind, emission, reflection: null },
      color: { linear: emission, toneMapped: shown, srgb: shown.map((c) => linearToSrgb(clamp01(c)) * 255) as Vec3 },
    };
  }
  let reflection: Vec3 | null = null;
  if (kind === 'marble') albedo = marbleAlbedo(fieldOf('marble')[0], hexToLinear(params.marbleColorA) as Vec3, hexToLinear(params.marbleColorB) as Vec3, params.marbleSharpness);
  if (kind === 'water') {
    albedo = hexToLinear(params.waterColor) as Vec3;
    metallic = 0;
    const sky = hexToLinear(params.skyColor) as Vec3;
    reflection = fresnelSchlick(clamp01(dot(N, g.view)), [0.02, 0.02, 0.02]).map((f, i) => f * sky[i]) as Vec3;
  }

  // Lights (lighting/point-lights.glsl, brdf/terms.glsl).
  const lights: MirrorLight[] = [];
  const linear: Vec3 = [0, 0, 0];
  for (let n = 1; n <= 4; n++) {
    const id = n as 1 | 2 | 3 | 4;
    const position = params[`light${id}Position`] as Vec3;
    const colour = hexToLinear(params[`light${id}Color`]) as Vec3;
    const intensity = params[`light${id}Intensity`];
    const on = params[`light${id}On`];
    const toLight: Vec3 = [position[0] - g.world[0], position[1] - g.world[1], position[2] - g.world[2]];
    const d2 = Math.max(dot(toLight, toLight), 1e-8);
    const L: Vec3 = [toLight[0] / Math.sqrt(d2), toLight[1] / Math.sqrt(d2), toLight[2] / Math.sqrt(d2)];
    const radiance = colour.map((c) => (c * intensity) / d2) as Vec3;
    const t = cookTorranceTerms(N, g.view, L, albedo, metallic, roughness);
    const brdf: RGB = params.shading === 'phong'
      ? blinnPhong(N, g.view, L, albedo, shininessFromRoughness(roughness), 1).map((v) => v * INV_PI) as RGB
      : [t.diffuse[0] + t.specular[0], t.diffuse[1] + t.specular[1], t.diffuse[2] + t.specular[2]];
    const contribution = brdf.map((b, i) => (on ? b * radiance[i] : 0)) as Vec3;
    for (let i = 0; i < 3; i++) linear[i] += contribution[i];
    lights.push({ light: n, on, NdotL: t.NdotL, D: t.D, G: t.G, F: [...t.F], kd: [...t.kd], contribution });
  }

  let ambient: Vec3;
  if (params.environment === 'none') ambient = albedo.map((c) => params.ambient * c * g.base.ao) as Vec3;
  else {
    ambient = g.gpuAmbient;
    fromGpu.push('ambient');
  }
  for (let i = 0; i < 3; i++) linear[i] += ambient[i] + emissive[i] + (reflection?.[i] ?? 0);
  const toneMapped = toneMap(linear, params.exposure, toneMapping) as Vec3;
  const srgb = toneMapped.map((c) => linearToSrgb(clamp01(c)) * 255) as Vec3;
  return {
    ...base, material: { albedo, roughness, metallic, ao: g.base.ao }, lights, ambient,
    study: kind ? { kind, emission: null, reflection } : null, color: { linear, toneMapped, srgb },
  };
}
