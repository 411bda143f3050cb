// Schema entries of the procedural imperfections (thesis chapters 1 and 3). One noise field —
// the octave parameters of the Noise group — feeds every layer, so the dirt, the worn roughness
// and the relief colour land exactly where the bump is (the thesis' complaint 4), and one octave
// loop serves them all. Each layer picks which fractal of that field it uses.

import type { ParamDef } from './schema';

const FRACTALS = [
  { value: 'turbulence', label: 'Turbulence  Σ a·|noise|' },
  { value: 'fbm', label: 'fBm  Σ a·noise' },
  { value: 'marble', label: 'Marble  |sin(k·axis + s·fBm)|' },
] as const;

const NOISE = [
  {
    id: 'noiseSpace', group: 'Noise', label: 'Noise space', type: 'enum', default: 'object', define: 'NOISE_SPACE',
    proceduralOnly: true,
    options: [
      { value: 'object', label: 'Object (normalised)' },
      { value: 'world', label: 'World' },
      { value: 'uv', label: 'Texture UV' },
    ],
    doc: 'Where the noise is evaluated. Object space is the model scaled to a unit sphere, so the same parameters give the same look on any model whatever its units or density (the thesis\' complaint 3).',
  },
  {
    id: 'noiseScale', group: 'Noise', label: 'Scale', type: 'number', default: 1, min: 0.05, max: 20, step: 0.05, uniform: 'u_noiseScale',
    doc: 'Multiplies the position before the noise: larger values make smaller, denser features.',
  },
  {
    id: 'noiseOffset', group: 'Noise', label: 'Offset', type: 'vec3', default: [0, 0, 0], min: -100, max: 100, step: 0.1, uniform: 'u_noiseOffset',
    doc: 'Slides the noise pattern over the surface without changing its character.',
  },
  {
    id: 'noiseSeed', group: 'Noise', label: 'Seed', type: 'number', default: 0, min: 0, max: 999, step: 1, integer: true, uniform: 'u_noiseSeed',
    doc: 'Picks another, unrelated pattern with the same statistics. Noise is deterministic: the same seed always gives the same surface.',
  },
  {
    id: 'frequency', group: 'Noise', label: 'Frequency', type: 'number', default: 4, min: 0.1, max: 64, step: 0.1, uniform: 'u_frequency',
    waterPass: true,
    doc: 'Multiplies the coordinates passed to the first octave: higher frequency, smaller features. The thesis uses 4.',
  },
  {
    id: 'amplitude', group: 'Noise', label: 'Amplitude', type: 'number', default: 0.5, min: 0, max: 2, step: 0.01, uniform: 'u_amplitude',
    waterPass: true,
    doc: "Multiplies the first octave's result: how strong the noise is overall. The thesis uses 0.5.",
  },
  {
    id: 'persistence', group: 'Noise', label: 'Persistence', type: 'number', default: 0.5, min: 0, max: 1, step: 0.01, uniform: 'u_persistence',
    waterPass: true,
    doc: 'Multiplies the amplitude after each octave (usually below 1): low values keep only the coarse shapes, high values keep the fine grain strong.',
  },
  {
    id: 'lacunarity', group: 'Noise', label: 'Lacunarity', type: 'number', default: 2, min: 1, max: 4, step: 0.01, uniform: 'u_lacunarity',
    waterPass: true,
    doc: 'Multiplies the frequency after each octave: 2 doubles the detail per octave.',
  },
  {
    id: 'octaves', group: 'Noise', label: 'Octaves', type: 'number', default: 4, min: 1, max: 8, step: 1, integer: true, define: 'NOISE_OCTAVES',
    waterPass: true,
    proceduralOnly: true,
    doc: 'How many noise layers of rising frequency are summed. Each one adds finer detail and costs one more noise evaluation per pixel. It is compiled into the shader (a constant loop the GPU can unroll).',
  },
  {
    id: 'bandLimit', group: 'Noise', label: 'Band-limit octaves', type: 'boolean', default: true, define: 'BAND_LIMIT',
    proceduralOnly: true,
    doc: 'Fades out octaves finer than a pixel, so a distant or dense mesh does not fill with speckle. Turn off to see the aliasing it prevents.',
  },
  {
    id: 'noiseQuality', group: 'Noise', label: 'Noise quality', type: 'enum', default: 'exact', define: 'NOISE_QUALITY',
    proceduralOnly: true,
    options: [
      { value: 'exact', label: 'Exact (computed)' },
      { value: 'fast', label: 'Fast (tiled volume)' },
      { value: 'tiled-exact', label: 'Fast pattern, computed (reference)' },
    ],
    doc: 'Exact computes Perlin noise per pixel, the thesis\' pattern bit for bit. Fast reads each octave from a small tiled volume of precomputed noise and its gradient (one texture lookup per octave): a different pattern with the same look and statistics; the noise costs about half as much here (the whole frame about three quarters) and far less on a real GPU. Its finest octave repeats every eighth of the model\'s size, which could show on large flat faces seen close up. "Fast pattern, computed" evaluates the fast pattern exactly instead of reading it, to show what the lookup table costs in accuracy (nothing visible).',
  },
  {
    id: 'marbleAxis', group: 'Noise', label: 'Marble axis', type: 'enum', default: 'x', define: 'MARBLE_AXIS',
    proceduralOnly: true,
    options: [
      { value: 'x', label: 'X (vertical veins)' },
      { value: 'y', label: 'Y (horizontal veins)' },
      { value: 'z', label: 'Z' },
    ],
    doc: 'The axis the marble stripes run across; the thesis uses x, which gives vertical veins.',
  },
  {
    id: 'marbleFrequency', group: 'Noise', label: 'Marble frequency k', type: 'number', default: 1, min: 0, max: 40, step: 0.1, uniform: 'u_marbleFrequency',
    doc: 'k in |sin(k·axis + s·fBm)|: how many stripes per unit.',
  },
  {
    id: 'marbleDistortion', group: 'Noise', label: 'Marble distortion s', type: 'number', default: 1, min: 0, max: 20, step: 0.1, uniform: 'u_marbleDistortion',
    doc: 's in |sin(k·axis + s·fBm)|: how much the fBm bends the stripes into veins.',
  },
  {
    id: 'noiseFlow', group: 'Noise', label: 'Flow (units/s)', type: 'vec3', default: [0, 0, 0], min: -5, max: 5, step: 0.01, uniform: 'u_noiseFlow',
    doc: 'Moves the noise through space over time, so any layer can animate. Zero keeps the surface still.',
  },
] as const satisfies readonly ParamDef[];

type Fractal = (typeof FRACTALS)[number]['value'];

/** Which fractal of the noise field drives a layer; the five share one option list and one set of named defines. */
function fractalParam<Id extends string>(id: Id, group: string, label: string, define: string, fractal: Fractal, doc: string) {
  return {
    id, group, label, type: 'enum', default: fractal, define, defineConstants: 'FRACTAL', proceduralOnly: true, options: FRACTALS, doc,
  } as const satisfies ParamDef;
}

/** amount, contrast, bias of a layer: weight = amount · clamp(contrast · f + bias, 0, 1). */
function weightParams<P extends string>(prefix: P, group: string, fractal: Fractal, amount: number, contrast: number, bias: number) {
  return [
    fractalParam(`${prefix}Fractal`, group, 'Fractal', `${prefix.toUpperCase()}_FRACTAL`, fractal,
      'Which fractal of the noise field drives this layer. Turbulence gives light, patchy dirt; fBm gives heavier, blotchy dirt (thesis Figures 13–14).'),
    {
      id: `${prefix}Amount`, group, label: 'Amount', type: 'number', default: amount, min: 0, max: 1, step: 0.01, uniform: `u_${prefix}Amount`,
      doc: 'How much of the layer is applied at most: 0 is none, 1 is all of it where the noise is strongest.',
    },
    {
      id: `${prefix}Contrast`, group, label: 'Contrast', type: 'number', default: contrast, min: 0, max: 8, step: 0.05, uniform: `u_${prefix}Contrast`,
      doc: 'Multiplies the noise value before it is clamped to 0–1: higher contrast gives harder-edged patches.',
    },
    {
      id: `${prefix}Bias`, group, label: 'Bias', type: 'number', default: bias, min: -1, max: 1, step: 0.01, uniform: `u_${prefix}Bias`,
      doc: 'Added to the noise value before clamping: raise it to spread the layer over more of the surface, lower it to keep only the strongest spots.',
    },
  ] as const satisfies readonly ParamDef[];
}

const DIRT = [
  {
    id: 'dirtOn', group: 'Dirt', label: 'Dirt colour', type: 'boolean', default: false, define: 'DIRT_LAYER',
    layer: true,
    doc: "The thesis' dirt: colour = mix(object colour, dirt colour, a), with a taken from the noise (Figures 13–14).",
  },
  {
    id: 'dirtColor', group: 'Dirt', label: 'Dirt colour', type: 'color', default: '#9c7a55', uniform: 'u_dirtColor',
    doc: 'The colour of the dirt; the thesis uses a light brown over a white object.',
  },
  ...weightParams('dirt', 'Dirt', 'turbulence', 1, 1, 0),
] as const satisfies readonly ParamDef[];

const ROUGHNESS = [
  {
    id: 'roughnessNoiseOn', group: 'Worn roughness', label: 'Noise into roughness', type: 'boolean', default: false, define: 'ROUGHNESS_LAYER',
    layer: true,
    doc: 'Noise in place of a roughness map: some parts become smoother than others and the object looks worn (Figure 15a).',
  },
  {
    id: 'roughnessTarget', group: 'Worn roughness', label: 'Worn roughness', type: 'number', default: 0.8, min: 0.02, max: 1, step: 0.01, uniform: 'u_roughnessTarget',
    doc: 'The roughness the surface reaches where the noise is strongest.',
  },
  ...weightParams('roughness', 'Worn roughness', 'fbm', 1, 0.5, 0.5),
] as const satisfies readonly ParamDef[];

const ALBEDO = [
  {
    id: 'albedoNoiseOn', group: 'Albedo noise', label: 'Noise into albedo', type: 'boolean', default: false, define: 'ALBEDO_LAYER',
    layer: true,
    doc: 'Noise in place of an albedo map: the base colour is darkened by the noise, a dirty look. Less convincing on metals, whose albedo tints reflections rather than diffuse light (Figure 15b).',
  },
  ...weightParams('albedo', 'Albedo noise', 'fbm', 1, 0.5, 0.5),
] as const satisfies readonly ParamDef[];

const METALLIC = [
  {
    id: 'metallicNoiseOn', group: 'Metallic noise', label: 'Noise into metallic', type: 'boolean', default: false, define: 'METALLIC_LAYER',
    layer: true,
    doc: 'Noise in place of a metallic map: patches of the metal turn dielectric, like oxide or grime on bare metal.',
  },
  {
    id: 'metallicTarget', group: 'Metallic noise', label: 'Metallic where noisy', type: 'number', default: 0, min: 0, max: 1, step: 0.01, uniform: 'u_metallicTarget',
    doc: 'The metallic value the surface reaches where the noise is strongest.',
  },
  ...weightParams('metallic', 'Metallic noise', 'fbm', 1, 1, 0),
] as const satisfies readonly ParamDef[];

const BUMP = [
  {
    id: 'bumpOn', group: 'Bump', label: 'Procedural bump', type: 'boolean', default: false, define: 'BUMP_LAYER',
    layer: true,
    doc: 'Perturbs the shading normal with a height h(p) = min(threshold, f(p)): scratches, corrosion or cracks with no geometry change (thesis 3.2).',
  },
  fractalParam('bumpFractal', 'Bump', 'Height function f', 'BUMP_FRACTAL', 'fbm',
    'Turbulence gives scratches, fBm corrosion, marble cracks (Figures 17, 18, 19).'),
  {
    id: 'bumpThresholdOn', group: 'Bump', label: 'Clamp with threshold', type: 'boolean', default: true, define: 'BUMP_THRESHOLD',
    proceduralOnly: true,
    doc: 'h = min(threshold, f). Unclamped, every point is perturbed and the surface looks "polluted" (Figures 17a, 18a, 19a).',
  },
  {
    id: 'bumpThreshold', group: 'Bump', label: 'Threshold', type: 'number', default: 0.1, min: -1, max: 1, step: 0.005, uniform: 'u_bumpThreshold',
    doc: 'Heights above it are flattened; only the valleys below it stay bumped. Lower values give finer, sparser imperfections (0.1 and 0.05 look best in the thesis).',
  },
  {
    id: 'bumpStrength', group: 'Bump', label: 'Strength', type: 'number', default: 0.05, min: 0, max: 1, step: 0.005, uniform: 'u_bumpStrength',
    doc: 'How steep the bumps look: scales the height gradient that tilts the normal.',
  },
  {
    id: 'bumpInvert', group: 'Bump', label: 'Invert', type: 'boolean', default: false, define: 'BUMP_INVERT',
    proceduralOnly: true,
    doc: 'Turns pits into ridges.',
  },
  {
    id: 'bumpMethod', group: 'Bump', label: 'Method', type: 'enum', default: 'analytic', define: 'BUMP_METHOD',
    proceduralOnly: true,
    options: [
      { value: 'analytic', label: 'Analytic gradient' },
      { value: 'thesis', label: "Thesis (screen-space neighbours)" },
    ],
    doc: "Analytic: the normal tilts by the height's exact gradient, one noise evaluation per octave. Thesis: the height is sampled at four screen-space neighbours and the normal is their cross product — the original method, 4× the work and blocky up close.",
  },
] as const satisfies readonly ParamDef[];

const RELIEF = [
  {
    id: 'reliefOn', group: 'Relief colour', label: 'Colour in the relief', type: 'boolean', default: false, define: 'RELIEF_LAYER',
    layer: true,
    doc: 'Paints rust, paint or grime into the bumped valleys, driven by the same height as the bump, so colour lands exactly where the relief is (Figure 21).',
  },
  {
    id: 'reliefColor', group: 'Relief colour', label: 'Colour', type: 'color', default: '#7a3814', uniform: 'u_reliefColor',
    doc: 'Colour of the material in the valleys (rust by default).',
  },
  {
    id: 'reliefAmount', group: 'Relief colour', label: 'Amount', type: 'number', default: 1, min: 0, max: 1, step: 0.01, uniform: 'u_reliefAmount',
    doc: 'Opacity of the relief colour.',
  },
  {
    id: 'reliefSharpness', group: 'Relief colour', label: 'Sharpness', type: 'number', default: 20, min: 0.5, max: 200, step: 0.5, uniform: 'u_reliefSharpness',
    doc: 'How fast the colour reaches full strength below the threshold: low values give soft stains, high values crisp edges.',
  },
  {
    id: 'reliefRoughness', group: 'Relief colour', label: 'Roughness', type: 'number', default: 0.9, min: 0.02, max: 1, step: 0.01, uniform: 'u_reliefRoughness',
    doc: 'Roughness of the material in the valleys (rust is rough).',
  },
  {
    id: 'reliefMetallic', group: 'Relief colour', label: 'Metallic', type: 'number', default: 0, min: 0, max: 1, step: 0.01, uniform: 'u_reliefMetallic',
    doc: 'Metallic value in the valleys (rust and paint are dielectrics: 0).',
  },
] as const satisfies readonly ParamDef[];

const TEACHING = [
  {
    id: 'debugView', group: 'Pipeline stage', label: 'Show', type: 'enum', default: 'final', define: 'DEBUG_VIEW',
    proceduralOnly: true,
    options: [
      { value: 'final', label: 'Final image' },
      { value: 'fbm', label: 'Noise field: fBm' },
      { value: 'turbulence', label: 'Noise field: turbulence' },
      { value: 'marble', label: 'Noise field: marble' },
      { value: 'height', label: 'Bump height h(p)' },
      { value: 'normal', label: 'Shading normal' },
      { value: 'albedo', label: 'Albedo after layers' },
      { value: 'roughness', label: 'Roughness after layers' },
      { value: 'metallic', label: 'Metallic after layers' },
      { value: 'relief', label: 'Relief colour mask' },
      { value: 'ao', label: 'Ambient occlusion (per vertex)' },
      { value: 'curvature', label: 'Curvature R·H (grey 0.5 = flat)' },
      { value: 'mask-edge', label: 'Mask: edges' },
      { value: 'mask-cavity', label: 'Mask: cavities' },
      { value: 'mask-up', label: 'Mask: facing up' },
      { value: 'mask-height', label: 'Mask: height' },
      { value: 'mask-dirt', label: 'Final mask: dirt' },
      { value: 'mask-roughness', label: 'Final mask: worn roughness' },
      { value: 'mask-albedo', label: 'Final mask: albedo noise' },
      { value: 'mask-metallic', label: 'Final mask: metallic noise' },
      { value: 'mask-bump', label: 'Final mask: bump' },
      { value: 'mask-relief', label: 'Final mask: relief colour' },
      { value: 'brdf-d', label: 'BRDF: D, microfacet distribution' },
      { value: 'brdf-g', label: 'BRDF: G, shadowing-masking' },
      { value: 'brdf-f', label: 'BRDF: F, Fresnel' },
      { value: 'brdf-kd', label: 'BRDF: k_d, diffuse share' },
      { value: 'diffuse', label: 'Light: diffuse (all lights)' },
      { value: 'specular', label: 'Light: specular (all lights)' },
      { value: 'light-contribution', label: "Light: one light's contribution" },
      { value: 'octaves', label: 'Octaves kept by band-limiting' },
      { value: 'height-contour', label: 'Height with the threshold contour' },
    ],
    doc: 'Shows one stage of the pipeline instead of the lit image: the raw noise, the bump height, the perturbed normal, a material channel after the layers, the per-vertex ambient occlusion (1 white: open, 0 black: enclosed within half the model radius; computed on the GPU and refined over a few frames), the curvature R·H (0.5 grey flat, brighter convex, darker concave), each placement mask as computed (0 black … 1 white, no tone mapping), or the final mask of one layer after break-up; the Cook-Torrance terms of one light (D over its peak, G, F, k_d, 0 black … 1 white), the diffuse or specular light of all lights or one light\'s whole contribution (tone-mapped like the final image), the octaves band-limiting keeps (their summed weights over the octave count), or the height with its threshold contour in red.',
  },
  {
    id: 'debugLight', group: 'Pipeline stage', label: 'Light shown', type: 'number', default: 1, min: 1, max: 4, step: 1, integer: true, uniform: 'u_debugLight',
    doc: 'Which light the BRDF views (D, G, F, k_d) and the one-light contribution view show.',
  },
] as const satisfies readonly ParamDef[];

export const PROCEDURAL_PARAMS = [
  ...NOISE, ...DIRT, ...ROUGHNESS, ...ALBEDO, ...METALLIC, ...BUMP, ...RELIEF, ...TEACHING,
] as const satisfies readonly ParamDef[];
