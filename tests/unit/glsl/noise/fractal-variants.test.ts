// tests/glsl/noise/fractal-variants.glsl (test-only GLSL): the separate fractals the GPU parity
// test checks, as wrappers over the app's octave loops (no loop of their own), not shipped.
import { describe, expect, it } from 'vitest';
import { definedFunctions, expectNoiseChunk, expectSignatures, stripComments } from '../../helpers/glsl-source';
import { SHADER_ROOT, loadShaderSources } from '../../../shader-sources';

const sources = loadShaderSources();
const VARIANTS = sources['noise/fractal-variants.glsl'];
const F = 'float frequency, float amplitude, float persistence, float lacunarity, int octaves';
const M = 'vec3 axis, float k, float s';

describe('noise/fractal-variants.glsl (test-only)', () => {
  it('is a guarded, function-only ASCII chunk, not shipped', () => {
    expectNoiseChunk('fractal-variants', VARIANTS, sources);
    expect(loadShaderSources([SHADER_ROOT])['noise/fractal-variants.glsl']).toBeUndefined();
  });

  it('declares the documented signatures', () => {
    expectSignatures(VARIANTS, [
      `float turbulence(vec3 p, ${F})`,
      `float marble(vec3 p, ${F}, ${M})`,
      `vec4 turbulenceGrad(vec3 p, ${F})`,
      `vec4 marbleGrad(vec3 p, ${F}, ${M})`,
      `float fbmBL(vec3 p, ${F}, float footprint)`,
      `float turbulenceBL(vec3 p, ${F}, float footprint)`,
      `float marbleBL(vec3 p, ${F}, ${M}, float footprint)`,
      `vec4 fbmGradBL(vec3 p, ${F}, float footprint)`,
      `vec4 turbulenceGradBL(vec3 p, ${F}, float footprint)`,
      `vec4 marbleGradBL(vec3 p, ${F}, ${M}, float footprint)`,
    ]);
  });

  it('each function is one return over the app loops (octaveSums / octaveSumsGrad / marble*)', () => {
    const code = stripComments(VARIANTS);
    const bodies = [...code.matchAll(/\)\s*\{\s*([^{}]*)\}/g)].map((m) => m[1].trim());
    expect(bodies.length).toBe(definedFunctions(VARIANTS).length);
    for (const body of bodies) {
      expect(body).toMatch(/^return [^;]+;$/);
      expect(body).toMatch(/\b(octaveSums|octaveSumsGrad|marbleValue|marbleGradient)\(/);
    }
  });
});
