// The scene graph at one moment of one animation clip: every node's local transform (its
// default, overridden by the clip's channels sampled at t), world matrices parent before
// child, the morph weights the clip sets, and the matrices the vertex stage deforms with —
// already multiplied by the normalisation, so deformed vertices land in normalised model space.
// glTF 2.0 §3.7.3 (skins: jointMatrix = world(joint) · inverseBindMatrix) and §3.11 (animations).

import { mat4 } from 'gl-matrix';
import type { AnimationClip, RigDesc } from '../gltf/asset';
import { sampleChannel } from './sampler';

export class Pose {
  /** Local translation, rotation (xyzw), scale per node (3 + 4 + 3 floats). */
  private readonly trs: Float32Array;
  /** World matrices (float64: a float32 product loses millimetres far from the origin), 16 per node. */
  private readonly worlds: Float64Array;
  /** Morph weights a channel set this time, per node (absent: the mesh's defaults). */
  private readonly weights = new Map<number, Float32Array>();
  /** Nodes in an order that visits every parent before its children. */
  private readonly order: number[];
  private readonly normalise = mat4.create() as Float32Array;
  private readonly scratch = new Float64Array(16);
  private readonly value = new Float32Array(64);

  constructor(readonly rig: RigDesc) {
    const n = rig.nodes.length;
    this.trs = new Float32Array(n * 10);
    this.worlds = new Float64Array(n * 16);
    this.order = parentFirstOrder(rig);
    const { center, scale } = rig.normalisation;
    // normalised = (world − center) · scale
    mat4.fromScaling(this.normalise, [scale, scale, scale]);
    mat4.translate(this.normalise, this.normalise, [-center[0], -center[1], -center[2]]);
    this.evaluate(null, 0);
  }

  /** Poses the graph at t seconds of the clip (null: the rest pose, RigDesc.rest). */
  evaluate(clip: AnimationClip | null, t: number): void {
    const { nodes, rest } = this.rig;
    if (!clip && rest) {
      clip = this.rig.clips[rest.clip] ?? null;
      t = rest.time;
    }
    for (let i = 0; i < nodes.length; i++) {
      const nd = nodes[i];
      this.trs.set(nd.translation, i * 10);
      this.trs.set(nd.rotation, i * 10 + 3);
      this.trs.set(nd.scale, i * 10 + 7);
    }
    this.weights.clear();
    if (clip) {
      for (const c of clip.channels) {
        if (c.node < 0 || c.node >= nodes.length) continue;
        const out = c.stride <= this.value.length ? this.value : new Float32Array(c.stride);
        sampleChannel(c, t, out);
        if (c.path === 'weights') this.weights.set(c.node, out.slice(0, c.stride));
        else this.trs.set(out.subarray(0, c.path === 'rotation' ? 4 : 3), c.node * 10 + (c.path === 'translation' ? 0 : c.path === 'rotation' ? 3 : 7));
      }
    }
    const local = this.scratch;
    for (const i of this.order) {
      const nd = nodes[i];
      const o = i * 10;
      mat4.fromRotationTranslationScale(
        local,
        [this.trs[o + 3], this.trs[o + 4], this.trs[o + 5], this.trs[o + 6]],
        [this.trs[o], this.trs[o + 1], this.trs[o + 2]],
        [this.trs[o + 7], this.trs[o + 8], this.trs[o + 9]],
      );
      const world = this.worlds.subarray(i * 16, i * 16 + 16);
      if (nd.parent < 0) world.set(local);
      else mat4.multiply(world, this.worlds.subarray(nd.parent * 16, nd.parent * 16 + 16), local);
    }
  }

  /** The node's world matrix (model units), a view into the pose. */
  world(node: number): Float64Array {
    return this.worlds.subarray(node * 16, node * 16 + 16);
  }

  /** Morph weights of the node this time: the clip's, else `defaults`. */
  morphWeights(node: number, defaults: readonly number[]): ArrayLike<number> {
    return this.weights.get(node) ?? defaults;
  }

  /** normalise · world(node): takes the mesh's local positions to normalised model space. */
  nodeMatrix(node: number, out: Float32Array = new Float32Array(16)): Float32Array {
    return mat4.multiply(out, this.normalise, this.world(node) as unknown as Float32Array) as Float32Array;
  }

  /** normalise · world(joint) · inverseBind, 16 floats per joint of the skin. */
  jointMatrices(skin: number, out?: Float32Array): Float32Array {
    const s = this.rig.skins[skin];
    const result = out ?? new Float32Array(s.joints.length * 16);
    const m = this.scratch;
    s.joints.forEach((joint, j) => {
      mat4.multiply(m, this.world(joint), s.inverseBind.subarray(j * 16, j * 16 + 16) as unknown as Float64Array);
      mat4.multiply(result.subarray(j * 16, j * 16 + 16), this.normalise, m as unknown as Float32Array);
    });
    return result;
  }
}

function parentFirstOrder(rig: RigDesc): number[] {
  const children: number[][] = rig.nodes.map(() => []);
  const roots: number[] = [];
  rig.nodes.forEach((n, i) => (n.parent >= 0 ? children[n.parent].push(i) : roots.push(i)));
  const order: number[] = [];
  const stack = roots.reverse();
  while (stack.length) {
    const i = stack.pop()!;
    order.push(i);
    for (let k = children[i].length - 1; k >= 0; k--) stack.push(children[i][k]);
  }
  return order;
}
