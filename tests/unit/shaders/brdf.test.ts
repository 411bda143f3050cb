// src/shaders/brdf/*.glsl: the chunk conventions and the functions the renderer calls. What they
// compute is checked on the GPU against src/math/brdf.ts (tests/e2e/brdf-parity.spec.ts).
import { describe, expect, it } from 'vitest';
import { expectChunk, readChunk } from '../helpers/glsl-chunks';

const CHUNKS: Record<string, string[]> = {
  'brdf/fresnel.glsl': ['vec3 F_Schlick(float, vec3)', 'vec3 F0_metallic(vec3, float)'],
  'brdf/distribution.glsl': ['float D_GGX(float, float)'],
  'brdf/geometry.glsl': ['float G_SchlickGGX(float, float)', 'float G_Smith(float, float, float)'],
  'brdf/cook-torrance.glsl': ['vec3 cookTorrance(vec3, vec3, vec3, vec3, float, float)'],
  'brdf/blinn-phong.glsl': ['vec3 blinnPhong(vec3, vec3, vec3, vec3, float, float)', 'float shininessFromRoughness(float)'],
};

describe('GLSL chunks: brdf/', () => {
  it.each(Object.entries(CHUNKS))('%s: header comment, include guard, expected functions', (rel, functions) => {
    expectChunk(rel, functions);
  });

  it('cook-torrance.glsl includes its building blocks', () => {
    const src = readChunk('brdf/cook-torrance.glsl');
    for (const inc of ['common/constants.glsl', 'brdf/fresnel.glsl', 'brdf/distribution.glsl', 'brdf/geometry.glsl']) {
      expect(src).toContain(`#include "${inc}"`);
    }
  });
});
