import { describe, expect, it } from 'vitest';
import { MAX_SMOOTHING_PASSES, smoothingFor } from '../../../src/masks/curvature';

describe('smoothingFor', () => {
  it('takes about (radius / mean edge)² full passes, one partial pass on a coarse mesh, none for radius 0', () => {
    expect(smoothingFor(0.1, new Float64Array([0.02, 0.02]))).toEqual({ passes: 25, strength: 1 });
    const coarse = smoothingFor(0.02, new Float64Array([0.04]));
    expect(coarse.passes).toBe(1);
    expect(coarse.strength).toBeCloseTo(0.25, 12);
    expect(smoothingFor(0, new Float64Array([1])).passes).toBe(0);
    expect(smoothingFor(1, new Float64Array([0.001])).passes).toBe(MAX_SMOOTHING_PASSES);
  });
});
