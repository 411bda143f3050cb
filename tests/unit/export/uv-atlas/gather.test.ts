import { describe, expect, it } from 'vitest';
import { gatherAttribute } from '../../../../src/export/uv-atlas/gather';

describe('gatherAttribute', () => {
  it('reads each new vertex from its original vertex, keeping the array type', () => {
    const positions = new Float32Array([0, 0, 0, 1, 1, 1, 2, 2, 2]);
    const out = gatherAttribute(positions, 3, new Uint32Array([2, 0, 0, 1]));
    expect(out).toBeInstanceOf(Float32Array);
    expect(Array.from(out)).toEqual([2, 2, 2, 0, 0, 0, 0, 0, 0, 1, 1, 1]);
  });

  it('handles any item size and integer types (normalised colours, joints)', () => {
    const colours = new Uint8Array([10, 20, 30, 40, 50, 60, 70, 80]);
    const out = gatherAttribute(colours, 4, [1, 1, 0]);
    expect(out).toBeInstanceOf(Uint8Array);
    expect(Array.from(out)).toEqual([50, 60, 70, 80, 50, 60, 70, 80, 10, 20, 30, 40]);
    expect(Array.from(gatherAttribute(new Int16Array([-1, 5, -7]), 1, [2, 0]))).toEqual([-7, -1]);
  });

  it('rejects an xref past the attribute and a bad item size', () => {
    expect(() => gatherAttribute(new Float32Array(6), 3, [2])).toThrow(RangeError);
    expect(() => gatherAttribute(new Float32Array(6), 0, [0])).toThrow(RangeError);
  });
});
