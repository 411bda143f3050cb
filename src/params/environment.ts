// Schema entries of the environment light: a procedural surrounding (no image files) that the
// GPU renders into a cube map and prefilters once, lighting the model by image-based light
// (src/render/environment/, src/shaders/lighting/ibl.glsl). `none` keeps the thesis' own
// lighting: the four point lights and the constant ambient term. The point lights add on top.
// The floor and its contact shadow are staging too (src/render/floor/).

import type { ParamDef } from './schema';

const G = 'Environment';

export const ENVIRONMENT_PARAMS = [
  {
    id: 'environment', group: G, label: 'Environment', type: 'enum', default: 'studio', define: 'ENVIRONMENT',
    options: [
      { value: 'none', label: 'None (thesis lighting)' },
      { value: 'studio', label: 'Studio' },
      { value: 'sky', label: 'Sky' },
      { value: 'sunset', label: 'Sunset' },
    ],
    doc: "What surrounds the model and lights it from every direction. None is the thesis' constant ambient term; the others replace it with image-based light: a photographer's studio of soft boxes, an outdoor sky made of the thesis' own fBm clouds (chapter 1 lighting chapter 2) with a sun, or a low evening sun. Metals need one, since they show nothing but what they reflect. The default scene and Patina's own looks use the studio; every thesis preset uses none.",
  },
  {
    id: 'environmentIntensity', group: G, label: 'Intensity', type: 'number', default: 1, min: 0, max: 4, step: 0.05,
    uniform: 'u_environmentIntensity',
    doc: 'Multiplies the light coming from the environment (diffuse and reflected alike), like turning the whole surrounding brighter.',
  },
  {
    id: 'environmentRotation', group: G, label: 'Rotation (°)', type: 'number', default: 0, min: -180, max: 180, step: 1,
    doc: 'Turns the environment about the vertical axis, moving the soft boxes or the sun around the model without rebuilding anything.',
  },
  {
    id: 'backgroundMode', group: G, label: 'Background', type: 'enum', default: 'color',
    options: [
      { value: 'color', label: 'Colour' },
      { value: 'environment', label: 'Environment (blurred)' },
    ],
    doc: 'What is drawn behind the model: the plain background colour, or the environment itself, blurred so it does not compete with the model.',
  },
  {
    id: 'floor', group: G, label: 'Floor', type: 'boolean', default: true,
    doc: 'A ground plane under the model that catches a soft contact shadow, so the object stands on something instead of floating in a void. The shadow is baked once per model from a depth pass looking up from the floor (as model-viewer does), then blurred; it costs nothing per frame beyond one quad. The studio look has it on; the thesis presets have it off.',
  },
  {
    id: 'floorShadow', group: G, label: 'Floor shadow', type: 'number', default: 0.7, min: 0, max: 1, step: 0.05,
    uniform: 'u_floorShadow',
    doc: 'How dark the contact shadow is right under the model (0 none, 1 black). It fades with the height of the part above the floor.',
  },
] as const satisfies readonly ParamDef[];

