// Reads what moves in a document: the node tree with each node's default transform, the skins
// (joints and inverse bind matrices) and the animation clips (channels as float keyframes),
// and which nodes an animation actually moves, so the mesh builder knows which primitives need
// their deformation data (static ones are baked once, as before).

import type { Document, Node } from '@gltf-transform/core';
import type { AnimationClip, RigDesc, RigNode, SkinDesc } from './asset';
import type { ChannelData, ChannelPath, Interpolation } from '../anim/sampler';
import { clipDuration } from '../anim/sampler';
import { accessorFloats as floats } from './accessor-floats';
import { Pose } from '../anim/pose';

export interface RigInput {
  rig: RigDesc;
  /** Index of each node in rig.nodes. */
  index: Map<Node, number>;
  /** Nodes whose world matrix some clip changes: the targets of TRS channels and their descendants. */
  movingNodes: Set<number>;
  /** Nodes whose morph weights some clip sets. */
  morphNodes: Set<number>;
}

const PATHS = new Set<string>(['translation', 'rotation', 'scale', 'weights']);
const INTERPOLATIONS = new Set<string>(['STEP', 'LINEAR', 'CUBICSPLINE']);

/** The rig of the document, or null when it has neither animations nor skins. */
export function readRig(doc: Document, warnings: string[]): RigInput | null {
  const root = doc.getRoot();
  if (root.listAnimations().length === 0 && root.listSkins().length === 0) return null;
  const nodes = root.listNodes();
  const index = new Map(nodes.map((n, i) => [n, i] as const));
  const rigNodes: RigNode[] = nodes.map((n) => ({
    name: n.getName(),
    parent: -1,
    translation: [...n.getTranslation()] as RigNode['translation'],
    rotation: [...n.getRotation()] as RigNode['rotation'],
    scale: [...n.getScale()] as RigNode['scale'],
  }));
  nodes.forEach((n, i) => {
    for (const c of n.listChildren()) rigNodes[index.get(c)!].parent = i;
  });

  const skins: SkinDesc[] = root.listSkins().map((s, k) => {
    const joints = s.listJoints().map((j) => index.get(j)!);
    const ibm = s.getInverseBindMatrices();
    const inverseBind = new Float32Array(joints.length * 16);
    for (let j = 0; j < joints.length; j++) inverseBind.set([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1], j * 16);
    if (ibm) {
      const data = floats(ibm);
      if (data.length >= joints.length * 16) inverseBind.set(data.subarray(0, joints.length * 16));
      else warnings.push(`Skin ${s.getName() ? `"${s.getName()}"` : k} has fewer inverse bind matrices than joints; identity used.`);
    }
    return { name: s.getName(), joints, inverseBind };
  });

  const movingTargets = new Set<number>();
  const morphNodes = new Set<number>();
  let skipped = 0;
  const clips: AnimationClip[] = root.listAnimations().map((a, k) => {
    const channels: ChannelData[] = [];
    for (const ch of a.listChannels()) {
      const node = ch.getTargetNode();
      const path = ch.getTargetPath();
      const sampler = ch.getSampler();
      const input = sampler?.getInput();
      const output = sampler?.getOutput();
      const interpolation = sampler?.getInterpolation() ?? 'LINEAR';
      if (!node || !path || !PATHS.has(path) || !input || !output || !INTERPOLATIONS.has(interpolation) || input.getCount() === 0) {
        skipped++;
        continue;
      }
      const times = floats(input);
      const values = floats(output);
      const keys = times.length * (interpolation === 'CUBICSPLINE' ? 3 : 1);
      const stride = path === 'weights' ? Math.floor(values.length / keys) : path === 'rotation' ? 4 : 3;
      if (stride < 1 || values.length < keys * stride || !increasing(times)) {
        skipped++;
        continue;
      }
      const n = index.get(node)!;
      channels.push({ node: n, path: path as ChannelPath, interpolation: interpolation as Interpolation, input: times, output: values, stride });
      if (path === 'weights') morphNodes.add(n);
      else movingTargets.add(n);
    }
    return { name: a.getName() || `Animation ${k + 1}`, duration: clipDuration(channels), channels };
  });
  if (skipped) warnings.push(`${skipped} animation channel${skipped === 1 ? '' : 's'} skipped (no target, an unsupported path, or bad keyframes).`);

  // Descendants of a moving node move with it.
  const movingNodes = new Set<number>();
  rigNodes.forEach((_, i) => {
    for (let p = i; p >= 0; p = rigNodes[p].parent) {
      if (movingTargets.has(p)) {
        movingNodes.add(i);
        break;
      }
    }
  });
  const rig: RigDesc = { nodes: rigNodes, skins, clips, normalisation: { center: [0, 0, 0], scale: 1 }, rest: null };
  const meshNodes = nodes.flatMap((n, i) => (n.getMesh() && movingNodes.has(i) ? [i] : []));
  rig.rest = restPose(rig, meshNodes);
  if (rig.rest) warnings.push(`The default pose collapses an animated mesh; its rest pose (where the noise lies) is ${clips[0].name} at ${rig.rest.time} s.`);
  return { rig, index, movingNodes, morphNodes };
}

/** Whether a world matrix flattens space (a scale of 0 on some axis), relative to its own size. */
function singular(m: Float64Array): boolean {
  const c = [0, 4, 8].map((k) => Math.hypot(m[k], m[k + 1], m[k + 2]));
  const det = m[0] * (m[5] * m[10] - m[6] * m[9]) - m[4] * (m[1] * m[10] - m[2] * m[9]) + m[8] * (m[1] * m[6] - m[2] * m[5]);
  const size = c[0] * c[1] * c[2];
  return size === 0 || Math.abs(det) < 1e-9 * size || Math.min(...c) < 1e-9 * Math.max(...c);
}

/** Null when no moving mesh is collapsed at the default pose; else the first key time of clip 0 where none is. */
function restPose(rig: RigDesc, meshNodes: number[]): RigDesc['rest'] {
  if (!meshNodes.length || !rig.clips.length) return null;
  const pose = new Pose(rig);
  const collapsed = () => meshNodes.some((n) => singular(pose.world(n)));
  if (!collapsed()) return null;
  const times = [...new Set(rig.clips[0].channels.flatMap((c) => Array.from(c.input)))].sort((a, b) => a - b);
  for (const time of times) {
    pose.evaluate(rig.clips[0], time);
    if (!collapsed()) return { clip: 0, time };
  }
  return null;
}

function increasing(times: Float32Array): boolean {
  for (let i = 0; i < times.length; i++) {
    if (!Number.isFinite(times[i]) || (i > 0 && times[i] <= times[i - 1])) return false;
  }
  return true;
}
