// Pure helpers of the depth-map vertex AO (vertex-ao.ts): the deterministic set of light
// directions over the sphere, the order that refines it progressively, and the orthographic
// projection that fits the model's bounding sphere with a uniform scale (no distortion).

import { mat4, vec3 } from 'gl-matrix';

/** Golden angle in radians: π (3 − √5). */
const GOLDEN_ANGLE = Math.PI * (3 - Math.sqrt(5));

/**
 * `count` unit vectors spread evenly over the whole sphere: the Fibonacci sphere
 * (z = 1 − (2i + 1)/n, φ = i · golden angle; González 2010, "Measurement of areas on a sphere
 * using Fibonacci and latitude–longitude lattices"). Each point stands for an equal solid angle,
 * so a cosine-weighted mean over the hemisphere of a normal needs no other weight.
 */
export function fibonacciDirections(count: number): Float32Array {
  const out = new Float32Array(count * 3);
  for (let i = 0; i < count; i++) {
    const z = 1 - (2 * i + 1) / count;
    const r = Math.sqrt(Math.max(0, 1 - z * z));
    const phi = i * GOLDEN_ANGLE;
    out[i * 3] = r * Math.cos(phi);
    out[i * 3 + 1] = r * Math.sin(phi);
    out[i * 3 + 2] = z;
  }
  return out;
}

const gcd = (a: number, b: number): number => (b === 0 ? a : gcd(b, a % b));

/**
 * A permutation of 0 … count−1 that visits the Fibonacci directions in an order spread over the
 * sphere from the start (a golden-ratio stride, coprime with count): the running mean after a
 * few directions is already a fair estimate, not only the top cap (index order sweeps z from 1 to −1).
 */
export function progressiveOrder(count: number): number[] {
  if (count <= 2) return [...Array(count).keys()];
  let stride = Math.max(1, Math.round(count * 0.6180339887));
  while (gcd(stride, count) !== 1) stride++;
  return Array.from({ length: count }, (_, k) => (k * stride) % count);
}

/**
 * View-projection of an orthographic camera that looks at the bounding sphere from direction
 * `dir` (unit, from the model towards the camera): the sphere fills [−1, 1]² exactly, with the
 * same scale on both axes, and depth runs linearly from the sphere's near pole (NDC z = −1) to
 * its far pole (z = +1), so depth units are 2·radius long. `radius` should include any margin.
 */
export function directionalOrtho(out: mat4, dir: ArrayLike<number>, center: ArrayLike<number>, radius: number): mat4 {
  const d = vec3.fromValues(dir[0], dir[1], dir[2]);
  vec3.normalize(d, d);
  const c = vec3.fromValues(center[0], center[1], center[2]);
  const eye = vec3.scaleAndAdd(vec3.create(), c, d, radius);
  // Any up that is not parallel to the direction.
  const up = Math.abs(d[1]) < 0.9 ? vec3.fromValues(0, 1, 0) : vec3.fromValues(1, 0, 0);
  const view = mat4.lookAt(mat4.create(), eye, c, up);
  const projection = mat4.ortho(mat4.create(), -radius, radius, -radius, radius, 0, 2 * radius);
  return mat4.multiply(out, projection, view);
}
