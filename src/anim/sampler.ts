// Samples glTF 2.0 animation channels on the CPU: one channel's value at a time t, written into a
// caller-owned array. Follows the glTF 2.0 spec, section "Animations" and Appendix C
// "Interpolation": STEP, LINEAR (spherical linear interpolation for rotations) and CUBICSPLINE
// (cubic Hermite with per-key in/out tangents). No DOM, no GL; runs every frame, so no allocation.

export type Interpolation = 'STEP' | 'LINEAR' | 'CUBICSPLINE';
export type ChannelPath = 'translation' | 'rotation' | 'scale' | 'weights';

export interface ChannelData {
  /** Index of the target node (in the asset's node list). */
  node: number;
  path: ChannelPath;
  interpolation: Interpolation;
  /** Keyframe times in seconds, strictly increasing (already validated). */
  input: Float32Array;
  /** Keyframe values as floats (normalized integer outputs already converted): `stride` per key, or 3·stride per key for CUBICSPLINE (in-tangent, value, out-tangent). */
  output: Float32Array;
  /** Components per value: 3 (translation/scale), 4 (rotation xyzw), or the morph target count (weights). */
  stride: number;
}

// Below this 1 − cos θ, sin θ is too small to divide by: slerp degenerates to lerp anyway.
const SLERP_EPSILON = 1e-6;

// Module-level scratch for the two normalised quaternions (no per-call allocation).
const qa = new Float64Array(4);
const qb = new Float64Array(4);

/** Writes the channel's value at time t (seconds) into out[0..stride). Times before the first key give the first value, after the last key the last value. Rotations come out normalised. */
export function sampleChannel(c: ChannelData, t: number, out: Float32Array | number[]): void {
  const { input, output, stride } = c;
  const n = input.length;
  if (n === 0) return; // nothing to sample: leave out as it was
  const cubic = c.interpolation === 'CUBICSPLINE';
  // Offset of key k's value: CUBICSPLINE stores [in-tangent, value, out-tangent] per key.
  const keyStride = cubic ? 3 * stride : stride;
  const valueBase = cubic ? stride : 0;
  const rotation = c.path === 'rotation';

  // Clamp outside the key range (and for NaN, which fails every comparison) to the end *values*.
  if (n === 1 || !(t > input[0])) {
    copyKey(output, valueBase, stride, out, rotation);
    return;
  }
  if (t >= input[n - 1]) {
    copyKey(output, (n - 1) * keyStride + valueBase, stride, out, rotation);
    return;
  }

  // Binary search for k with input[k] <= t < input[k + 1]; invariant holds for lo = 0, hi = n − 1.
  let lo = 0;
  let hi = n - 1;
  while (hi - lo > 1) {
    const mid = (lo + hi) >>> 1;
    if (input[mid] <= t) lo = mid;
    else hi = mid;
  }
  const k = lo;

  if (c.interpolation === 'STEP') {
    copyKey(output, k * keyStride, stride, out, rotation);
    return;
  }

  const t0 = input[k];
  const td = input[k + 1] - t0;
  const s = (t - t0) / td;

  if (!cubic) {
    const o0 = k * stride;
    const o1 = o0 + stride;
    if (rotation) {
      slerp(output, o0, o1, s, out);
      return;
    }
    for (let i = 0; i < stride; i++) {
      const v0 = output[o0 + i];
      out[i] = v0 + (output[o1 + i] - v0) * s;
    }
    return;
  }

  // Cubic Hermite (Appendix C): tangents are scaled by the interval length td.
  const s2 = s * s;
  const s3 = s2 * s;
  const h00 = 2 * s3 - 3 * s2 + 1;
  const h10 = td * (s3 - 2 * s2 + s);
  const h01 = -2 * s3 + 3 * s2;
  const h11 = td * (s3 - s2);
  const vk = k * keyStride + stride; // v_k
  const bk = vk + stride; // b_k, out-tangent of key k
  const ak1 = (k + 1) * keyStride; // a_{k+1}, in-tangent of key k + 1
  const vk1 = ak1 + stride; // v_{k+1}
  for (let i = 0; i < stride; i++) {
    out[i] = h00 * output[vk + i] + h10 * output[bk + i] + h01 * output[vk1 + i] + h11 * output[ak1 + i];
  }
  if (rotation) normalize4(out);
}

/** The last key time over the channels (0 if none): a clip's duration. */
export function clipDuration(channels: readonly ChannelData[]): number {
  let d = 0;
  for (const c of channels) {
    const n = c.input.length;
    if (n > 0 && c.input[n - 1] > d) d = c.input[n - 1];
  }
  return d;
}

function copyKey(src: Float32Array, offset: number, stride: number, out: Float32Array | number[], rotation: boolean): void {
  for (let i = 0; i < stride; i++) out[i] = src[offset + i];
  // Keys converted from normalized integers are only approximately unit length.
  if (rotation) normalize4(out);
}

function loadUnit(src: Float32Array, offset: number, q: Float64Array): void {
  const x = src[offset];
  const y = src[offset + 1];
  const z = src[offset + 2];
  const w = src[offset + 3];
  const len = Math.sqrt(x * x + y * y + z * z + w * w);
  const inv = len > 0 ? 1 / len : 0;
  q[0] = x * inv;
  q[1] = y * inv;
  q[2] = z * inv;
  q[3] = w * inv;
}

// Slerp on unit copies of the keys, so that the dot product really is cos θ.
function slerp(src: Float32Array, o0: number, o1: number, s: number, out: Float32Array | number[]): void {
  loadUnit(src, o0, qa);
  loadUnit(src, o1, qb);
  let cos = qa[0] * qb[0] + qa[1] * qb[1] + qa[2] * qb[2] + qa[3] * qb[3];
  // q and −q are the same rotation: flip one so we go the short way round.
  let sign = 1;
  if (cos < 0) {
    cos = -cos;
    sign = -1;
  }
  let w0: number;
  let w1: number;
  if (1 - cos > SLERP_EPSILON) {
    const theta = Math.acos(cos);
    const inv = 1 / Math.sin(theta);
    w0 = Math.sin((1 - s) * theta) * inv;
    w1 = Math.sin(s * theta) * inv;
  } else {
    w0 = 1 - s; // nearly parallel: normalised lerp
    w1 = s;
  }
  w1 *= sign;
  for (let i = 0; i < 4; i++) out[i] = w0 * qa[i] + w1 * qb[i];
  normalize4(out);
}

function normalize4(q: Float32Array | number[]): void {
  const len = Math.sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (len > 0) {
    const inv = 1 / len;
    q[0] *= inv;
    q[1] *= inv;
    q[2] *= inv;
    q[3] *= inv;
  }
}
