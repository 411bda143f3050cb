// The pixel inspector's answer (`patina.inspect(x, y)`): the GPU read-back of one pixel turned into
// named values, the bump magnifier of its 3×3 neighbourhood, and the CPU mirror's values beside
// them (`cpu`). Pure: no GL, no DOM.

import type { Params } from '../params/schema';
import { mirrorShading, type MirrorResult, type Vec3 } from './cpu-mirror';
import { LIGHT_SLOTS, SLOT, slotReader } from './layout';
import type { InspectPixels } from './read-back';

export interface InspectOctave { frequency: number; amplitude: number; weight: number; value: number }
export interface InspectLight {
  light: number; on: boolean; NdotL: number; NdotV: number; NdotH: number; VdotH: number;
  D: number; G: number; F: Vec3; kd: Vec3; contribution: Vec3;
}

/** The thesis' bump at this pixel from its neighbours (thesis 3.2.2, bump/perturb.glsl bumpNormalThesis). */
export interface BumpMagnifier {
  /** Heights h of the 3×3 pixels, rows top to bottom as on screen; null where a neighbour shows the background. */
  heights: (number | null)[][];
  /** v1 = (2|Δp_x|, 0, s (h_right − h_left)), v2 = (0, 2|Δp_y|, s (h_up − h_down)) in the frame (screen x, screen y, N). */
  v1: Vec3;
  v2: Vec3;
  cross: Vec3;
  /** cross(v1, v2) taken to world space by the frame (Δx of the position, Δy of the position, N). */
  thesisNormal: Vec3;
  /** The shader's bumped normal at the pixel (world). */
  analyticNormal: Vec3;
  /** Angle between the two, degrees. */
  angle: number;
}

export interface Inspection {
  /** Canvas CSS pixel asked for, and the device pixel read (top-left origin). */
  x: number;
  y: number;
  pixel: { x: number; y: number };
  /** False where the pixel shows the background: then everything but `color.srgb` (null) is null. */
  covered: boolean;
  position: Vec3 | null;
  world: Vec3 | null;
  footprint: number | null;
  /** `exact` false: noiseQuality fast, each octave's value read from the tiled noise volume (as the sums are). */
  noise: { octaves: InspectOctave[]; fbm: number; turbulence: number; marble: number; exact: boolean } | null;
  fractal: number | null;
  height: number | null;
  threshold: number | null;
  clamped: boolean | null;
  normal: { geometric: Vec3; shading: Vec3; bumped: Vec3 } | null;
  layers: { dirt: number; roughness: number; albedo: number; metallic: number; relief: number; masks: Record<string, number> } | null;
  material: { albedo: Vec3; roughness: number; metallic: number; ao: number; base: { albedo: Vec3; roughness: number; metallic: number; ao: number } } | null;
  lights: InspectLight[];
  ambient: Vec3 | null;
  /** The glTF emissive term (emissiveFactor · emissive_strength · emissive texel, linear), added to the lit colour. */
  emissive: Vec3 | null;
  environment: string;
  color: { linear: Vec3 | null; exposure: number; exposed: Vec3 | null; toneMapped: Vec3 | null; srgb: Vec3 | null };
  bump: BumpMagnifier | null;
  /** Where the pixel shows blended (alphaMode BLEND) surfaces, them and what they are blended over; else null. */
  blend: BlendInspection | null;
  cpu: MirrorResult | null;
  gpu: { ms: number; pages: number };
}

/** One blended surface over the pixel. */
export interface BlendLayer {
  /** Its alpha (the material's, after its texture and vertex colour). */
  alpha: number;
  /** Its own colour, sRGB 0–255, before and after × alpha (the premultiplied value the canvas blends). */
  srgb: Vec3;
  premultiplied: Vec3;
  /** Window depth (0 near, 1 far) and world position. */
  depth: number;
  world: Vec3;
}

/**
 * A pixel that shows glass: the inspection's other fields describe the FRONT blended surface
 * (layers[0]); `color.srgb` is what the canvas shows, the layers composited over `behind`:
 * srgb = L₀ + (1 − a₀)(L₁ + (1 − a₁)(… + behind)), L the premultiplied colours (the renderer's
 * blendFunc(ONE, ONE_MINUS_SRC_ALPHA), back to front).
 */
export interface BlendInspection {
  /** The front surface's alpha, and the coverage of all the layers, 1 − Π(1 − aᵢ). */
  alpha: number;
  coverage: number;
  /** Nearest first (at most MAX_BLEND_LAYERS). */
  layers: BlendLayer[];
  /** What the layers are blended over, as the canvas holds it (sRGB 0–255), and the opaque surface there, inspected (null: the floor or the background). */
  behind: { srgb: Vec3; opaque: Inspection | null };
}

const v3 = (v: readonly number[]): Vec3 => [v[0], v[1], v[2]];
const sub = (a: Vec3, b: Vec3): Vec3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const scale = (a: Vec3, k: number): Vec3 => [a[0] * k, a[1] * k, a[2] * k];
const len = (a: Vec3): number => Math.hypot(a[0], a[1], a[2]);
const norm = (a: Vec3): Vec3 => scale(a, 1 / (len(a) || 1));
const dot = (a: Vec3, b: Vec3): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a: Vec3, b: Vec3): Vec3 => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];

export function buildInspection(read: InspectPixels, params: Readonly<Params>, css: { x: number; y: number }, pixelTop: number, pages: number): Inspection {
  const opaque = surfaceInspection(read.slots, read, params, css, pixelTop, pages);
  if (!read.layers.length || !read.behind) return opaque;
  const front = surfaceInspection(read.layers[0], read, params, css, pixelTop, pages);
  const layers: BlendLayer[] = read.layers.map((slots) => {
    const c = slotReader(slots[4]);
    const [r, g, b, alpha] = c(SLOT.FRAG);
    const premultiplied: Vec3 = [r * 255, g * 255, b * 255];
    return { alpha, premultiplied, srgb: scale(premultiplied, alpha > 0 ? 1 / alpha : 0), depth: c(SLOT.DEPTH)[0], world: v3(c(SLOT.WORLD)) };
  });
  const behind = scale(v3(read.behind), 255);
  let srgb = behind;
  for (let i = layers.length - 1; i >= 0; i--) srgb = [0, 1, 2].map((k) => layers[i].premultiplied[k] + (1 - layers[i].alpha) * srgb[k]) as Vec3;
  const coverage = 1 - layers.reduce((t, l) => t * (1 - l.alpha), 1);
  return {
    ...front,
    color: { ...front.color, srgb },
    blend: { alpha: layers[0].alpha, coverage, layers, behind: { srgb: behind, opaque: opaque.covered ? opaque : null } },
  };
}

function surfaceInspection(slots: Float32Array[], read: InspectPixels, params: Readonly<Params>, css: { x: number; y: number }, pixelTop: number, pages: number): Inspection {
  const at = slots.map(slotReader);
  const c = at[4]; // the centre of the 3×3 block
  const covered = c(SLOT.COVER)[0] > 0.5;
  const base = {
    x: css.x, y: css.y, pixel: { x: read.x, y: pixelTop }, covered, environment: String(params.environment),
    gpu: { ms: read.ms, pages: read.pages ?? pages }, blend: null,
  };
  if (!covered) {
    return {
      ...base, position: null, world: null, footprint: null, noise: null, fractal: null, height: null, threshold: null, clamped: null,
      normal: null, layers: null, material: null, lights: [], ambient: null, emissive: null, bump: null, cpu: null,
      color: { linear: null, exposure: params.exposure, exposed: null, toneMapped: null, srgb: null },
    };
  }
  const [, proceduralFlag, exactFlag, deformedFlag] = c(SLOT.COVER);
  const procedural = proceduralFlag > 0.5;
  const frag = c(SLOT.FRAG);
  const p = v3(c(SLOT.NOISE_P));
  const footprint = c(SLOT.NOISE_P)[3];
  const field = c(SLOT.FIELD);
  const heightSlot = c(SLOT.HEIGHT);
  const octaves: InspectOctave[] = [];
  for (let i = 0; i < params.octaves; i++) {
    const [frequency, amplitude, weight, value] = c(SLOT.OCTAVES + i);
    octaves.push({ frequency, amplitude, weight, value });
  }
  const lights: InspectLight[] = [];
  for (let i = 0; i < 4; i++) {
    const s = SLOT.LIGHTS + LIGHT_SLOTS * i;
    const [NdotL, D, G, on] = c(s);
    const [Fr, Fg, Fb, NdotV] = c(s + 1);
    const [kr, kg, kb, NdotH] = c(s + 2);
    const [cr, cg, cb, VdotH] = c(s + 3);
    lights.push({ light: i + 1, on: on > 0.5, NdotL, NdotV, NdotH, VdotH, D, G, F: [Fr, Fg, Fb], kd: [kr, kg, kb], contribution: [cr, cg, cb] });
  }
  const [mDirt, mRough, mAlbedo, mMetal] = c(SLOT.MASKS);
  const [mBump, mRelief] = c(SLOT.MASKS2);
  const [wDirt, wRough, wAlbedo, wMetal] = c(SLOT.LAYERS);
  const albedo = c(SLOT.ALBEDO);
  const material = c(SLOT.MATERIAL);
  const baseAlbedo = c(SLOT.BASE);
  const base2 = c(SLOT.BASE2);
  const normal = { geometric: v3(c(SLOT.GEOMETRIC)), shading: v3(c(SLOT.SHADING)), bumped: v3(c(SLOT.BUMPED)) };
  const baseMaterial = { albedo: v3(baseAlbedo), roughness: baseAlbedo[3], metallic: base2[0], ao: base2[1] };
  const linear = c(SLOT.LINEAR);
  const shaded = linear[3] > 0; // alpha is recorded only where the lights ran (not in a pipeline view)
  const world = v3(c(SLOT.WORLD));
  const cpu = mirrorShading(params, {
    p, footprint, world, view: v3(c(SLOT.VIEW)), normal: normal.shading, base: baseMaterial,
    masks: { dirt: mDirt, roughness: mRough, albedo: mAlbedo, metallic: mMetal, bump: mBump, relief: mRelief },
    emissive: { factor: v3(c(SLOT.EMISSIVE)), texel: v3(c(SLOT.EMISSIVE_TEXEL)) },
    procedural, deformed: deformedFlag > 0.5, gpuBumped: normal.bumped, gpuAmbient: v3(c(SLOT.AMBIENT)),
  });
  return {
    ...base,
    position: procedural ? p : null,
    world,
    footprint: procedural ? footprint : null,
    noise: procedural ? { octaves, fbm: field[0], turbulence: field[1], marble: field[2], exact: exactFlag > 0.5 } : null,
    fractal: procedural ? field[3] : null,
    height: procedural ? heightSlot[0] : null,
    threshold: procedural && params.bumpThresholdOn ? heightSlot[1] : null,
    clamped: procedural ? heightSlot[2] > 0.5 : null,
    normal,
    layers: { dirt: wDirt, roughness: wRough, albedo: wAlbedo, metallic: wMetal, relief: material[2], masks: { dirt: mDirt, roughness: mRough, albedo: mAlbedo, metallic: mMetal, bump: mBump, relief: mRelief } },
    material: { albedo: v3(albedo), roughness: albedo[3], metallic: material[0], ao: material[1], base: baseMaterial },
    lights,
    ambient: shaded ? v3(c(SLOT.AMBIENT)) : null,
    emissive: shaded ? [0, 1, 2].map((i) => c(SLOT.EMISSIVE)[i] * c(SLOT.EMISSIVE_TEXEL)[i]) as Vec3 : null,
    color: {
      linear: shaded ? v3(linear) : null,
      exposure: params.exposure,
      exposed: shaded ? scale(v3(linear), params.exposure) : null,
      toneMapped: shaded ? v3(c(SLOT.TONEMAPPED)) : null,
      srgb: [frag[0] * 255, frag[1] * 255, frag[2] * 255],
    },
    bump: procedural ? magnifier(at, params.bumpStrength, normal.bumped) : null,
    cpu,
  };
}

/** The thesis' cross-product normal from the 3×3 heights (GL rows: index j * 3 + i, j = 0 the bottom row). */
function magnifier(at: ReturnType<typeof slotReader>[], strength: number, analytic: Vec3): BumpMagnifier | null {
  const covered = (k: number) => at[k](SLOT.COVER)[0] > 0.5;
  const h = (k: number) => at[k](SLOT.HEIGHT)[0];
  const P = (k: number) => v3(at[k](SLOT.WORLD));
  const p = (k: number) => v3(at[k](SLOT.NOISE_P));
  const heights: (number | null)[][] = [2, 1, 0].map((j) => [0, 1, 2].map((i) => (covered(j * 3 + i) ? h(j * 3 + i) : null)));
  const [left, right, down, up] = [3, 5, 1, 7];
  if (![left, right, down, up].every(covered)) return { heights, v1: [0, 0, 0], v2: [0, 0, 0], cross: [0, 0, 0], thesisNormal: analytic, analyticNormal: analytic, angle: 0 };
  const dpx = scale(sub(p(right), p(left)), 0.5);
  const dpy = scale(sub(p(up), p(down)), 0.5);
  const v1: Vec3 = [2 * len(dpx), 0, strength * (h(right) - h(left))];
  const v2: Vec3 = [0, 2 * len(dpy), strength * (h(up) - h(down))];
  const n = cross(v1, v2);
  const ex = norm(sub(P(right), P(left)));
  const ey = norm(sub(P(up), P(down)));
  const N = v3(at[4](SLOT.SHADING));
  let world = norm([ex[0] * n[0] + ey[0] * n[1] + N[0] * n[2], ex[1] * n[0] + ey[1] * n[1] + N[1] * n[2], ex[2] * n[0] + ey[2] * n[1] + N[2] * n[2]]);
  if (dot(world, N) < 0) world = scale(world, -1);
  const angle = (Math.acos(Math.min(1, Math.max(-1, dot(world, norm(analytic))))) * 180) / Math.PI;
  return { heights, v1, v2, cross: n, thesisNormal: world, analyticNormal: analytic, angle };
}
