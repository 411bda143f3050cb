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
    expectSignatures(PERLIN, ['float cnoise(vec3 P, vec3 shift)', 'vec4 latticeNoiseGrad(vec3 Pi0, vec3 Pi1, vec3 Pf0)', 'vec4 cnoiseGrad(vec3 P, vec3 shift)', 'vec4 pnoiseGrad(vec3 P, vec3 rep)']);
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

  it('cnoiseGrad and pnoiseGrad compute their value with the statements of cnoise and pnoise', () => {
    const cBody = normalise(glslFunction(PERLIN, 'float cnoise(vec3 P, vec3 shift)'));
    const lattice = normalise(glslFunction(PERLIN, 'vec4 latticeNoiseGrad(vec3 Pi0, vec3 Pi1, vec3 Pf0)'));
    // cnoise without its cell setup (Pi0, Pi1 and Pf0 are the shared function's parameters).
    const setup = 'vec3Pi0=floor(P)+shift;vec3Pi1=Pi0+vec3(1.0);';
    const cStatements = cBody.slice('floatcnoise(vec3P,vec3shift){'.length, cBody.indexOf('return2.2*n_xyz;')).replace(setup, '').replace('vec3Pf0=fract(P);', '');
    expect(cStatements.length).toBeGreaterThan(1500);
    expect(lattice.startsWith(`vec4latticeNoiseGrad(vec3Pi0,vec3Pi1,vec3Pf0){${cStatements}`)).toBe(true);
    expect(lattice.endsWith('return2.2*vec4(n_xyz,gradient);}')).toBe(true);
    expect(normalise(glslFunction(PERLIN, 'vec4 cnoiseGrad(vec3 P, vec3 shift)'))).toBe(
      'vec4cnoiseGrad(vec3P,vec3shift){vec3Pi0=floor(P)+shift;returnlatticeNoiseGrad(Pi0,Pi0+vec3(1.0),fract(P));}');
    // pnoise's cell setup, as in glsl-noise periodic/3d.glsl.
    const pRef = normalise(glslFunction(readGlslNoise('periodic/3d.glsl'), 'float pnoise(vec3 P, vec3 rep)'));
    expect(pRef).toContain('vec3Pi0=mod(floor(P),rep);vec3Pi1=mod(Pi0+vec3(1.0),rep);');
    expect(normalise(glslFunction(PERLIN, 'vec4 pnoiseGrad(vec3 P, vec3 rep)'))).toBe(
      'vec4pnoiseGrad(vec3P,vec3rep){vec3Pi0=mod(floor(P),rep);returnlatticeNoiseGrad(Pi0,mod(Pi0+vec3(1.0),rep),fract(P));}');
  });

  it('ships only what the app calls', () => {
    expectEveryFunctionCalled(PERLIN, APP_PROGRAMS, 'the app entry points');
  });
});
