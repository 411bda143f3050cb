// The floor under the model and its contact shadow, owned by the app like the environment.
// The shadow is baked once per model (a depth pass from under the floor, then a separable blur)
// and only drawn per frame: one quad blended over the background. An animated model's shadow is
// baked again whenever its pose changes (the depth pass deforms it like the mesh pass). Context
// loss: the app drops this object with the dead context; a new one bakes again on the next frame.

import { mat4 } from 'gl-matrix';
import { ShaderError } from '../../gl/program';
import type { Params } from '../../params/schema';
import type { GpuModel } from '../gpu-model';
import type { Defines, ProgramCache } from '../program-cache';
import { MESH_VS } from '../renderer';
import { FULLSCREEN_VS } from '../environment/environment-maps';
import { floorPlacement, type FloorPlacement } from './floor-placement';

const DEPTH_FS = 'entry/contact-shadow.frag.glsl';
const BLUR_FS = 'entry/shadow-blur.frag.glsl';
const FLOOR_VS = 'entry/floor.vert.glsl';
const FLOOR_FS = 'entry/floor.frag.glsl';

/** Width of the contact-shadow map: 41 ms to bake at 256² here (masks-ibl.md), sharp enough once blurred. */
export const SHADOW_SIZE = 256;
/** Blur radius in texels of the map, per pass (two passes of each direction). */
const BLUR_RADIUS = 6;
/** Texture unit of the shadow map while the floor draws (after the material's and the environment's). */
const SHADOW_UNIT = 9;

export class Floor {
  private model: GpuModel | null = null;
  /** The pose the shadow was baked for (ModelMotion.poseKey), for an animated model. */
  private pose = '';
  private shadow: WebGLTexture | null = null;
  private placement: FloorPlacement | null = null;
  private error: ShaderError | null = null;
  private lastBakeMs: number | null = null;

  constructor(
    private gl: WebGL2RenderingContext,
    private programs: ProgramCache,
  ) {}

  /** Milliseconds the last bake took (CPU clock, including its compiles); null before the first. */
  get bakeMs(): number | null {
    return this.lastBakeMs;
  }

  /** The placement of the model last prepared (tests, the framing). */
  get current(): FloorPlacement | null {
    return this.placement;
  }

  /** Bakes the contact shadow of `model` in its current pose unless it is baked already; the bake's error, if any. */
  prepare(model: GpuModel): ShaderError | null {
    const pose = model.motion?.poseKey ?? '';
    if (model === this.model && pose === this.pose) return this.error;
    const t0 = performance.now();
    const placement = model === this.model && this.placement ? this.placement : floorPlacement(model.motionBox); // the box GpuModel already measured, with the animation's extent
    this.placement = placement;
    this.model = model;
    this.pose = pose;
    this.disposeShadow();
    const baked = bakeContactShadow(this.gl, this.programs, model, placement);
    if (baked instanceof ShaderError) this.error = baked;
    else {
      this.error = null;
      this.shadow = baked;
    }
    this.lastBakeMs = performance.now() - t0;
    return this.error;
  }

  /** Draws the floor over what is in the colour buffer (after the opaque model); depth is tested, not written. */
  draw(params: Readonly<Params>, viewProjection: mat4): ShaderError | null {
    if (!this.shadow || !this.placement) return null;
    const gl = this.gl;
    const program = this.programs.get(FLOOR_VS, FLOOR_FS, {});
    if (program instanceof ShaderError) return program;
    const f = this.placement;
    gl.useProgram(program.handle);
    gl.uniformMatrix4fv(program.location('u_viewProjection'), false, viewProjection);
    gl.uniform4f(program.location('u_floor'), f.centerX, f.y, f.centerZ, f.halfSize);
    gl.uniform1f(program.location('u_floorShadow'), params.floorShadow);
    gl.activeTexture(gl.TEXTURE0 + SHADOW_UNIT);
    gl.bindTexture(gl.TEXTURE_2D, this.shadow);
    gl.uniform1i(program.location('u_contactShadow'), SHADOW_UNIT);
    gl.enable(gl.BLEND);
    gl.blendFunc(gl.ONE, gl.ONE_MINUS_SRC_ALPHA);
    gl.depthMask(false);
    gl.disable(gl.CULL_FACE); // seen from below too: the camera may orbit under the floor
    gl.bindVertexArray(null);
    gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4);
    gl.depthMask(true);
    gl.disable(gl.BLEND);
    return null;
  }

  private disposeShadow(): void {
    this.gl.deleteTexture(this.shadow);
    this.shadow = null;
  }

  dispose(): void {
    this.disposeShadow();
    this.model = null;
    this.pose = '';
    this.placement = null;
  }
}

/** The blurred contact-shadow map of `model` at `placement` (R channel: opacity 0..1). */
export function bakeContactShadow(
  gl: WebGL2RenderingContext,
  programs: ProgramCache,
  model: GpuModel,
  placement: FloorPlacement,
): WebGLTexture | ShaderError {
  const blurProgram = programs.get(FULLSCREEN_VS, BLUR_FS, {});
  if (blurProgram instanceof ShaderError) return blurProgram;
  // Per primitive: the mesh vertex stage with its deformation (if any), the depth fragment stage.
  const depthPrograms = new Map<GpuModel['primitives'][number], ReturnType<ProgramCache['get']>>();
  for (const prim of model.primitives) {
    const defines: Defines = { ...(prim.deform?.defines ?? {}) };
    if (prim.hasTangents) defines.HAS_TANGENTS = true;
    const p = programs.get(MESH_VS, DEPTH_FS, defines);
    if (p instanceof ShaderError) return p;
    depthPrograms.set(prim, p);
  }
  const camera = contactShadowCamera(placement);
  const identity3 = new Float32Array([1, 0, 0, 0, 1, 0, 0, 0, 1]);

  const previous = gl.getParameter(gl.FRAMEBUFFER_BINDING) as WebGLFramebuffer | null;
  const viewport = gl.getParameter(gl.VIEWPORT) as Int32Array;
  const a = shadowTarget(gl);
  const b = shadowTarget(gl);
  const depth = gl.createRenderbuffer();
  gl.bindRenderbuffer(gl.RENDERBUFFER, depth);
  gl.renderbufferStorage(gl.RENDERBUFFER, gl.DEPTH_COMPONENT16, SHADOW_SIZE, SHADOW_SIZE);
  gl.viewport(0, 0, SHADOW_SIZE, SHADOW_SIZE);

  // 1. depth pass: the part of the model nearest the floor, per texel
  gl.bindFramebuffer(gl.FRAMEBUFFER, a.fbo);
  gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, depth);
  gl.clearColor(0, 0, 0, 0);
  gl.clearDepth(1);
  gl.depthMask(true);
  gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
  gl.enable(gl.DEPTH_TEST);
  gl.depthFunc(gl.LESS);
  gl.disable(gl.CULL_FACE);
  gl.disable(gl.BLEND);
  for (const prim of model.primitives) {
    if (prim.material.desc.alphaMode === 'BLEND') continue; // glass casts no contact shadow worth the name
    const depthProgram = depthPrograms.get(prim) as Exclude<ReturnType<ProgramCache['get']>, ShaderError>;
    gl.useProgram(depthProgram.handle);
    gl.uniformMatrix4fv(depthProgram.location('u_viewProjection'), false, camera);
    gl.uniformMatrix4fv(depthProgram.location('u_model'), false, IDENTITY);
    gl.uniformMatrix3fv(depthProgram.location('u_normalMatrix'), false, identity3);
    gl.uniform4f(depthProgram.location('u_floor'), placement.centerX, placement.y, placement.centerZ, placement.halfSize);
    gl.uniform1f(depthProgram.location('u_shadowHeight'), placement.shadowHeight);
    if (prim.deform && model.motion) model.motion.bind(depthProgram, prim.deform);
    gl.bindVertexArray(prim.geometry.vao);
    gl.drawElements(prim.mode, prim.geometry.count, gl.UNSIGNED_INT, 0);
  }
  gl.bindVertexArray(null);
  gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, null);
  gl.disable(gl.DEPTH_TEST);

  // 2. blur: a → b horizontally, b → a vertically, twice
  gl.useProgram(blurProgram.handle);
  gl.uniform1i(blurProgram.location('u_radius'), BLUR_RADIUS);
  gl.uniform1i(blurProgram.location('u_source'), 0);
  gl.activeTexture(gl.TEXTURE0);
  for (let pass = 0; pass < 2; pass++) {
    for (const [from, to, dir] of [[a, b, [1, 0]], [b, a, [0, 1]]] as const) {
      gl.bindFramebuffer(gl.FRAMEBUFFER, to.fbo);
      gl.bindTexture(gl.TEXTURE_2D, from.texture);
      gl.uniform2f(blurProgram.location('u_direction'), dir[0] / SHADOW_SIZE, dir[1] / SHADOW_SIZE);
      gl.drawArrays(gl.TRIANGLES, 0, 3);
    }
  }

  gl.bindFramebuffer(gl.FRAMEBUFFER, previous);
  gl.viewport(viewport[0], viewport[1], viewport[2], viewport[3]);
  gl.deleteRenderbuffer(depth);
  gl.deleteFramebuffer(a.fbo);
  gl.deleteFramebuffer(b.fbo);
  gl.deleteTexture(b.texture);
  return a.texture;
}

const IDENTITY = mat4.create();

/**
 * The depth pass's camera, below the floor looking up: the floor square maps to clip x/y and the
 * slab from the floor up to shadowHeight to depth −1..1, so the depth test keeps the lowest part.
 */
export function contactShadowCamera(f: FloorPlacement): mat4 {
  const s = 1 / f.halfSize;
  const h = 2 / f.shadowHeight;
  // Column-major: clip = ((x − cx)·s, (z − cz)·s, (y − floorY)·h − 1, 1).
  return mat4.fromValues(s, 0, 0, 0, 0, 0, h, 0, 0, s, 0, 0, -f.centerX * s, -f.centerZ * s, -f.y * h - 1, 1);
}

/** An RGBA8 SHADOW_SIZE² texture with its framebuffer; clamped and linear, so the blur and the floor filter it. */
function shadowTarget(gl: WebGL2RenderingContext): { texture: WebGLTexture; fbo: WebGLFramebuffer } {
  const texture = gl.createTexture()!;
  gl.bindTexture(gl.TEXTURE_2D, texture);
  gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA8, SHADOW_SIZE, SHADOW_SIZE);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.LINEAR);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.LINEAR);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
  const fbo = gl.createFramebuffer()!;
  gl.bindFramebuffer(gl.FRAMEBUFFER, fbo);
  gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, texture, 0);
  return { texture, fbo };
}
