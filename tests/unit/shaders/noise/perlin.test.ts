// src/shaders/noise/perlin.glsl: glsl-noise's cnoise, verbatim but for the lattice shift, and
// cnoiseGrad, which computes its value with the same statements.
import { describe, expect, it } from 'vitest';
import { APP_PROGRAMS } from '../../helpers/app-shaders';
import { expectEveryFunctionCalled, expectNoiseChunk, expectSignatures, glslFunction, normalise, readGlslNoise } from '../../helpers/glsl-source';
import { loadShaderSources } from '../../../shader-sources';

const sources = loadShaderSources();
const PERLIN = sources['noise/perlin.glsl'];
const REF_CLASSIC = readGlslNoise('classic/3d.glsl');

describe('noise/perlin.glsl', () => {
  it('is a guarded, function-only ASCII chunk', () => {
    expectNoiseChunk('perlin', PERLIN, sources);
  });

  it('declares the documented signatures', () => {
    expectSignatures(PERLIN, ['float cnoise(vec3 P, vec3 shift)', 'vec4 cnoiseGrad(vec3 P, vec3 shift)']);
  });

  it('cnoise body equals glsl-noise classic/3d.glsl cnoise but for `floor(P) + shift` (whitespace/comments ignored)', () => {
    const ours = normalise(glslFunction(PERLIN, 'float cnoise(vec3 P, vec3 shift)'));
    const ref = normalise(glslFunction(REF_CLASSIC, 'float cnoise(vec3 P)'));
    expect(ref.length).toBeGreaterThan(1500);
    // The one change: the signature takes the shift and the first statement adds it to the integer cell.
    const patched = ref.replace('floatcnoise(vec3P)', 'floatcnoise(vec3P,vec3shift)').replace('vec3Pi0=floor(P);', 'vec3Pi0=floor(P)+shift;');
    expect(patched).not.toBe(ref);
    expect(ours).toBe(patched);
  });

  it('cnoiseGrad computes its value with the statements of cnoise', () => {
    const cBody = normalise(glslFunction(PERLIN, 'float cnoise(vec3 P, vec3 shift)'));
    const cGrad = normalise(glslFunction(PERLIN, 'vec4 cnoiseGrad(vec3 P, vec3 shift)'));
    const cPrefix = cBody.slice('floatcnoise(vec3P,vec3shift)'.length, cBody.indexOf('return2.2*n_xyz;'));
    expect(cPrefix.length).toBeGreaterThan(1500);
    expect(cGrad.startsWith(`vec4cnoiseGrad(vec3P,vec3shift)${cPrefix}`)).toBe(true);
    expect(cGrad.endsWith('return2.2*vec4(n_xyz,gradient);}')).toBe(true);
  });

  it('ships only what the app calls', () => {
    expectEveryFunctionCalled(PERLIN, APP_PROGRAMS, 'the app entry points');
  });
});
