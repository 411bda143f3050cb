// Where an animated model goes: positions sampled over every clip (a subset of each moving
// primitive's vertices at evenly spaced times), so the normalisation and the camera's framing
// hold the whole motion, not only the rest pose. glTF gives no animated bounds of its own.

import { mat4 } from 'gl-matrix';
import type { LineSetDesc, PrimitiveDesc, RigDesc } from '../gltf/asset';
import { Pose } from './pose';
import { deformVertices } from './deform';

/** Samples per clip (plus its last key) and vertices per primitive and sample. */
const TIMES = 16;
const VERTICES = 1024;

/** Posed positions (model units, before normalisation) of the moving primitives over every clip. */
export function animatedExtent(rig: RigDesc, primitives: readonly PrimitiveDesc[], lines: readonly LineSetDesc[]): Float32Array[] {
  const moving = primitives.filter((p) => p.deform);
  const movingLines = lines.filter((l) => l.node !== undefined);
  if (!rig.clips.length || (!moving.length && !movingLines.length)) return [];
  const pose = new Pose(rig); // normalisation is still the identity here: model units
  const rest = new Map<number, Float64Array>();
  for (const l of movingLines) rest.set(l.node!, mat4.invert(new Float64Array(16), pose.world(l.node!)) as Float64Array);
  const out: Float32Array[] = [];
  const node = new Float32Array(16);
  const delta = new Float64Array(16);
  for (const clip of rig.clips) {
    for (let k = 0; k <= TIMES; k++) {
      pose.evaluate(clip, (clip.duration * k) / TIMES);
      for (const p of moving) {
        const d = p.deform!;
        const n = d.positions.length / 3;
        const step = Math.max(1, Math.ceil(n / VERTICES));
        const positions = new Float32Array(Math.ceil(n / step) * 3);
        const joints = d.skin !== null ? pose.jointMatrices(d.skin) : null;
        deformVertices(d, pose.morphWeights(d.node, d.weights), pose.nodeMatrix(d.node, node), joints, { positions }, step);
        out.push(positions);
      }
      for (const l of movingLines) {
        const inv = rest.get(l.node!);
        if (!inv) continue;
        mat4.multiply(delta, pose.world(l.node!), inv);
        const n = l.positions.length / 3;
        const step = Math.max(1, Math.ceil(n / VERTICES));
        const positions = new Float32Array(Math.ceil(n / step) * 3);
        for (let v = 0, o = 0; v < n; v += step, o += 3) {
          const x = l.positions[v * 3], y = l.positions[v * 3 + 1], z = l.positions[v * 3 + 2];
          positions[o] = delta[0] * x + delta[4] * y + delta[8] * z + delta[12];
          positions[o + 1] = delta[1] * x + delta[5] * y + delta[9] * z + delta[13];
          positions[o + 2] = delta[2] * x + delta[6] * y + delta[10] * z + delta[14];
        }
        out.push(positions);
      }
    }
  }
  return out.map((a) => (a.every(Number.isFinite) ? a : a.filter(Number.isFinite)));
}
