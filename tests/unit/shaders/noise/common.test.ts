// src/shaders/noise/common.glsl: the reference's hashing and fade helpers, verbatim, plus
// fadeDerivative, whose formula the CPU mirror (src/math/noise.ts) shares.
import { describe, expect, it } from 'vitest';
import { fade, fadeDerivative } from '../../../../src/math/noise';
import { APP_PROGRAMS } from '../../helpers/app-shaders';
import { expectEveryFunctionCalled, expectNoiseChunk, expectSignatures, glslFunction, normalise, readGlslNoise, stripComments } from '../../helpers/glsl-source';
import { loadShaderSources } from '../../../shader-sources';

const sources = loadShaderSources();
const COMMON = sources['noise/common.glsl'];
const REF_CLASSIC = readGlslNoise('classic/3d.glsl');
const REF_SIMPLEX = readGlslNoise('simplex/3d.glsl');

describe('noise/common.glsl', () => {
  it('is a guarded, function-only ASCII chunk', () => {
    expectNoiseChunk('common', COMMON, sources);
  });

  it('helpers equal the reference helpers (whitespace/comments ignored)', () => {
    for (const sig of [
      'vec3 mod289(vec3 x)',
      'vec4 mod289(vec4 x)',
      'vec4 permute(vec4 x)',
      'vec4 taylorInvSqrt(vec4 r)',
      'vec3 fade(vec3 t)',
    ]) {
      expect(normalise(glslFunction(COMMON, sig)), sig).toBe(normalise(glslFunction(REF_CLASSIC, sig)));
    }
    // simplex/3d.glsl's copies are the same functions
    for (const sig of ['vec4 permute(vec4 x)', 'vec4 taylorInvSqrt(vec4 r)', 'vec3 mod289(vec3 x)']) {
      expect(normalise(glslFunction(REF_SIMPLEX, sig)), sig).toBe(normalise(glslFunction(REF_CLASSIC, sig)));
    }
  });

  it('fadeDerivative is declared and has the mirror formula 30 t² (t (t − 2) + 1)', () => {
    expectSignatures(COMMON, ['vec3 fadeDerivative(vec3 t)']);
    expect(stripComments(COMMON)).toContain('return 30.0 * t * t * (t * (t - 2.0) + 1.0);');
    for (const t of [0, 0.25, 0.5, 0.9]) expect(fadeDerivative(t)).toBeCloseTo(30 * t * t * (t - 1) ** 2, 14);
    expect(fade(0.5)).toBe(0.5);
  });

  it('ships only what the app calls', () => {
    expectEveryFunctionCalled(COMMON, APP_PROGRAMS, 'the app entry points');
  });
});
