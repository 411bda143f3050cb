// Checks for src/anim/sampler.ts against the glTF 2.0 interpolation rules (Appendix C): STEP,
// LINEAR with quaternion slerp on the short path, CUBICSPLINE Hermite against an independent
// inline reference, clamping outside the key range, binary search on long channels.
import { describe, expect, it } from 'vitest';
import { type ChannelData, type ChannelPath, type Interpolation, clipDuration, sampleChannel } from '../../../src/anim/sampler';

function channel(
  path: ChannelPath,
  interpolation: Interpolation,
  input: number[],
  output: number[],
  stride: number,
): ChannelData {
  return { node: 0, path, interpolation, input: new Float32Array(input), output: new Float32Array(output), stride };
}

function sample(c: ChannelData, t: number): number[] {
  const out = new Array<number>(c.stride).fill(Number.NaN);
  sampleChannel(c, t, out);
  return out;
}

function expectClose(actual: ArrayLike<number>, expected: ArrayLike<number>, eps = 1e-6): void {
  expect(actual.length).toBe(expected.length);
  for (let i = 0; i < expected.length; i++) {
    expect(Math.abs(actual[i] - expected[i]), `component ${i}: ${actual[i]} vs ${expected[i]}`).toBeLessThanOrEqual(eps);
  }
}

const len4 = (q: number[]): number => Math.hypot(q[0], q[1], q[2], q[3]);

/** Unit quaternion [x, y, z, w] for angle (radians) about a unit axis. */
function axisAngle(ax: number, ay: number, az: number, angle: number): number[] {
  const h = Math.sin(angle / 2);
  return [ax * h, ay * h, az * h, Math.cos(angle / 2)];
}

/** Textbook slerp on unit quaternions, no short-path logic (the caller decides the signs). */
function refSlerp(a: number[], b: number[], s: number): number[] {
  const cos = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  const theta = Math.acos(Math.min(1, Math.max(-1, cos)));
  const w0 = Math.sin((1 - s) * theta) / Math.sin(theta);
  const w1 = Math.sin(s * theta) / Math.sin(theta);
  return [0, 1, 2, 3].map((i) => w0 * a[i] + w1 * b[i]);
}

describe('STEP', () => {
  const c = channel('translation', 'STEP', [0, 1, 2], [1, 2, 3, 10, 20, 30, 100, 200, 300], 3);

  it('holds the earlier key up to, not including, the next key time', () => {
    expect(sample(c, 0.5)).toEqual([1, 2, 3]);
    expect(sample(c, 0.999)).toEqual([1, 2, 3]);
    expect(sample(c, 1.5)).toEqual([10, 20, 30]);
    expect(sample(c, Math.fround(2) - 1e-6)).toEqual([10, 20, 30]);
  });

  it('gives the key itself exactly at a key time', () => {
    expect(sample(c, 0)).toEqual([1, 2, 3]);
    expect(sample(c, 1)).toEqual([10, 20, 30]);
    expect(sample(c, 2)).toEqual([100, 200, 300]);
  });

  it('clamps outside the key range', () => {
    expect(sample(c, -5)).toEqual([1, 2, 3]);
    expect(sample(c, 50)).toEqual([100, 200, 300]);
  });

  it('normalises rotation keys', () => {
    const r = channel('rotation', 'STEP', [0, 1], [0, 0, 0, 2, 0, 3, 0, 4], 4);
    expectClose(sample(r, 0.5), [0, 0, 0, 1]);
    expectClose(sample(r, 1), [0, 0.6, 0, 0.8]);
  });
});

describe('LINEAR translation / scale', () => {
  const c = channel('translation', 'LINEAR', [1, 3], [0, 10, -4, 2, 20, 8], 3);

  it('halfway between keys is the mean', () => {
    expectClose(sample(c, 2), [1, 15, 2]);
  });

  it('interpolates linearly at other fractions', () => {
    expectClose(sample(c, 1.5), [0.5, 12.5, -1]);
  });

  it('clamps before the first and after the last key', () => {
    expect(sample(c, 0)).toEqual([0, 10, -4]);
    expect(sample(c, -1e9)).toEqual([0, 10, -4]);
    expect(sample(c, 3)).toEqual([2, 20, 8]);
    expect(sample(c, 99)).toEqual([2, 20, 8]);
  });

  it('treats NaN as the first key', () => {
    expect(sample(c, Number.NaN)).toEqual([0, 10, -4]);
  });

  it('a single key gives that value at any time', () => {
    const one = channel('scale', 'LINEAR', [0.5], [2, 3, 4], 3);
    for (const t of [-1, 0, 0.5, 7, Number.NaN]) expect(sample(one, t)).toEqual([2, 3, 4]);
  });

  it('writes only out[0..stride)', () => {
    const out = new Float32Array([9, 9, 9, 7, 7]);
    sampleChannel(c, 2, out);
    expect(Array.from(out)).toEqual([1, 15, 2, 7, 7]);
  });
});

describe('LINEAR rotation (slerp)', () => {
  const id = [0, 0, 0, 1];
  const y90 = axisAngle(0, 1, 0, Math.PI / 2);

  it('identity → 90° about Y at s = 0.5 is exactly the 45° quaternion, unit length', () => {
    const c = channel('rotation', 'LINEAR', [0, 2], [...id, ...y90], 4);
    const q = sample(c, 1);
    expectClose(q, axisAngle(0, 1, 0, Math.PI / 4), 1e-6);
    expect(Math.abs(len4(q) - 1)).toBeLessThan(1e-6);
  });

  it('is slerp, not normalised lerp, at s = 0.25 (constant angular velocity)', () => {
    const y170 = axisAngle(0, 1, 0, (170 * Math.PI) / 180);
    const c = channel('rotation', 'LINEAR', [0, 1], [...id, ...y170], 4);
    expectClose(sample(c, 0.25), axisAngle(0, 1, 0, (42.5 * Math.PI) / 180), 1e-6);
  });

  it('takes the short path when the keys have negative dot', () => {
    const a = axisAngle(1, 0, 0, 0.6);
    const b = axisAngle(0, 0.6, 0.8, 2.0).map((v) => -v); // same rotation as +b, dot(a, b) < 0
    expect(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]).toBeLessThan(0);
    const c = channel('rotation', 'LINEAR', [0, 1], [...a, ...b], 4);
    const negB = b.map((v) => -v);
    for (const s of [0.2, 0.5, 0.8]) {
      const q = sample(c, s);
      expectClose(q, refSlerp(a, negB, s), 1e-6);
      expect(Math.abs(len4(q) - 1)).toBeLessThan(1e-6);
    }
    // The long way round would differ: make sure the test can tell the two apart.
    const long = refSlerp(a, b, 0.5);
    expect(Math.abs(sample(c, 0.5)[3] - long[3])).toBeGreaterThan(0.1);
  });

  it('nearly parallel keys fall back to normalised lerp and stay unit length', () => {
    const a = axisAngle(0, 0, 1, 0.3);
    const b = axisAngle(0, 0, 1, 0.3 + 1e-4);
    const c = channel('rotation', 'LINEAR', [0, 1], [...a, ...b], 4);
    const q = sample(c, 0.5);
    expect(q.every(Number.isFinite)).toBe(true);
    expectClose(q, axisAngle(0, 0, 1, 0.3 + 0.5e-4), 1e-6);
    expect(Math.abs(len4(q) - 1)).toBeLessThan(1e-6);
  });

  it('normalises non-unit keys (from normalized integer outputs)', () => {
    const c = channel('rotation', 'LINEAR', [0, 2], [...id.map((v) => v * 0.98), ...y90.map((v) => v * 1.01)], 4);
    const q = sample(c, 1);
    expectClose(q, axisAngle(0, 1, 0, Math.PI / 4), 1e-6);
  });
});

describe('CUBICSPLINE', () => {
  it('zero tangents at s = 0.5 give the midpoint of the values', () => {
    // per key: [a (in), v, b (out)] with stride 2
    const c = channel('translation', 'CUBICSPLINE', [0, 4], [0, 0, 2, 6, 0, 0, 0, 0, 10, -2, 0, 0], 2);
    expectClose(sample(c, 2), [6, 2]);
  });

  // Hermite reference written out from the glTF spec, Appendix C, independently of the sampler.
  function hermite(vk: number, bk: number, vk1: number, ak1: number, td: number, s: number): number {
    return (
      (2 * s ** 3 - 3 * s ** 2 + 1) * vk +
      td * (s ** 3 - 2 * s ** 2 + s) * bk +
      (-2 * s ** 3 + 3 * s ** 2) * vk1 +
      td * (s ** 3 - s ** 2) * ak1
    );
  }

  // Three keys, uneven intervals, every tangent distinct (a ≠ b everywhere) so a swap shows.
  const times = [0.5, 1.25, 3.25];
  const A = [[-7, 4], [10, -5], [8, 1]]; // in-tangents
  const V = [[1, 2], [4, -1], [0, 6]]; // values
  const B = [[2, -3], [-6, 9], [5, 7]]; // out-tangents
  const out: number[] = [];
  for (let k = 0; k < 3; k++) out.push(...A[k], ...V[k], ...B[k]);
  const c = channel('weights', 'CUBICSPLINE', times, out, 2);

  it('matches the Hermite formula at several s in each interval', () => {
    for (let k = 0; k < 2; k++) {
      const td = times[k + 1] - times[k];
      for (const s of [0.1, 0.25, 0.5, 0.7, 0.9]) {
        const t = times[k] + s * td;
        const sf = (Math.fround(t) - Math.fround(times[k])) / (Math.fround(times[k + 1]) - Math.fround(times[k]));
        const want = [0, 1].map((i) => hermite(V[k][i], B[k][i], V[k + 1][i], A[k + 1][i], td, sf));
        expectClose(sample(c, t), want, 1e-5);
      }
    }
  });

  it('would notice swapped in/out tangents', () => {
    // Sanity check on the fixture: the swapped formula gives a visibly different answer.
    for (let k = 0; k < 2; k++) {
      const td = times[k + 1] - times[k];
      for (const s of [0.25, 0.5, 0.75]) {
        const got = sample(c, times[k] + s * td);
        for (let i = 0; i < 2; i++) {
          const swapped = hermite(V[k][i], A[k][i], V[k + 1][i], B[k + 1][i], td, s);
          expect(Math.abs(got[i] - swapped), `k=${k} s=${s} i=${i}`).toBeGreaterThan(0.2);
        }
      }
    }
  });

  it('hits the values exactly at key times', () => {
    expectClose(sample(c, times[0]), V[0]);
    expectClose(sample(c, times[1]), V[1]);
    expectClose(sample(c, times[2]), V[2]);
  });

  it('outside the key range gives the first/last value, not a tangent', () => {
    expect(sample(c, 0)).toEqual(V[0]);
    expect(sample(c, Number.NaN)).toEqual(V[0]);
    expect(sample(c, 100)).toEqual(V[2]);
  });

  it('a single key gives its value, not a tangent', () => {
    const one = channel('translation', 'CUBICSPLINE', [1], [9, 9, 9, 1, 2, 3, -9, -9, -9], 3);
    for (const t of [0, 1, 2]) expect(sample(one, t)).toEqual([1, 2, 3]);
  });

  it('normalises rotations', () => {
    const a = axisAngle(0, 1, 0, 0);
    const b = axisAngle(0, 1, 0, 1.2);
    const z = [0, 0, 0, 0];
    const r = channel('rotation', 'CUBICSPLINE', [0, 1], [...z, ...a, ...z, ...z, ...b, ...z], 4);
    const q = sample(r, 0.5);
    expect(Math.abs(len4(q) - 1)).toBeLessThan(1e-6);
    // Zero tangents, symmetric: the normalised midpoint of a and b is the half-angle rotation.
    expectClose(q, axisAngle(0, 1, 0, 0.6), 1e-6);
  });
});

describe('weights', () => {
  it('samples all three morph target components (LINEAR and STEP)', () => {
    const lin = channel('weights', 'LINEAR', [0, 1], [0, 1, 0.5, 1, 0, 0.25], 3);
    expectClose(sample(lin, 0.25), [0.25, 0.75, 0.4375]);
    const step = channel('weights', 'STEP', [0, 1], [0, 1, 0.5, 1, 0, 0.25], 3);
    expect(sample(step, 0.25)).toEqual([0, 1, 0.5]);
  });
});

describe('binary search', () => {
  it('finds the interval in a 10 000-key channel', () => {
    const n = 10000;
    const input = new Float32Array(n);
    const output = new Float32Array(n);
    for (let i = 0; i < n; i++) {
      input[i] = i * 0.01;
      output[i] = i;
    }
    const c: ChannelData = { node: 3, path: 'translation', interpolation: 'LINEAR', input, output, stride: 1 };
    const out = [0];
    sampleChannel(c, 12.345, out);
    expect(out[0]).toBeCloseTo(1234.5, 3);
    sampleChannel(c, 0.005, out);
    expect(out[0]).toBeCloseTo(0.5, 3);
    sampleChannel(c, 99.985, out);
    expect(out[0]).toBeCloseTo(9998.5, 2);
    sampleChannel({ ...c, interpolation: 'STEP' }, 12.345, out);
    expect(out[0]).toBe(1234);
  });
});

describe('clipDuration', () => {
  it('is the last key time over all channels', () => {
    const a = channel('translation', 'LINEAR', [0, 1.5], [0, 0, 0, 1, 1, 1], 3);
    const b = channel('scale', 'STEP', [0.25, 2.5, 4], [1, 1, 1, 2, 2, 2, 3, 3, 3], 3);
    const d = channel('weights', 'LINEAR', [1, 3], [0, 1], 1);
    expect(clipDuration([a, b, d])).toBe(4);
    expect(clipDuration([a, d])).toBe(3);
    expect(clipDuration([a])).toBe(1.5);
  });

  it('is 0 with no channels', () => {
    expect(clipDuration([])).toBe(0);
  });
});
