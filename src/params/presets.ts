// Named presets: one per thesis figure, plus a few of our own. A preset is a partial parameter
// set applied on top of the defaults, and optionally a bundled model. Loadable by API, URL
// (?preset=) and the panel's picker.

import { defaults, type Params } from './schema';
import { THESIS_LIGHTING } from './lighting-looks';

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

/** The thesis' plain metal (LearnOpenGL's PBR scene): light grey, metallic, roughness 0.35. */
const METAL: Partial<Params> = { materialOverride: true, albedo: '#f2f2f2', metallic: 1, roughness: 0.35, ao: 1 };
/** The thesis' white object under dirt (Figures 13–14). */
const WHITE: Partial<Params> = { materialOverride: true, albedo: '#ffffff', metallic: 0, roughness: 0.5, ao: 1 };

function thresholdSweep(
  figure: number,
  fractal: 'turbulence' | 'fbm' | 'marble',
  thresholds: (number | null)[],
  looksLike: string,
  extra: Partial<Params> = {},
): Preset[] {
  return thresholds.map((t, i): Preset => {
    const letter = String.fromCharCode(97 + i);
    return {
      id: `fig${figure}${letter}`,
      label: `${figure}${letter}: ${t === null ? 'no threshold' : `min(${t}, ${fractal})`}`,
      group: `Figure ${figure} — ${fractal} bump (${looksLike})`,
      doc:
        t === null
          ? `The ${fractal} applied directly as the height: every point is perturbed and the surface looks polluted.`
          : `h = min(${t}, ${fractal}(p)): only the valleys below ${t} stay bumped. Lower thresholds give finer, sparser ${looksLike}.`,
      model: 'sphere',
      params: {
        ...METAL,
        bumpOn: true,
        bumpMethod: 'thesis',
        bumpFractal: fractal,
        bumpThresholdOn: t !== null,
        ...(t !== null ? { bumpThreshold: t } : {}),
        ...extra,
      },
    };
  });
}

/**
 * Paint worn through to bare steel on the edges: the dirt layer at full strength turns the colour
 * to `steel` and the metallic layer turns it to metal, both only where the edge mask says (its
 * break-up by the fBm makes the border ragged).
 */
function steelThroughPaintOnEdges(steel: string): Partial<Params> {
  return {
    dirtOn: true, dirtFractal: 'fbm', dirtColor: steel, dirtAmount: 1, dirtContrast: 0, dirtBias: 1, dirtMask: 'edge',
    metallicNoiseOn: true, metallicFractal: 'fbm', metallicTarget: 1, metallicAmount: 1, metallicContrast: 0, metallicBias: 1, metallicMask: 'edge',
  };
}

/** Our own looks, lit by the studio environment (the default); every other preset is a thesis figure or study. */
export const STUDIO_LOOKS: ReadonlySet<string> = new Set([
  'default', 'weathered-bronze', 'painted-steel-chipped', 'dusty-vase', 'robot-edge-worn', 'cube-paint-worn', 'bowl-grime',
  // Figure 21 with the placement masks the thesis lacked: no longer the thesis' picture, so it gets the studio.
  'fig21-rusty-staircase',
]);

/** A thesis preset keeps the thesis' own lighting (point lights, ambient term, Reinhard, dark void, no floor). */
function withThesisLighting(preset: Preset): Preset {
  return STUDIO_LOOKS.has(preset.id) ? preset : { ...preset, params: { ...THESIS_LIGHTING, ...preset.params } };
}

const ALL_PRESETS: readonly Preset[] = [
  {
    id: 'default',
    label: 'Default',
    group: 'Patina',
    doc: "The model's own material in the studio environment, with four white point lights on top.",
    params: {},
  },
  // Chapter 1: nature studies (Figures 4–8).
  {
    id: 'clouds-sky',
    label: 'Clouds on a sky plane',
    group: 'Figures 4–8 — nature studies',
    doc: 'fBm mixes sky blue and white (Figure 4), drifting slowly with time. Cover and softness shape the clouds.',
    model: 'grid',
    params: { study: 'clouds', frequency: 3, octaves: 6, noiseFlow: [0.04, 0, 0.02] },
  },
  {
    id: 'clouds-sphere',
    label: 'Clouds as a 3D texture on a sphere',
    group: 'Figures 4–8 — nature studies',
    doc: 'The same fBm clouds evaluated in 3D on a sphere: no seams, no stretching, because the noise lives in space, not in UV.',
    model: 'sphere',
    params: { study: 'clouds', frequency: 2, octaves: 6, cloudCover: 0.45, noiseFlow: [0.04, 0, 0.02] },
  },
  {
    id: 'sun-surface',
    label: 'Sun surface',
    group: 'Figures 4–8 — nature studies',
    doc: 'Turbulence mixes orange and yellow on an emissive sphere (Figure 5); moving the noise through space makes it boil. Limb darkening dims the edge.',
    model: 'sphere',
    params: { study: 'sun', frequency: 3, octaves: 6, noiseFlow: [0, 0.05, 0.12] },
  },
  {
    id: 'marble-vase',
    label: 'Marble vase',
    group: 'Figures 4–8 — nature studies',
    doc: '|sin(k·x + s·fBm)| veins on the vase (Figure 6), lit as a polished dielectric with PBR. The x axis gives vertical veins, as in the thesis.',
    model: 'vase',
    params: { study: 'marble', materialOverride: true, metallic: 0, roughness: 0.18, frequency: 2, octaves: 6, marbleFrequency: 18, marbleDistortion: 5, marbleSharpness: 10, marbleAxis: 'x' },
  },
  ...[3, 4, 5, 6].map((octaves): Preset => ({
    id: `water-${octaves}-octaves`,
    label: `Water, ${octaves} octaves`,
    group: 'Figures 4–8 — nature studies',
    doc:
      octaves === 4
        ? 'A grid displaced by fBm(x, y + t·flow, t) with 4 octaves, which the thesis found the most natural (Figure 8b).'
        : `The water grid with ${octaves} octaves (Figure 8${'a?cd'[octaves - 3]}): ${octaves < 4 ? 'smooth, rolling swell' : 'ever finer ripples on the swell'}.`,
    params: {
      study: 'water',
      materialOverride: true,
      metallic: 0,
      roughness: 0.08,
      octaves,
      frequency: 3,
      amplitude: 0.5,
      waterResolution: '256',
    },
  })),
  // Figure 10: LearnOpenGL's metallic × roughness grid, each sphere with its own material.
  {
    id: 'fig10',
    label: 'Sphere grid, metallic × roughness',
    group: 'Figure 10 — PBR parameters',
    doc: 'Seven rows rising in metallic (bottom 0, top 1) and seven columns falling in roughness (left 1, right 0.05): highlights tighten and brighten towards the top right.',
    model: 'sphere-grid',
    params: { materialOverride: false, shading: 'pbr' },
  },
  // Figures 11–12: Phong vs PBR.
  {
    id: 'fig11-pbr',
    label: 'Earring, PBR',
    group: 'Figures 11–12 — Phong vs PBR',
    doc: 'The metal earring with Cook-Torrance shading: the hoop and the pendant reflect in the albedo\'s colour, with no diffuse part.',
    model: 'earring',
    params: { ...METAL, shading: 'pbr' },
  },
  {
    id: 'fig11-phong',
    label: 'Earring, Phong',
    group: 'Figures 11–12 — Phong vs PBR',
    doc: 'The same earring with Blinn-Phong: a diffuse grey body with white highlights, which reads as plastic rather than metal.',
    model: 'earring',
    params: { ...METAL, shading: 'phong' },
  },
  {
    id: 'fig12-pbr',
    label: 'Robot, PBR',
    group: 'Figures 11–12 — Phong vs PBR',
    doc: 'The plain metal robot with Cook-Torrance shading: highlights widen and dim with roughness, and the metal takes its colour from the albedo.',
    model: 'robot',
    params: { ...METAL, shading: 'pbr' },
  },
  {
    id: 'fig12-phong',
    label: 'Robot, Phong',
    group: 'Figures 11–12 — Phong vs PBR',
    doc: 'The same robot with Blinn-Phong: a white plastic-looking highlight on a diffuse body, and no energy conservation.',
    model: 'robot',
    params: { ...METAL, shading: 'phong' },
  },
  // Figures 13–14: dirt colour.
  {
    id: 'fig13-light-dirt',
    label: 'Robot, light dirt (turbulence)',
    group: 'Figures 13–14 — dirt colour',
    doc: 'mix(white, light brown, turbulence): light, patchy dirt.',
    model: 'robot',
    params: { ...WHITE, dirtOn: true, dirtFractal: 'turbulence', dirtContrast: 1.6 },
  },
  {
    id: 'fig13-heavy-dirt',
    label: 'Robot, heavy dirt (fBm)',
    group: 'Figures 13–14 — dirt colour',
    doc: 'mix(white, light brown, fBm): larger, heavier stains.',
    model: 'robot',
    params: { ...WHITE, dirtOn: true, dirtFractal: 'fbm', dirtColor: '#7a5a3a', dirtContrast: 3, dirtBias: 0.25 },
  },
  {
    id: 'fig14-light-dirt',
    label: 'Earring, light dirt (turbulence)',
    group: 'Figures 13–14 — dirt colour',
    doc: 'The earring under light turbulence dirt.',
    model: 'earring',
    params: { ...WHITE, dirtOn: true, dirtFractal: 'turbulence', dirtContrast: 1.6 },
  },
  {
    id: 'fig14-heavy-dirt',
    label: 'Earring, heavy dirt (fBm)',
    group: 'Figures 13–14 — dirt colour',
    doc: 'The earring under heavy fBm dirt.',
    model: 'earring',
    params: { ...WHITE, dirtOn: true, dirtFractal: 'fbm', dirtColor: '#7a5a3a', dirtContrast: 3, dirtBias: 0.25 },
  },
  // Figure 15: noise in place of material maps.
  {
    id: 'fig15a-roughness',
    label: '15a: noise as roughness',
    group: 'Figure 15 — noise into PBR maps',
    doc: 'Noise in place of the roughness map: some areas polished, some dull — a worn look.',
    model: 'teapot',
    params: { ...METAL, roughness: 0.15, roughnessNoiseOn: true, roughnessFractal: 'fbm', roughnessTarget: 0.8, roughnessContrast: 1.5, roughnessBias: 0.5 },
  },
  {
    id: 'fig15b-albedo',
    label: '15b: noise as albedo',
    group: 'Figure 15 — noise into PBR maps',
    doc: 'Noise in place of the albedo map: a dirty look, less convincing on a metal whose albedo only tints its reflections.',
    model: 'teapot',
    params: { ...METAL, albedoNoiseOn: true, albedoFractal: 'fbm', albedoContrast: 1, albedoBias: 0.5 },
  },
  // Figures 17–19: threshold sweeps of the bump's height function.
  ...thresholdSweep(17, 'turbulence', [null, 0.3, 0.2, 0.1, 0.05], 'scratches'),
  ...thresholdSweep(18, 'fbm', [null, 0.3, 0.2, 0.1, 0.05, 0.01], 'corrosion'),
  ...thresholdSweep(19, 'marble', [null, 0.3, 0.2, 0.1, 0.05], 'cracks'),
  // Figure 20: metal teapot, bump plus roughness noise.
  ...(['fbm', 'turbulence', 'marble'] as const).map((f, i): Preset => ({
    id: `fig20${'abc'[i]}`,
    label: `20${'abc'[i]}: teapot, ${f}`,
    group: 'Figure 20 — metal teapot, bump + worn roughness',
    doc: `PBR metal with a ${f} bump (threshold 0.1) and the same ${f} driving the roughness.`,
    model: 'teapot',
    params: {
      ...METAL,
      bumpOn: true,
      bumpFractal: f,
      bumpThreshold: 0.1,
      roughnessNoiseOn: true,
      roughnessFractal: f,
      roughnessTarget: 0.75,
      roughnessContrast: f === 'fbm' ? 1 : 1.5,
      roughnessBias: f === 'fbm' ? 0.5 : 0,
    },
  })),
  // Figure 21: the rusty industrial staircase.
  {
    id: 'fig21-rusty-staircase',
    label: 'Rusty industrial staircase',
    group: 'Figure 21 — bump with colour',
    doc: 'fBm corrosion pits filled with rust: the same height drives the bump and the colour, so the rust sits exactly in the pits — and, with the placement masks the thesis lacked, only in the cavities and corners, while the nosings and rail tops are worn bright and dust lies on the treads.',
    model: 'staircase',
    params: {
      materialOverride: true,
      albedo: '#8c9094',
      metallic: 0.9,
      roughness: 0.45,
      bumpOn: true,
      bumpFractal: 'fbm',
      bumpThreshold: 0.05,
      bumpStrength: 0.08,
      reliefOn: true,
      reliefColor: '#6e2f12',
      reliefSharpness: 12,
      reliefMask: 'cavity',
      bumpMask: 'cavity',
      dirtOn: true,
      dirtFractal: 'turbulence',
      dirtColor: '#8a7a66',
      dirtAmount: 0.8,
      dirtMask: 'up',
      roughnessNoiseOn: true,
      roughnessFractal: 'turbulence',
      roughnessTarget: 0.12,
      roughnessAmount: 1,
      roughnessContrast: 3,
      roughnessBias: 0.6,
      roughnessMask: 'edge',
      maskEdgeWidth: 0.01,
      maskCurvature: 15, // the rails are thin tubes (R·H ≈ 25): only their most curved parts count as edges
      frequency: 5,
    },
  },
  // Our own first impressions.
  {
    id: 'weathered-bronze',
    label: 'Weathered bronze',
    group: 'Patina looks',
    doc: 'Bronze with green verdigris rising from the foot, where water stands and runs off (the height mask, broken up by the fBm), and a clean polished shoulder. A smooth vase has no recesses for the cavity mask to find.',
    model: 'vase',
    params: {
      materialOverride: true,
      albedo: '#c8894f',
      metallic: 1,
      roughness: 0.3,
      bumpOn: true,
      bumpFractal: 'fbm',
      bumpThreshold: -0.12,
      bumpStrength: 0.04,
      reliefOn: true,
      reliefColor: '#4f9c84',
      reliefSharpness: 8,
      reliefRoughness: 0.8,
      reliefMask: 'height',
      bumpMask: 'height',
      maskHeightRange: 0.55,
      roughnessNoiseOn: true,
      roughnessFractal: 'turbulence',
      roughnessTarget: 0.6,
      roughnessContrast: 2,
    },
  },
  {
    id: 'painted-steel-chipped',
    label: 'Painted steel, chipped',
    group: 'Patina looks',
    doc: 'Red paint over steel, chipped where the fBm dips lowest — and only on the edges (the edge mask): the bare metal shows in the pits along the frame and at the joints, with crisp borders.',
    model: 'robot',
    params: {
      materialOverride: true,
      albedo: '#b3261e',
      metallic: 0,
      roughness: 0.45,
      bumpOn: true,
      bumpFractal: 'fbm',
      bumpThreshold: -0.05,
      bumpStrength: 0.06,
      reliefOn: true,
      reliefColor: '#b8bcc2',
      reliefSharpness: 80,
      reliefRoughness: 0.3,
      reliefMetallic: 1,
      reliefMask: 'edge',
      bumpMask: 'edge',
      maskEdgeWidth: 0.03,
      maskCurvature: 5, // the frame's fillets and the joints, not the whole of each limb
      frequency: 3,
    },
  },
  {
    id: 'dusty-vase',
    label: 'Dusty, grimy vase',
    group: 'Patina looks',
    doc: 'Glazed white ceramic with pale dust on every surface that faces up (the up mask, times the ambient occlusion) and dark grime gathered in the cavities.',
    model: 'vase',
    params: {
      materialOverride: true,
      albedo: '#e8e2d6',
      metallic: 0,
      roughness: 0.25,
      dirtOn: true,
      dirtFractal: 'fbm',
      dirtColor: '#a89478',
      dirtAmount: 1,
      dirtContrast: 0,
      dirtBias: 1,
      dirtMask: 'up',
      maskLevel: 0.75,
      roughnessNoiseOn: true,
      roughnessFractal: 'fbm',
      roughnessTarget: 0.9,
      roughnessAmount: 1,
      roughnessContrast: 1,
      roughnessBias: 0.8,
      roughnessMask: 'up',
      albedoNoiseOn: true,
      albedoFractal: 'turbulence',
      albedoAmount: 0.7,
      albedoContrast: 1.5,
      albedoBias: 0.1,
      albedoMask: 'cavity',
      frequency: 6,
    },
  },
  {
    id: 'robot-edge-worn',
    label: 'Robot, paint worn off its edges',
    group: 'Patina looks',
    doc: 'Blue paint rubbed through to bright steel on every convex edge (the edge mask, broken up by the fBm), the way handled metal wears.',
    model: 'robot',
    params: {
      materialOverride: true,
      albedo: '#2b5fa8',
      metallic: 0,
      roughness: 0.5,
      ...steelThroughPaintOnEdges('#c7cbd0'),
      roughnessNoiseOn: true,
      roughnessFractal: 'fbm',
      roughnessTarget: 0.25,
      roughnessAmount: 1,
      roughnessContrast: 0,
      roughnessBias: 1,
      roughnessMask: 'edge',
      maskEdgeWidth: 0.012,
      maskCurvature: 5,
      maskBreakup: 0.8,
      frequency: 8,
    },
  },
  {
    id: 'cube-paint-worn',
    label: 'Cube, paint worn off its edges',
    group: 'Patina looks',
    doc: 'A rounded cube in yellow enamel: the fillets are curved, not sharp, so here the edge mask comes from the curvature R·H, and the paint gives way to steel along them.',
    model: 'rounded-cube',
    params: {
      materialOverride: true,
      albedo: '#e0b32a',
      metallic: 0,
      roughness: 0.4,
      ...steelThroughPaintOnEdges('#bfc3c8'),
      maskBreakup: 0.9,
      frequency: 6,
    },
  },
  {
    id: 'bowl-grime',
    label: 'Bowl with grime inside',
    group: 'Patina looks',
    doc: 'A copper bowl, dark and rough where the cavity mask says dirt settles: inside and under the rim, not on the outside.',
    model: 'bowl',
    params: {
      materialOverride: true,
      albedo: '#d08a5c',
      metallic: 1,
      roughness: 0.25,
      dirtOn: true,
      dirtFractal: 'turbulence',
      dirtColor: '#3a2a1c',
      dirtAmount: 1,
      dirtContrast: 1.5,
      dirtBias: 0.3,
      dirtMask: 'cavity',
      roughnessNoiseOn: true,
      roughnessFractal: 'turbulence',
      roughnessTarget: 0.85,
      roughnessAmount: 1,
      roughnessContrast: 1,
      roughnessBias: 0.5,
      roughnessMask: 'cavity',
      frequency: 5,
    },
  },
];

export const PRESETS: readonly Preset[] = ALL_PRESETS.map(withThesisLighting);

export const PRESET_BY_ID: ReadonlyMap<string, Preset> = new Map(PRESETS.map((p) => [p.id, p]));

/** Every parameter of a preset: the defaults overlaid with its own values. */
export function presetParams(preset: Preset): Params {
  return { ...defaults(), ...preset.params };
}
