// The two lightings Patina switches between, as the parameter sets that make them: the thesis'
// own (four point lights, the constant ambient term, Reinhard, a near-black void) and the studio
// (image-based light, Khronos PBR Neutral so a white albedo reads white, a grey backdrop and a
// floor with a contact shadow). Thesis presets are laid over the first, the defaults are the
// second, and the lighting switch sets one or the other whole.

import type { Params } from './schema';

export const THESIS_LIGHTING: Readonly<Partial<Params>> = {
  environment: 'none',
  toneMapping: 'reinhard',
  background: '#0d0d0d',
  floor: false,
};

export const STUDIO_LIGHTING: Readonly<Partial<Params>> = {
  environment: 'studio',
  toneMapping: 'neutral',
  background: '#45484d',
  floor: true,
};

/** The parameters the lighting switch changes. */
export const LIGHTING_LOOK_IDS = Object.keys(STUDIO_LIGHTING) as (keyof Params)[];
