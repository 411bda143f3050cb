// Pure array helpers for turning glTF primitives into float triangle lists.
// No gltf-transform types here, so each step is unit-testable on plain arrays.

type IntArray = Int8Array | Uint8Array | Int16Array | Uint16Array | Uint32Array;
export type NumericArray = IntArray | Float32Array | Float64Array | ArrayLike<number>;

export const GL = {
  BYTE: 5120,
  UNSIGNED_BYTE: 5121,
  SHORT: 5122,
  UNSIGNED_SHORT: 5123,
  UNSIGNED_INT: 5125,
  FLOAT: 5126,
} as const;

/**
 * Copies accessor data into a fresh Float32Array, decoding normalized integers
 * (KHR_mesh_quantization, u8/u16 colours) as the glTF spec says:
 * signed: max(c / (2^(b-1) − 1), −1), unsigned: c / (2^b − 1).
 * Non-normalized integers (quantized positions/UVs with a node scale) convert as is.
 */
export function toFloat32(array: NumericArray, componentType: number, normalized: boolean): Float32Array {
  const out = new Float32Array(array.length);
  const divisor = normalized
    ? componentType === GL.BYTE
      ? 127
      : componentType === GL.UNSIGNED_BYTE
        ? 255
        : componentType === GL.SHORT
          ? 32767
          : componentType === GL.UNSIGNED_SHORT
            ? 65535
            : componentType === GL.UNSIGNED_INT
              ? 4294967295
              : 0
    : 0;
  if (!divisor) {
    for (let i = 0; i < out.length; i++) out[i] = array[i];
    return out;
  }
  const signed = componentType === GL.BYTE || componentType === GL.SHORT;
  for (let i = 0; i < out.length; i++) {
    const v = array[i] / divisor;
    out[i] = signed && v < -1 ? -1 : v;
  }
  return out;
}

/** Pads/truncates tuples of `from` components to `to` components, filling with `fill`. */
export function resize(array: Float32Array, from: number, to: number, fill: number): Float32Array {
  if (from === to) return array;
  const n = Math.floor(array.length / from);
  const out = new Float32Array(n * to);
  for (let i = 0; i < n; i++) {
    for (let j = 0; j < to; j++) out[i * to + j] = j < from ? array[i * from + j] : fill;
  }
  return out;
}

export function sequentialIndices(count: number): Uint32Array {
  const out = new Uint32Array(count);
  for (let i = 0; i < count; i++) out[i] = i;
  return out;
}

/** Splits an index list at primitive-restart values (KHR_mesh_primitive_restart). */
export function splitAtRestart(indices: Uint32Array, restart: number | null): Uint32Array[] {
  if (restart === null || !indices.includes(restart)) return [indices];
  const runs: Uint32Array[] = [];
  let start = 0;
  for (let i = 0; i <= indices.length; i++) {
    if (i === indices.length || indices[i] === restart) {
      if (i > start) runs.push(indices.subarray(start, i));
      start = i + 1;
    }
  }
  return runs;
}

/**
 * TRIANGLE_STRIP → list, per glTF 2.0 §3.7.2.1: triangle i is
 * (v[i], v[i + 1 + i % 2], v[i + 2 − i % 2]), which keeps every triangle counter-clockwise.
 * Degenerate triangles (used to stitch strips together) are dropped.
 */
export function unrollStrip(strip: ArrayLike<number>): number[] {
  const out: number[] = [];
  for (let i = 0; i + 2 < strip.length; i++) {
    const a = strip[i];
    const b = strip[i + 1 + (i % 2)];
    const c = strip[i + 2 - (i % 2)];
    if (a !== b && b !== c && a !== c) out.push(a, b, c);
  }
  return out;
}

/** TRIANGLE_FAN → list: triangle i is (v[i + 1], v[i + 2], v[0]). */
export function unrollFan(fan: ArrayLike<number>): number[] {
  const out: number[] = [];
  for (let i = 0; i + 2 < fan.length; i++) {
    const a = fan[i + 1];
    const b = fan[i + 2];
    const c = fan[0];
    if (a !== b && b !== c && a !== c) out.push(a, b, c);
  }
  return out;
}

/** Reverses the winding of every triangle (for mirroring transforms, det < 0). */
export function flipWinding(indices: Uint32Array): Uint32Array {
  const out = new Uint32Array(indices);
  for (let i = 0; i + 2 < out.length; i += 3) {
    out[i + 1] = indices[i + 2];
    out[i + 2] = indices[i + 1];
  }
  return out;
}

/**
 * Area-weighted vertex normals: each triangle adds its unnormalised face normal (length =
 * twice its area) to its three vertices. With unshared vertices (non-indexed lists) this
 * gives flat normals. Vertices on no (or only degenerate) triangles get +Z.
 */
export function computeNormals(positions: Float32Array, indices: Uint32Array): Float32Array {
  const acc = new Float64Array(positions.length);
  for (let t = 0; t + 2 < indices.length; t += 3) {
    const a = indices[t] * 3;
    const b = indices[t + 1] * 3;
    const c = indices[t + 2] * 3;
    const e1x = positions[b] - positions[a];
    const e1y = positions[b + 1] - positions[a + 1];
    const e1z = positions[b + 2] - positions[a + 2];
    const e2x = positions[c] - positions[a];
    const e2y = positions[c + 1] - positions[a + 1];
    const e2z = positions[c + 2] - positions[a + 2];
    const nx = e1y * e2z - e1z * e2y;
    const ny = e1z * e2x - e1x * e2z;
    const nz = e1x * e2y - e1y * e2x;
    acc[a] += nx;
    acc[a + 1] += ny;
    acc[a + 2] += nz;
    acc[b] += nx;
    acc[b + 1] += ny;
    acc[b + 2] += nz;
    acc[c] += nx;
    acc[c + 1] += ny;
    acc[c + 2] += nz;
  }
  const out = new Float32Array(positions.length);
  for (let v = 0; v < out.length; v += 3) {
    const len = Math.hypot(acc[v], acc[v + 1], acc[v + 2]);
    if (len > 0 && Number.isFinite(len)) {
      out[v] = acc[v] / len;
      out[v + 1] = acc[v + 1] / len;
      out[v + 2] = acc[v + 2] / len;
    } else out[v + 2] = 1;
  }
  return out;
}

export function allFinite(array: ArrayLike<number>): boolean {
  for (let i = 0; i < array.length; i++) if (!Number.isFinite(array[i])) return false;
  return true;
}

/** Column-major 4×4 (gl-matrix layout). Writes transformed xyz triples into a new array. */
export function transformPoints(src: Float32Array, m: ArrayLike<number>): Float32Array {
  const out = new Float32Array(src.length);
  for (let i = 0; i < src.length; i += 3) {
    const x = src[i];
    const y = src[i + 1];
    const z = src[i + 2];
    out[i] = m[0] * x + m[4] * y + m[8] * z + m[12];
    out[i + 1] = m[1] * x + m[5] * y + m[9] * z + m[13];
    out[i + 2] = m[2] * x + m[6] * y + m[10] * z + m[14];
  }
  return out;
}

/**
 * Transforms direction vectors (stride 3 or 4, extra component copied) by a column-major 3×3
 * and renormalises. Returns the indices (vertex numbers) whose result was zero or non-finite.
 */
export function transformDirections(src: Float32Array, m3: ArrayLike<number>, stride: 3 | 4, out: Float32Array): number[] {
  const bad: number[] = [];
  for (let i = 0, v = 0; i < src.length; i += stride, v++) {
    const x = src[i];
    const y = src[i + 1];
    const z = src[i + 2];
    const tx = m3[0] * x + m3[3] * y + m3[6] * z;
    const ty = m3[1] * x + m3[4] * y + m3[7] * z;
    const tz = m3[2] * x + m3[5] * y + m3[8] * z;
    const len = Math.hypot(tx, ty, tz);
    if (len > 0 && Number.isFinite(len)) {
      out[i] = tx / len;
      out[i + 1] = ty / len;
      out[i + 2] = tz / len;
    } else {
      bad.push(v);
      out[i] = 0;
      out[i + 1] = 0;
      out[i + 2] = 1;
    }
    if (stride === 4) out[i + 3] = src[i + 3];
  }
  return bad;
}
