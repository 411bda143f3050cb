// Schema entries of the nature studies (thesis chapter 1, Figures 4–8): clouds, the sun's
// surface, the marble vase and animated water. They reuse the Noise group's field (frequency,
// amplitude, persistence, lacunarity, octaves); these are what each study adds.

import type { ParamDef } from './schema';

const G = 'Nature study';

export const STUDY_PARAMS = [
  {
    id: 'study', group: G, label: 'Study', type: 'enum', default: 'none', define: 'STUDY',
    proceduralOnly: true,
    options: [
      { value: 'none', label: 'None (the model)' },
      { value: 'clouds', label: 'Clouds (Figure 4)' },
      { value: 'sun', label: 'Sun surface (Figure 5)' },
      { value: 'marble', label: 'Marble (Figure 6)' },
      { value: 'water', label: 'Water (Figures 7–8)' },
    ],
    doc: "Replaces the material with one of the thesis' nature studies made from the same noise: clouds, the boiling sun, marble veins, or a water surface displaced on a grid.",
  },
  // Clouds (Figure 4): fBm mixes sky blue and white.
  {
    id: 'skyColor', group: G, label: 'Sky colour', type: 'color', default: '#3f7fcf', uniform: 'u_skyColor',
    doc: 'The blue behind the clouds; for water, the colour of the sky it reflects.',
  },
  {
    id: 'cloudColor', group: G, label: 'Cloud colour', type: 'color', default: '#ffffff', uniform: 'u_cloudColor',
    doc: 'Colour of the clouds.',
  },
  {
    id: 'cloudCover', group: G, label: 'Cloud cover', type: 'number', default: 0.5, min: 0, max: 1, step: 0.01, uniform: 'u_cloudCover',
    doc: 'How much of the sky is cloud: it moves the fBm level above which the sky turns white.',
  },
  {
    id: 'cloudSoftness', group: G, label: 'Cloud softness', type: 'number', default: 0.35, min: 0.01, max: 1, step: 0.01, uniform: 'u_cloudSoftness',
    doc: 'Width of the blend from sky to cloud: low values give crisp cloud edges, high values haze.',
  },
  // Sun (Figure 5): turbulence mixes orange and yellow, emissive, boiling with time.
  {
    id: 'sunColorA', group: G, label: 'Sun colour (cool)', type: 'color', default: '#e04a00', uniform: 'u_sunColorA',
    doc: 'Colour of the darker, cooler cells of the sun surface.',
  },
  {
    id: 'sunColorB', group: G, label: 'Sun colour (hot)', type: 'color', default: '#ffd24a', uniform: 'u_sunColorB',
    doc: 'Colour of the bright, hot turbulence ridges.',
  },
  {
    id: 'sunIntensity', group: G, label: 'Sun brightness', type: 'number', default: 1.6, min: 0, max: 8, step: 0.05, uniform: 'u_sunIntensity',
    doc: 'Emission strength of the surface (before tone mapping).',
  },
  {
    id: 'limbDarkening', group: G, label: 'Limb darkening', type: 'number', default: 0.6, min: 0, max: 1, step: 0.01, uniform: 'u_limbDarkening',
    doc: 'Darkens the sun towards its edge, as real stars look: I = 1 − u·(1 − cos θ). 0 turns it off.',
  },
  // Marble (Figure 6): |sin(k·axis + s·fBm)| veins (axis, k and s are in the Noise group).
  {
    id: 'marbleColorA', group: G, label: 'Marble colour', type: 'color', default: '#eeebe4', uniform: 'u_marbleColorA',
    doc: 'The body colour of the stone.',
  },
  {
    id: 'marbleColorB', group: G, label: 'Vein colour', type: 'color', default: '#39404d', uniform: 'u_marbleColorB',
    doc: 'The colour of the veins.',
  },
  {
    id: 'marbleSharpness', group: G, label: 'Vein sharpness', type: 'number', default: 6, min: 0.5, max: 40, step: 0.5, uniform: 'u_marbleSharpness',
    doc: 'The veins are where |sin| is near 0; vein = (1 − |sin|)^sharpness, so higher values give thinner veins.',
  },
  // Water (Figures 7–8): a grid displaced by fBm(x, y + t·flow, t·speed).
  {
    id: 'waterResolution', group: G, label: 'Water grid', type: 'enum', default: '256',
    options: [
      { value: '64', label: '64 × 64' },
      { value: '128', label: '128 × 128' },
      { value: '256', label: '256 × 256' },
      { value: '512', label: '512 × 512' },
    ],
    doc: 'Vertices per side of the water grid; the waves are computed per vertex, so finer grids show finer octaves.',
  },
  {
    id: 'waterHeight', group: G, label: 'Wave height', type: 'number', default: 0.12, min: 0, max: 0.5, step: 0.005, uniform: 'u_waterHeight',
    waterPass: true,
    doc: 'Scales the fBm height of the waves (the grid spans about 1.4 units).',
  },
  {
    id: 'waterFlow', group: G, label: 'Flow', type: 'number', default: 0.3, min: -2, max: 2, step: 0.01, uniform: 'u_waterFlow',
    waterPass: true,
    doc: 'How fast the pattern travels along the grid: the y + t·flow term of the thesis.',
  },
  {
    id: 'waterSpeed', group: G, label: 'Churn', type: 'number', default: 0.4, min: 0, max: 2, step: 0.01, uniform: 'u_waterSpeed',
    waterPass: true,
    doc: 'How fast the waves change shape in place: time as the third noise coordinate.',
  },
  {
    id: 'waterNormals', group: G, label: 'Wave normals', type: 'enum', default: 'analytic', define: 'WATER_NORMALS',
    waterPass: true,
    proceduralOnly: true,
    options: [
      { value: 'analytic', label: 'Analytic gradient' },
      { value: 'thesis', label: 'Thesis: grid neighbours (Figure 7)' },
    ],
    doc: 'Analytic: the normal from the fBm gradient. Thesis: the cross product of the vectors to the neighbouring grid points, two more noise evaluations per vertex.',
  },
  {
    id: 'waterColor', group: G, label: 'Water colour', type: 'color', default: '#0e5a63', uniform: 'u_waterColor',
    doc: 'Albedo of the water body, seen where the surface faces you; at grazing angles Fresnel reflection of the sky takes over.',
  },
] as const satisfies readonly ParamDef[];
