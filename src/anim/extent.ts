// Where an animated model goes: its moving primitives posed at every key time of every clip
// (with midpoints where keys interpolate), a subset of each one's vertices, so the normalisation
// and the camera's framing hold the whole motion, not only the rest pose. glTF gives no animated
// bounds of its own. Only the points extreme along 13 directions (26 points) are kept: the
// bounding box and, within a few per cent, the farthest point from any centre.

import { mat4 } from 'gl-matrix';
import type { AnimationClip, LineSetDesc, PrimitiveDesc, RigDesc } from '../gltf/asset';
import { Pose } from './pose';
import { deformVertices } from './deform';

/** Vertices per primitive and sample, key times per clip, and vertex evaluations in all. */
const VERTICES = 1024;
const MAX_TIMES = 256;
const BUDGET = 4_000_000;

/** The axes, face diagonals and body diagonals. */
const DIRECTIONS: readonly (readonly [number, number, number])[] = [
  [1, 0, 0], [0, 1, 0], [0, 0, 1],
  [1, 1, 0], [1, -1, 0], [1, 0, 1], [1, 0, -1], [0, 1, 1], [0, 1, -1],
  [1, 1, 1], [1, 1, -1], [1, -1, 1], [-1, 1, 1],
];

/** The clip's key times, plus midpoints where its keys interpolate, at most `cap` of them. */
export function sampleTimes(clip: AnimationClip, cap: number): number[] {
  const times = new Set<number>([0, clip.duration]);
  for (const c of clip.channels) {
    for (let k = 0; k < c.input.length; k++) {
      times.add(c.input[k]);
      if (c.interpolation !== 'STEP' && k + 1 < c.input.length) times.add((c.input[k] + c.input[k + 1]) / 2);
    }
  }
  const sorted = [...times].sort((a, b) => a - b);
  if (sorted.length <= cap) return sorted;
  return Array.from({ length: cap }, (_, i) => sorted[Math.round((i * (sorted.length - 1)) / (cap - 1))]);
}

/** The 26 extreme points (model units, before normalisation) of the moving primitives over every clip; empty when nothing moves. */
export function animatedExtent(rig: RigDesc, primitives: readonly PrimitiveDesc[], lines: readonly LineSetDesc[]): Float32Array[] {
  const moving = primitives.filter((p) => p.deform);
  const movingLines = lines.filter((l) => l.node !== undefined);
  if (!rig.clips.length || (!moving.length && !movingLines.length)) return [];
  const pose = new Pose(rig); // normalisation is still the identity here: model units, at rest
  const rest = new Map<number, Float64Array>();
  for (const l of movingLines) rest.set(l.node!, mat4.invert(new Float64Array(16), pose.world(l.node!)) as Float64Array);
  const perSample = [...moving.map((p) => p.deform!.positions.length / 3), ...movingLines.map((l) => l.positions.length / 3)].reduce((n, v) => n + Math.min(v, VERTICES), 0);
  const cap = Math.max(8, Math.min(MAX_TIMES, Math.floor(BUDGET / Math.max(1, perSample * rig.clips.length))));

  const best = DIRECTIONS.flatMap(() => [-Infinity, Infinity]);
  const points = new Float64Array(DIRECTIONS.length * 2 * 3);
  // Up to 4 M vertices × 13 directions at load: a plain loop, no closure or array per vertex.
  const fold = (a: Float32Array) => {
    for (let i = 0; i < a.length; i += 3) {
      const x = a[i], y = a[i + 1], z = a[i + 2];
      if (!Number.isFinite(x + y + z)) continue;
      for (let k = 0; k < DIRECTIONS.length; k++) {
        const d = DIRECTIONS[k];
        const s = x * d[0] + y * d[1] + z * d[2];
        const hi = k * 2;
        if (s > best[hi]) {
          best[hi] = s;
          points[k * 6] = x;
          points[k * 6 + 1] = y;
          points[k * 6 + 2] = z;
        }
        if (s < best[hi + 1]) {
          best[hi + 1] = s;
          points[k * 6 + 3] = x;
          points[k * 6 + 4] = y;
          points[k * 6 + 5] = z;
        }
      }
    }
  };
  const node = new Float32Array(16);
  const delta = new Float64Array(16);
  for (const clip of rig.clips) {
    for (const t of sampleTimes(clip, cap)) {
      pose.evaluate(clip, t);
      for (const p of moving) {
        const d = p.deform!;
        const n = d.positions.length / 3;
        const step = Math.max(1, Math.ceil(n / VERTICES));
        const positions = new Float32Array(Math.ceil(n / step) * 3);
        const joints = d.skin !== null ? pose.jointMatrices(d.skin) : null;
        deformVertices(d, pose.morphWeights(d.node, d.weights), pose.nodeMatrix(d.node, node), joints, { positions }, step);
        fold(positions);
      }
      for (const l of movingLines) {
        mat4.multiply(delta, pose.world(l.node!), rest.get(l.node!)!);
        const n = l.positions.length / 3;
        const step = Math.max(1, Math.ceil(n / VERTICES));
        const positions = new Float32Array(Math.ceil(n / step) * 3);
        for (let v = 0, o = 0; v < n; v += step, o += 3) {
          const x = l.positions[v * 3], y = l.positions[v * 3 + 1], z = l.positions[v * 3 + 2];
          positions[o] = delta[0] * x + delta[4] * y + delta[8] * z + delta[12];
          positions[o + 1] = delta[1] * x + delta[5] * y + delta[9] * z + delta[13];
          positions[o + 2] = delta[2] * x + delta[6] * y + delta[10] * z + delta[14];
        }
        fold(positions);
      }
    }
  }
  return best[0] === -Infinity ? [] : [Float32Array.from(points)];
}
