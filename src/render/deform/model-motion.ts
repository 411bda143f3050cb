// The model's animation on the GPU: poses the rig at a clip's local time (anim/pose.ts), uploads
// each skin's joint matrices (four texels per joint, one row each) and hands every moving draw
// its node matrix, morph weights and textures. Owned by GpuModel; the app sets the time.

import { mat4 } from 'gl-matrix';
import type { AnimationClip, RigDesc } from '../../gltf/asset';
import { Pose } from '../../anim/pose';
import type { Program } from '../program-cache';
import { createDataTexture, type GpuDeform } from './deform-data';
import { deformVertices } from '../../anim/deform';
import type { DeformDesc } from '../../gltf/asset';

/** Texture units of the deformation data (vertex stage; the material uses 0–4, the scene 5–7, the vertex AO 8, the noise volume 10). */
const JOINT_UNIT = 11;
const MORPH_UNIT = 12;

export class ModelMotion {
  readonly pose: Pose;
  private jointTextures: WebGLTexture[];
  private jointData: Float32Array[];
  private matrix = new Float32Array(16);
  private weights = new Float32Array(128);
  /** The clip and local time last posed (null clip: the rest pose). */
  private posed: { clip: AnimationClip | null; time: number } = { clip: null, time: 0 };

  constructor(
    private gl: WebGL2RenderingContext,
    readonly rig: RigDesc,
  ) {
    this.pose = new Pose(rig);
    this.jointData = rig.skins.map((s) => new Float32Array(Math.max(1, s.joints.length) * 16));
    this.jointTextures = this.jointData.map((data) => createDataTexture(gl, 4, data.length / 16, null));
    this.upload();
  }

  get clips(): readonly AnimationClip[] {
    return this.rig.clips;
  }

  /** Names the pose last set: what the floor's contact shadow was baked for. */
  get poseKey(): string {
    return `${this.rig.clips.indexOf(this.posed.clip as AnimationClip)}@${this.posed.time}`;
  }

  /** Poses the model at `time` seconds into clip `index` (out of range: the rest pose). */
  setTime(index: number, time: number): void {
    const clip = this.rig.clips[index] ?? null;
    if (clip === this.posed.clip && time === this.posed.time) return;
    this.posed = { clip, time };
    this.pose.evaluate(clip, time);
    this.upload();
  }

  private upload(): void {
    const gl = this.gl;
    this.rig.skins.forEach((_, k) => {
      const data = this.pose.jointMatrices(k, this.jointData[k]);
      gl.bindTexture(gl.TEXTURE_2D, this.jointTextures[k]);
      gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, 0, 4, data.length / 16, gl.RGBA, gl.FLOAT, data);
    });
  }

  /** Rest-pose inverses of the nodes that move point and line sets (normalised space). */
  private restInverse = new Map<number, Float32Array>();
  private lineM = new Float32Array(16);

  /**
   * The rigid motion of a point or line set's node since the rest pose: positions are baked at
   * rest, so (normalise · world(t)) · (normalise · world(rest))⁻¹ moves them (identity if singular).
   */
  lineMatrix(node: number): Float32Array {
    let inv = this.restInverse.get(node);
    if (!inv) {
      const rest = new Pose(this.rig).nodeMatrix(node);
      inv = (mat4.invert(new Float32Array(16), rest) as Float32Array | null) ?? (mat4.create() as Float32Array);
      this.restInverse.set(node, inv);
    }
    return mat4.multiply(this.lineM, this.pose.nodeMatrix(node, this.matrix), inv) as Float32Array;
  }

  /** Where vertex `vertex` of a moving primitive is in the current pose (normalised model space): the CPU mirror of the vertex stage. */
  deformedPosition(d: DeformDesc, vertex: number): [number, number, number] {
    const out = new Float32Array(3);
    const joints = d.skin !== null ? this.pose.jointMatrices(d.skin) : null;
    deformVertices(d, this.pose.morphWeights(d.node, d.weights), this.pose.nodeMatrix(d.node), joints, { positions: out }, d.positions.length, vertex);
    return [out[0], out[1], out[2]];
  }

  /** Sign of each moving node's determinant at rest, where the indices' winding was fixed. */
  private restSign = new Map<number, number>();

  /**
   * Sets one moving draw's uniforms and binds its textures. Returns whether the node's matrix now
   * mirrors relative to the rest pose (a scale animated through 0): its triangles then wind the
   * other way on screen. Skins are not checked.
   */
  bind(program: Program, deform: GpuDeform): boolean {
    const gl = this.gl;
    const d = deform.desc;
    let mirrored = false;
    if (d.skin !== null && d.joints) {
      gl.activeTexture(gl.TEXTURE0 + JOINT_UNIT);
      gl.bindTexture(gl.TEXTURE_2D, this.jointTextures[d.skin]);
      gl.uniform1i(program.location('u_jointMatrices'), JOINT_UNIT);
    } else {
      const m = this.pose.nodeMatrix(d.node, this.matrix);
      gl.uniformMatrix4fv(program.location('u_deformMatrix'), false, m);
      let rest = this.restSign.get(d.node);
      if (rest === undefined) this.restSign.set(d.node, (rest = Math.sign(mat4.determinant(new Pose(this.rig).nodeMatrix(d.node))) || 1));
      mirrored = Math.sign(mat4.determinant(m)) === -rest;
      gl.uniform1f(program.location('u_deformMirror'), mirrored ? -1 : 1);
    }
    const m = deform.morph;
    if (m) {
      const w = this.pose.morphWeights(d.node, d.weights);
      for (let k = 0; k < m.targets; k++) this.weights[k] = w[k] ?? 0;
      gl.uniform1fv(program.location('u_morphWeights'), this.weights, 0, m.targets);
      gl.activeTexture(gl.TEXTURE0 + MORPH_UNIT);
      gl.bindTexture(gl.TEXTURE_2D, m.texture);
      gl.uniform1i(program.location('u_morphTargets'), MORPH_UNIT);
      gl.uniform1i(program.location('u_morphWidth'), m.width);
      gl.uniform1i(program.location('u_morphVertices'), m.vertices);
    }
    return mirrored;
  }

  dispose(): void {
    for (const t of this.jointTextures) this.gl.deleteTexture(t);
    this.jointTextures = [];
  }
}
