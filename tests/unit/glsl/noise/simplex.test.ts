// tests/glsl/noise/simplex.glsl (test-only GLSL): glsl-noise's snoise verbatim, and snoiseGrad,
// which computes its value with the same statements.
import { describe, expect, it } from 'vitest';
import { expectNoiseChunk, expectSignatures, glslFunction, normalise, readGlslNoise } from '../../helpers/glsl-source';
import { SHADER_ROOT, loadShaderSources } from '../../../shader-sources';

const sources = loadShaderSources();
const SIMPLEX = sources['noise/simplex.glsl'];
const REF_SIMPLEX = readGlslNoise('simplex/3d.glsl');

describe('noise/simplex.glsl (test-only)', () => {
  it('is a guarded, function-only ASCII chunk, not shipped', () => {
    expectNoiseChunk('simplex', SIMPLEX, sources);
    expect(loadShaderSources([SHADER_ROOT])['noise/simplex.glsl']).toBeUndefined();
  });

  it('declares the documented signatures', () => {
    expectSignatures(SIMPLEX, ['float snoise(vec3 v)', 'vec4 snoiseGrad(vec3 v)']);
  });

  it('snoise body equals glsl-noise simplex/3d.glsl snoise (whitespace/comments ignored)', () => {
    const ours = normalise(glslFunction(SIMPLEX, 'float snoise(vec3 v)'));
    const ref = normalise(glslFunction(REF_SIMPLEX, 'float snoise(vec3 v)'));
    expect(ref.length).toBeGreaterThan(1000);
    expect(ours).toBe(ref);
  });

  it('snoiseGrad computes its value with the statements of snoise', () => {
    const sBody = normalise(glslFunction(SIMPLEX, 'float snoise(vec3 v)'));
    const sGrad = normalise(glslFunction(SIMPLEX, 'vec4 snoiseGrad(vec3 v)'));
    const sPrefix = sBody.slice('floatsnoise(vec3v)'.length, sBody.indexOf('vec4m=max('));
    expect(sGrad.startsWith(`vec4snoiseGrad(vec3v)${sPrefix}`)).toBe(true);
    expect(sGrad).toContain('vec4m0=max(0.6-vec4(dot(x0,x0),dot(x1,x1),dot(x2,x2),dot(x3,x3)),0.0);');
    expect(sGrad.endsWith('return42.0*vec4(dot(m4,pdotx),gradient);}')).toBe(true);
  });
});
