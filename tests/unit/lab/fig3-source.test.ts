// Unit tests of src/lab/fig3-source.ts: the thesis listing is the reference text verbatim, and
// the variant GLSL is the app's own, preprocessed for the parameters (the loop the variant uses,
// NOISE_OCTAVES expanded), with the call site's uniform values inline.
import { readFileSync, existsSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { defaults, type Params } from '../../../src/params/schema';
import { THESIS_FIG3_CODE, variantSource, withUniformValues } from '../../../src/lab/fig3-source';

const params = (over: Partial<Params> = {}): Params => ({ ...defaults(), ...over });
const REFERENCE = '/work/shared/reference/000_b073d24bd68b0ab1.txt';

describe('THESIS_FIG3_CODE', () => {
  it.runIf(existsSync(REFERENCE))('is the thesis listing verbatim', () => {
    expect(readFileSync(REFERENCE, 'utf8')).toContain(THESIS_FIG3_CODE);
  });
});

describe('variantSource', () => {
  it('shows the value-only loop for a layer without gradient, with the octave count of the parameters', () => {
    const v = variantSource(params({ dirtOn: true, octaves: 6 }));
    expect(v.compiled).toBe(true);
    expect(v.names).toContain('octaveSums');
    expect(v.names).not.toContain('octaveSumsGrad');
    expect(v.functions).toMatch(/octaveSums\(p, [^;]*\b6\b/);
    expect(v.functions).not.toContain('NOISE_OCTAVES');
  });

  it('shows the gradient loop for the analytic bump, and the tiled loop for the fast noise', () => {
    expect(variantSource(params({ bumpOn: true, bumpMethod: 'analytic' })).names).toContain('octaveSumsGrad');
    expect(variantSource(params({ bumpOn: true, noiseQuality: 'fast' })).names).toContain('tiledOctaveSums');
  });

  it('says when no layer compiles the noise', () => {
    expect(variantSource(params()).compiled).toBe(false);
  });

  it('writes the live uniform values into the call site', () => {
    const v = variantSource(params({ dirtOn: true, frequency: 7.5, noiseScale: 2 }));
    expect(v.callSite).toContain('np.frequency = u_frequency /* = 7.5 */;');
    expect(v.callSite).toContain('u_noiseScale /* = 2 */');
    expect(v.callSite.split('\n')[0]).toMatch(/^vec3 p = noiseSpacePosition/);
    expect(v.callSite).toMatch(/NoiseField field = sampleNoiseField\(/);
  });

  it('leaves unknown names alone', () => {
    expect(withUniformValues('x = u_unknown;', new Map())).toBe('x = u_unknown;');
  });
});
