// src/shaders/noise/fractal.glsl: the two octave loops (value only, with gradient) that every
// fractal of Patina is built on, their band-limit constants (shared with src/math/noise.ts),
// and nothing the app does not call.
import { describe, expect, it } from 'vitest';
import { BAND_LIMIT_END, BAND_LIMIT_START, MAX_OCTAVES } from '../../../../src/math/noise';
import { APP_PROGRAMS } from '../../helpers/app-shaders';
import { expectEveryFunctionCalled, expectNoiseChunk, expectSignatures, stripComments } from '../../helpers/glsl-source';
import { loadShaderSources } from '../../../shader-sources';

const sources = loadShaderSources();
const FRACTAL = sources['noise/fractal.glsl'];
const F = 'float frequency, float amplitude, float persistence, float lacunarity, int octaves';

describe('noise/fractal.glsl', () => {
  it('is a guarded, function-only ASCII chunk', () => {
    expectNoiseChunk('fractal', FRACTAL, sources);
  });

  it('declares the documented signatures', () => {
    expectSignatures(FRACTAL, [
      'float octaveWeight(float frequency, float footprint)',
      `vec2 octaveSums(vec3 p, ${F}, float footprint, NoiseLattice lattice)`,
      `OctaveSums octaveSumsGrad(vec3 p, ${F}, float footprint, NoiseLattice lattice)`,
      `float fbm(vec3 p, ${F})`,
      `vec4 fbmGrad(vec3 p, ${F})`,
      'float marbleValue(float fbmValue, vec3 p, vec3 axis, float k, float s)',
      'vec4 marbleGradient(vec4 fbmGradient, vec3 p, vec3 axis, float k, float s)',
    ]);
  });

  it('shares its constants with the TS mirror', () => {
    const code = stripComments(FRACTAL);
    expect(code).toContain(`#define NOISE_MAX_OCTAVES ${MAX_OCTAVES}`);
    expect(code).toContain(`return 1.0 - smoothstep(${BAND_LIMIT_START}, ${BAND_LIMIT_END}, frequency * footprint);`);
  });

  it('holds the only octave loops of the noise GLSL: one value-only, one with gradients, branch-free', () => {
    const loop = /for \(int i = 0; i < octaves; \+\+i\) \{/g;
    expect(stripComments(FRACTAL).match(loop)?.length).toBe(2);
    // No branch inside them (SwiftShader runs both sides; the masking costs more than it saves).
    for (const name of ['octaveSums', 'octaveSumsGrad']) expect(stripComments(glslBody(name)), name).not.toMatch(/\bif\b|\bbreak\b|\?/);
    expect(stripComments(glslBody('octaveSums'))).toContain('cnoise(f * p + lattice.phase, lattice.shift)');
    expect(stripComments(glslBody('octaveSumsGrad'))).toContain('cnoiseGrad(f * p + lattice.phase, lattice.shift)');
    // No other noise chunk, shipped or test-only, has a loop of its own.
    for (const [file, text] of Object.entries(sources)) {
      if (file.startsWith('noise/') && file !== 'noise/fractal.glsl') expect(stripComments(text), file).not.toMatch(/\bfor\s*\(/);
    }
  });

  it('ships only what the app calls (the test-only fractals live in tests/glsl)', () => {
    expectEveryFunctionCalled(FRACTAL, APP_PROGRAMS, 'the app entry points');
  });
});

function glslBody(name: string): string {
  const start = FRACTAL.indexOf(` ${name}(vec3 p`);
  return FRACTAL.slice(start, FRACTAL.indexOf('\n}\n', start));
}

describe('noise/tiled.glsl and the tiled octave sums', () => {
  const TILED = sources['noise/tiled.glsl'];
  it('is a guarded, function-only ASCII chunk', () => {
    expectNoiseChunk('tiled', TILED, sources);
  });

  it('writes the tiled octaves out one by one for all eight octaves, each with a constant octave index', () => {
    const body = stripComments(FRACTAL.slice(FRACTAL.indexOf('OctaveSums tiledOctaveSums('), FRACTAL.indexOf('return unpackOctaveSums(s);')));
    expect(body).not.toMatch(/\bfor\s*\(/);
    for (let i = 0; i < 8; i++) {
      expect(body, `octave ${i}`).toContain(`addTiledOctave(s, volume, tileP, tileOffsets[${i}], ${i}, f, a,`);
      if (i > 0) expect(body).toContain(`#if NOISE_OCTAVES > ${i}`);
    }
  });

  it('maps a gradient back through the inverse of each octave axis permutation', () => {
    // permute: xyz, yzx, zxy; the inverse must undo it: (q.yzx).zxy = q and (q.zxy).yzx = q.
    const code = stripComments(TILED);
    expect(code).toMatch(/axes == 1 \? q\.yzx : q\.zxy/);
    expect(code).toMatch(/axes == 1 \? g\.zxy : g\.yzx/);
  });
});
