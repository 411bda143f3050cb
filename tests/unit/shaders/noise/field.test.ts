// src/shaders/noise/field.glsl: the app's noise field (all layers read it) and its seed, whose
// lattice shift must be the CPU mirror's seedShift.
import { describe, expect, it } from 'vitest';
import { seedLattice } from '../../../../src/math/noise';
import { APP_PROGRAMS } from '../../helpers/app-shaders';
import { expectEveryFunctionCalled, expectNoiseChunk, expectSignatures, glslFunction, stripComments } from '../../helpers/glsl-source';
import { loadShaderSources } from '../../../shader-sources';

const sources = loadShaderSources();
const FIELD = sources['noise/field.glsl'];

describe('noise/field.glsl', () => {
  it('is a guarded, function-only ASCII chunk', () => {
    expectNoiseChunk('field', FIELD, sources);
  });

  it('declares the documented signatures; NoiseParams carries the seed', () => {
    expectSignatures(FIELD, [
      'NoiseLattice noiseSeedLattice(int seed)',
      'NoiseField noiseField(vec3 p, NoiseParams np, float footprint)',
      'NoiseField noiseFieldValue(vec3 p, NoiseParams np, float footprint)',
      'vec4 fieldFractal(NoiseField f, int kind)',
    ]);
    expect(glslFunction(FIELD, 'struct NoiseParams')).toMatch(/\n\s*int seed;\n/);
  });

  it('noiseSeedLattice computes the mirror seedLattice (its constants, evaluated for seeds 0..100000)', () => {
    const body = stripComments(glslFunction(FIELD, 'NoiseLattice noiseSeedLattice(int seed)'));
    const int = (re: RegExp): number[] => {
      const m = re.exec(body);
      expect(m, `${re} in ${body}`).not.toBeNull();
      return m!.slice(1).map(Number);
    };
    expect(body).toContain('int s = max(seed, 0);');
    expect(body).toContain('return NoiseLattice(shift, s == 0 ? vec3(0.0) : phase);');
    const [a0, a1, a2, b0, b1, b2, n, mod] = int(
      /vec3 shift = vec3\(\(ivec3\((\d+), (\d+), (\d+)\) \* s \+ ivec3\((\d+), (\d+), (\d+)\) \* \(s \/ (\d+)\)\) % (\d+)\);/,
    );
    const [base, c0, c1, c2, pmod, denom] = int(
      /vec3 phase = vec3\(ivec3\((\d+)\) \+ \(ivec3\((\d+), (\d+), (\d+)\) \* s\) % (\d+)\) \/ (\d+)\.0;/,
    );
    for (let s = 0; s <= 100_000; s += s < 2000 ? 1 : 97) {
      const q = Math.trunc(s / n);
      const shift = [a0 * s + b0 * q, a1 * s + b1 * q, a2 * s + b2 * q].map((v) => v % mod);
      const phase = s === 0 ? [0, 0, 0] : [c0, c1, c2].map((c) => (base + ((c * s) % pmod)) / denom);
      expect({ shift, phase }, `seed ${s}`).toEqual({ shift: [...seedLattice(s).shift], phase: [...seedLattice(s).phase] });
    }
  });

  it('ships only what the app calls', () => {
    expectEveryFunctionCalled(FIELD, APP_PROGRAMS, 'the app entry points');
  });
});
