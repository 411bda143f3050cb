// Draws one frame from a Frame description (model, camera, parameters, time, the study's scene,
// transparency): computes the frame's defines once, picks each primitive's shader variant,
// uploads the frame's uniforms once per program and the material per primitive, and draws
// opaque then blended primitives (back to front). Knows nothing of the DOM beyond the GL context.

import { mat3, mat4, vec3 } from 'gl-matrix';
import type { OrbitCamera } from '../scene/camera';
import { num, str, type Params } from '../params/schema';
import { ShaderError } from '../gl/program';
import { ProgramCache, Program, type Defines } from './program-cache';
import type { GpuMaterial, GpuModel, GpuPrimitive, GpuTexture } from './gpu-model';
import type { ModelMotion } from './deform/model-motion';
import { frameUniforms, hexToSrgb, paramDefines, uploadFrameUniforms, type FrameUniform } from './uniforms';
import { SHADER_SOURCES } from './shader-sources';
import { withDerivedDefines } from './procedural-defines';
import { variantKey } from './include';
import { ALPHA_MODES, ENUM_CONSTANTS } from './enum-defines';
import type { StudyScene } from './water-scene';
import type { Environment } from './environment/environment';
import type { Floor } from './floor/floor';
import { shadingReadsVertexAo, type ModelVertexAo, type VertexAoMap } from './masks/model-ao';
import { bindNoiseVolumeUnit, type NoiseVolume } from './noise-volume/noise-volume';
import { tileCellsFor } from './noise-volume/tiled-noise';
import { drawLineSets } from './line-pass';
import { userHeightChunks, userHeightDefines } from './user-height';

export const MESH_VS = 'entry/mesh.vert.glsl';
export const MESH_FS = 'entry/mesh.frag.glsl';
/** Texture unit of a primitive's vertex AO map (vertex stage; the material uses 0–4, the scene 5–7). */
const VERTEX_AO_UNIT = 8;


/** The glTF material's texture slots: their #define stem, uniform stem and texture unit (index). */
function materialTextures(m: GpuMaterial): { define: string; uniform: string; texture: GpuTexture | null }[] {
  return [
    { define: 'BASECOLOR', uniform: 'baseColor', texture: m.baseColor },
    { define: 'METALLIC_ROUGHNESS', uniform: 'metallicRoughness', texture: m.metallicRoughness },
    { define: 'NORMAL', uniform: 'normal', texture: m.normal },
    { define: 'OCCLUSION', uniform: 'occlusion', texture: m.occlusion },
    { define: 'EMISSIVE', uniform: 'emissive', texture: m.emissive },
  ];
}

/** Everything one frame depends on. The renderer keeps no scene state between frames, so a
 *  restored context redraws from the same description. */
export interface Frame {
  model: GpuModel | null;
  camera: OrbitCamera;
  params: Readonly<Params>;
  /** Seconds on the animation clock (u_time). */
  time: number;
  /** A nature study's own scene (the water grid), drawn instead of the model. */
  scene: StudyScene | null;
  /** The environment light (image-based light, background), or null under environment=none. */
  environment: Environment | null;
  /** The floor with the model's contact shadow, or null when it is off (or a study's scene is drawn). */
  floor: Floor | null;
  /** The model's per-vertex AO maps (render/masks), bound per primitive under HAS_VERTEX_AO when the
   *  shading reads them (shadingReadsVertexAo); absent: none. */
  vertexAo?: ModelVertexAo | null;
  /** The fast noise's tiled volume, read under noiseQuality = fast; absent or failed: the exact noise. */
  noiseVolume?: NoiseVolume | null;
  /** The live height function's source (render/user-height.ts) in place of the bump's fractal; absent or null: the built-in. */
  userHeight?: string | null;
  /** Clear to transparent black (bg=transparent embeds: the host page shows through). */
  transparent: boolean;
  width: number;
  height: number;
  /** Draw only into this rectangle (GL pixels from the bottom left; the split view's halves): the
   *  camera and viewport stay those of the whole frame. Absent: the whole frame. */
  scissor?: readonly [number, number, number, number];
}

export interface FrameStats {
  drawCalls: number;
  triangles: number;
  /** The compile error of a variant this frame needed, or null when every variant compiled. */
  shaderError: string | null;
}

/**
 * A read-back pass over the frame's mesh (the pixel inspector, src/inspect/): the same variants
 * with extra defines, drawn into a small target whose origin is the frame's pixel `origin` (the
 * viewport is shifted, so the fragments are the frame's own, derivatives included). `draws` says
 * what: 'opaque' (the default) the opaque triangles only, no background, floor, point and line
 * sets or blended primitives; 'blended' the blended triangles without blending, the nearest one
 * winning, hidden by the opaque ones (drawn first into depth only); 'behind' the frame as lit on
 * screen minus its blended primitives (background, opaque model, lines, floor): what the glass
 * is blended over.
 */
export interface MeshPass {
  defines: Defines;
  origin: readonly [x: number, y: number];
  draws?: 'opaque' | 'blended' | 'behind';
  /** Sets the pass's own uniforms on each program it draws with. */
  uniforms?: (gl: WebGL2RenderingContext, program: Program) => void;
}

export interface RendererOptions {
  /** Defines added to every mesh variant (the benchmark's presets). */
  extraDefines?: Defines;
}

/** What a frame computes once and every primitive shares. */
interface FrameInputs {
  params: Readonly<Params>;
  defines: Defines;
  /** The schema's uniform values, converted once. */
  uniforms: readonly FrameUniform[];
  /** Key of `defines`: a primitive's program is looked up again only when it changes. */
  definesKey: string;
  time: number;
  scene: StudyScene | null;
  /** The environment whose maps the mesh programs sample (null: the constant ambient term). */
  environment: Environment | null;
  /** The drawn model's bounding sphere in its own units: noise space 'world' maps back to them. */
  bounds: { center: readonly number[]; radius: number };
  /** The drawn model's lowest and highest y (normalised model space): the height mask's ends. */
  heightRange: readonly [number, number];
  vertexAo: ModelVertexAo | null;
  /** The fast noise's volume when this frame reads it. */
  noiseVolume: NoiseVolume | null;
  /** The model's pose (its moving primitives' matrices and textures), or null. */
  motion: ModelMotion | null;
  /** Library chunks this frame's variants replace (the live height function), or undefined. */
  chunks: Readonly<Record<string, string>> | undefined;
  /** Programs whose frame-wide uniforms are already set this frame. */
  uploaded: Set<Program>;
  shaderError: string | null;
  pass: MeshPass | null;
}

export class Renderer {
  readonly programs: ProgramCache;
  /** Per primitive: its program for the frame defines it was last drawn with, and the last one that compiled. */
  private chosen = new WeakMap<GpuPrimitive, { definesKey: string; program: Program | null }>();
  private lastGood = new WeakMap<GpuPrimitive, Program>();
  private model = mat4.create();
  private normalMatrix = mat3.create();
  private view = mat4.create();
  private projection = mat4.create();
  private viewProjection = mat4.create();
  private eye = vec3.create();

  constructor(
    private gl: WebGL2RenderingContext,
    private options: RendererOptions = {},
  ) {
    this.programs = new ProgramCache(gl, SHADER_SOURCES);
  }

  /** Defines for one primitive under the frame's defines (the bake's: in its rest pose, in texture space). */
  private variant(prim: GpuPrimitive, frameDefines: Defines, ao: VertexAoMap | null, bake = false): Defines {
    const m = prim.material;
    const d: Defines = { ...frameDefines };
    if (ao) d.HAS_VERTEX_AO = true;
    if (prim.hasUv0) d.HAS_UV0 = true;
    if (prim.hasUv1) d.HAS_UV1 = true;
    if (prim.hasTangents) d.HAS_TANGENTS = true;
    if (prim.hasColors) d.HAS_COLOR_0 = true;
    if (prim.hasMeshMasks) d.HAS_MESH_MASKS = true; // dropped again unless a mask is drawn (procedural-defines.ts)
    if (prim.deform && !bake) Object.assign(d, prim.deform.defines);
    if (bake) d.BAKE = true;
    for (const { define: name, texture: tex } of materialTextures(m)) {
      if (!tex) continue;
      d[`HAS_${name}_MAP`] = true;
      d[`${name}_UV`] = tex.texCoord === 1 && prim.hasUv1 ? 1 : 0;
    }
    d.ALPHA_MODE = ALPHA_MODES[m.desc.alphaMode];
    if (m.desc.doubleSided) d.DOUBLE_SIDED = true;
    return withDerivedDefines(d);
  }

  private frameInputs(
    params: Readonly<Params>,
    time: number,
    scene: StudyScene | null,
    model: GpuModel | null,
    environment: Environment | null,
    uniforms: readonly FrameUniform[] = frameUniforms(params),
    vertexAo: ModelVertexAo | null = null,
    noiseVolume: NoiseVolume | null = null,
    pass: MeshPass | null = null,
    userHeight: string | null = null,
  ): FrameInputs {
    const defines = { ...paramDefines(params), ...this.options.extraDefines, ...userHeightDefines(userHeight), ...pass?.defines };
    // No maps (none, not built, or failed): the constant ambient term.
    if (!environment) defines.ENVIRONMENT = ENUM_CONSTANTS.ENVIRONMENT_NONE;
    // No volume (exact asked for, or its bake failed): the computed noise.
    if (!noiseVolume) defines.NOISE_QUALITY = ENUM_CONSTANTS.NOISE_QUALITY_EXACT;
    const b = model?.asset.bounds;
    // A model collapsed to a point was only centred, not scaled (gltf/normalise.ts).
    const bounds = { center: b?.center ?? [0, 0, 0], radius: b && b.radius > 0 ? b.radius : 1 };
    const heightRange = model?.heightRange ?? [-1, 1];
    if (!shadingReadsVertexAo(params)) vertexAo = null;
    return { params, defines, uniforms, definesKey: variantKey('', '', defines), time, scene, environment, bounds, heightRange, vertexAo, noiseVolume, motion: model?.motion ?? null, chunks: userHeightChunks(userHeight), uploaded: new Set(), shaderError: null, pass };
  }

  /** Compiles every variant the model needs now, so the first frame does not stall later. */
  warmUp(model: GpuModel, params: Readonly<Params>, environment: Environment | null = null, vertexAo: ModelVertexAo | null = null, noiseVolume: NoiseVolume | null = null, userHeight: string | null = null): void {
    const volume = this.prepareNoiseVolume(noiseVolume, params, model).volume;
    const inputs = this.frameInputs(params, 0, null, model, environment?.prepare(params).ready ? environment : null, undefined, vertexAo, volume, null, userHeight);
    for (const prim of model.primitives) this.programFor(prim, inputs);
  }

  /**
   * Compiles the live height function `source` into the variant the model's first primitive
   * draws now (with the bump forced on when no procedural layer is), so its errors are known
   * before it replaces the height on screen. Null when it compiles.
   */
  checkUserHeight(source: string, model: GpuModel | null, params: Readonly<Params>, environment: Environment | null = null, noiseVolume: NoiseVolume | null = null): ShaderError | null {
    const volume = this.prepareNoiseVolume(noiseVolume, params, model).volume;
    const inputs = this.frameInputs(params, 0, null, model, environment?.prepare(params).ready ? environment : null, undefined, null, volume, null, source);
    const prim = model?.primitives[0];
    const defines = (frameDefines: Defines): Defines => (prim ? this.variant(prim, frameDefines, null) : withDerivedDefines({ ...frameDefines, ALPHA_MODE: ALPHA_MODES.OPAQUE }));
    let variant = defines(inputs.defines);
    if (!variant.PROCEDURAL) variant = defines({ ...inputs.defines, BUMP_LAYER: true });
    const p = this.programs.get(MESH_VS, MESH_FS, variant, inputs.chunks);
    return p instanceof ShaderError ? p : null;
  }

  render(frame: Frame, pass: MeshPass | null = null): FrameStats {
    try {
      return this.renderFrame(frame, pass);
    } finally {
      if (frame.scissor) this.gl.disable(this.gl.SCISSOR_TEST);
    }
  }

  /** The scissor of a split frame, on for what reaches the frame's target, off for passes into their own. */
  private clip(frame: Frame, on: boolean): void {
    if (!frame.scissor) return;
    const gl = this.gl;
    if (!on) return gl.disable(gl.SCISSOR_TEST);
    gl.enable(gl.SCISSOR_TEST);
    gl.scissor(frame.scissor[0], frame.scissor[1], frame.scissor[2], frame.scissor[3]);
  }

  private renderFrame(frame: Frame, pass: MeshPass | null): FrameStats {
    const gl = this.gl;
    const { params, camera, width, height } = frame;
    const lighting = frame.environment?.prepare(params); // before the clear: it draws into its own targets
    const floor = frame.floor && frame.model && !frame.scene ? frame.floor : null;
    const floorError = floor?.prepare(frame.model!) ?? null; // bakes into its own targets too
    const environment = lighting?.ready ? frame.environment : null;
    const noise = this.prepareNoiseVolume(frame.noiseVolume ?? null, params, frame.model);
    const draws = pass ? (pass.draws ?? 'opaque') : null;
    const viewport: [number, number, number, number] = [pass ? -pass.origin[0] : 0, pass ? -pass.origin[1] : 0, width, height];
    gl.viewport(...viewport);
    const bg = hexToSrgb(str(params, 'background'));
    if (frame.transparent || (pass && draws !== 'behind')) gl.clearColor(0, 0, 0, 0);
    else gl.clearColor(bg[0], bg[1], bg[2], 1);
    gl.depthMask(true);
    this.clip(frame, true);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    const uniforms = frameUniforms(params); // converted once: the study's passes and every mesh program share it
    this.clip(frame, false);
    const prepared = frame.scene?.prepare(params, frame.time, uniforms);
    this.clip(frame, true);
    const model = prepared ? prepared.model : frame.model;
    // The study's own scene (the water grid) has no AO maps.
    const inputs = this.frameInputs(params, frame.time, frame.scene, model, environment, uniforms, prepared ? null : (frame.vertexAo ?? null), noise.volume, pass, frame.userHeight ?? null);
    inputs.shaderError = prepared?.error?.message ?? lighting?.error?.message ?? floorError?.message ?? noise.error?.message ?? null;
    noise.volume?.bind();
    const stats: FrameStats = { drawCalls: 0, triangles: 0, shaderError: null };
    if (!model) return stats;

    camera.view(this.view);
    camera.projection(width / Math.max(1, height), this.projection);
    mat4.multiply(this.viewProjection, this.projection, this.view);
    camera.eye(this.eye);
    mat3.normalFromMat4(this.normalMatrix, this.model);
    if (environment && params.backgroundMode === 'environment' && !frame.transparent && (!pass || draws === 'behind')) {
      const error = environment.drawBackground(params, this.viewProjection, this.eye, viewport);
      if (error) inputs.shaderError = error.message;
    }

    gl.enable(gl.DEPTH_TEST);
    gl.depthFunc(gl.LEQUAL);
    gl.frontFace(gl.CCW);

    const opaque: GpuPrimitive[] = [];
    const blended: { prim: GpuPrimitive; depth: number }[] = [];
    for (const prim of model.primitives) {
      if (prim.material.desc.alphaMode === 'BLEND') {
        const c = prim.centroid;
        const depth = (c[0] - this.eye[0]) ** 2 + (c[1] - this.eye[1]) ** 2 + (c[2] - this.eye[2]) ** 2;
        blended.push({ prim, depth });
      } else opaque.push(prim);
    }
    blended.sort((a, b) => b.depth - a.depth);

    gl.disable(gl.BLEND);
    if (draws === 'blended') gl.colorMask(false, false, false, false); // the opaque triangles only hide what is behind them
    for (const prim of opaque) this.draw(prim, inputs, stats);
    if (draws === 'blended') {
      gl.colorMask(true, true, true, true);
      gl.depthFunc(gl.LESS);
      for (const { prim } of blended) this.draw(prim, inputs, stats);
      gl.depthFunc(gl.LEQUAL);
    }
    if (pass && draws !== 'behind') {
      gl.bindVertexArray(null);
      stats.shaderError = inputs.shaderError;
      return stats;
    }
    gl.frontFace(gl.CCW); // a mirrored draw may have turned it
    this.drawLines(model, inputs, stats, height, false);
    // The floor after the opaque model (depth-tested against it) and before glass, which it shows through.
    const floorDrawError = floor?.draw(params, this.viewProjection);
    if (floorDrawError) inputs.shaderError = floorDrawError.message;
    if (!pass && (blended.length || model.lines.some((l) => l.material.desc.alphaMode === 'BLEND'))) {
      gl.enable(gl.BLEND);
      gl.blendFunc(gl.ONE, gl.ONE_MINUS_SRC_ALPHA); // the shader writes premultiplied colour
      gl.depthMask(false);
      for (const { prim } of blended) this.draw(prim, inputs, stats);
      gl.frontFace(gl.CCW);
      this.drawLines(model, inputs, stats, height, true);
      gl.depthMask(true);
      gl.disable(gl.BLEND);
    }
    gl.bindVertexArray(null);
    stats.shaderError = inputs.shaderError;
    return stats;
  }

  /**
   * Draws primitives into the bound framebuffer in texture space (BAKE, mesh.frag.glsl's four
   * targets): each through its own variant, with the frame's uniforms and its material, from
   * the corner geometry the bake built for it (unindexed; a_bakeUv, a_sourceVertex). The caller
   * owns the framebuffer, viewport and clear. Returns the first compile error, or null.
   */
  bake(items: readonly { prim: GpuPrimitive; geometry: { vao: WebGLVertexArrayObject; count: number } }[], frame: Pick<Frame, 'model' | 'params' | 'time' | 'vertexAo' | 'noiseVolume' | 'userHeight'>): ShaderError | null {
    const gl = this.gl;
    const noise = this.prepareNoiseVolume(frame.noiseVolume ?? null, frame.params, frame.model);
    if (noise.error) return noise.error;
    const inputs = this.frameInputs(frame.params, frame.time, null, frame.model, null, undefined, frame.vertexAo ?? null, noise.volume, null, frame.userHeight ?? null);
    noise.volume?.bind();
    gl.disable(gl.DEPTH_TEST);
    gl.disable(gl.CULL_FACE);
    gl.disable(gl.BLEND);
    for (const { prim, geometry } of items) {
      const ao = inputs.vertexAo?.mapFor(prim) ?? null;
      const program = this.programs.get(MESH_VS, MESH_FS, this.variant(prim, inputs.defines, ao, true), inputs.chunks);
      if (program instanceof ShaderError) return program;
      gl.useProgram(program.handle);
      this.uploadFrameUniforms(program, inputs);
      this.uploadMaterial(program, prim);
      this.bindVertexAo(program, ao);
      gl.bindVertexArray(geometry.vao);
      gl.drawElements(gl.TRIANGLES, geometry.count, gl.UNSIGNED_INT, 0);
    }
    gl.bindVertexArray(null);
    return null;
  }

  /** The model's point and line sets: the blended ones or the others (render/line-pass.ts). */
  private drawLines(model: GpuModel, inputs: FrameInputs, stats: FrameStats, height: number, blended: boolean): void {
    if (!model.lines.length) return;
    this.gl.disable(this.gl.CULL_FACE);
    const lines = drawLineSets(this.gl, this.programs, model, this.viewProjection, height, blended);
    if (lines.error) inputs.shaderError = lines.error.message;
    stats.drawCalls += lines.drawCalls;
  }

  /** The noise volume this frame reads (baked for the model first): null unless noiseQuality is fast and it baked. */
  private prepareNoiseVolume(volume: NoiseVolume | null, params: Readonly<Params>, model: GpuModel | null): { volume: NoiseVolume | null; error: ShaderError | null } {
    if (!volume || params.noiseQuality === 'exact') return { volume: null, error: null };
    const error = volume.prepare(tileCellsFor(model?.box ?? null, params.noiseSpace));
    return { volume: error ? null : volume, error };
  }

  /** The primitive's program under this frame's defines; on a compile error, its last good one. */
  private programFor(prim: GpuPrimitive, inputs: FrameInputs): Program | null {
    // The primitive's own state is part of its variant: its AO map and its mask data arrive after the first frames.
    const ao = inputs.vertexAo?.mapFor(prim) ?? null;
    const key = `${inputs.definesKey}${ao ? '|ao' : ''}${prim.hasMeshMasks ? '|masks' : ''}${prim.deform ? `|${prim.deform.key}` : ''}`;
    const cached = this.chosen.get(prim);
    if (cached?.definesKey === key && cached.program && !cached.program.deleted) return cached.program;
    const p = this.programs.get(MESH_VS, MESH_FS, this.variant(prim, inputs.defines, ao), inputs.chunks);
    let program: Program | null;
    if (p instanceof ShaderError) {
      inputs.shaderError = p.message;
      const good = this.lastGood.get(prim);
      program = good && !good.deleted ? good : null; // an evicted height source's program is gone
      // Not memoised: the error must be reported by every frame that still asks for this variant.
      return program;
    }
    this.lastGood.set(prim, p);
    this.chosen.set(prim, { definesKey: key, program: p });
    return p;
  }

  /** Uniforms that are the same for every primitive of the frame, once per program. */
  private uploadFrameUniforms(program: Program, inputs: FrameInputs): void {
    if (inputs.uploaded.has(program)) return;
    inputs.uploaded.add(program);
    const gl = this.gl;
    gl.uniformMatrix4fv(program.location('u_model'), false, this.model);
    gl.uniformMatrix3fv(program.location('u_normalMatrix'), false, this.normalMatrix);
    gl.uniformMatrix4fv(program.location('u_viewProjection'), false, this.viewProjection);
    gl.uniform3fv(program.location('u_cameraPosition'), this.eye);
    gl.uniform1f(program.location('u_time'), inputs.time);
    gl.uniform3fv(program.location('u_modelOrigin'), inputs.bounds.center);
    gl.uniform1f(program.location('u_modelRadius'), inputs.bounds.radius);
    gl.uniform2fv(program.location('u_modelHeightRange'), inputs.heightRange);
    inputs.scene?.bind(program);
    inputs.environment?.bind(program);
    bindNoiseVolumeUnit(gl, program);
    inputs.noiseVolume?.uploadOffsets(program, num(inputs.params, 'noiseSeed'));
    uploadFrameUniforms(gl, program, inputs.uniforms);
    inputs.pass?.uniforms?.(gl, program);
  }

  private draw(prim: GpuPrimitive, inputs: FrameInputs, stats: FrameStats): void {
    const gl = this.gl;
    const program = this.programFor(prim, inputs);
    if (!program) return;
    gl.useProgram(program.handle);
    this.uploadFrameUniforms(program, inputs);
    this.uploadMaterial(program, prim);
    this.bindVertexAo(program, inputs.vertexAo?.mapFor(prim) ?? null);
    // A node animated into a mirror image turns its triangles' winding around on screen.
    const mirrored = prim.deform && inputs.motion ? inputs.motion.bind(program, prim.deform) : false;
    gl.frontFace(mirrored ? gl.CW : gl.CCW);

    if (prim.material.desc.doubleSided) gl.disable(gl.CULL_FACE);
    else {
      gl.enable(gl.CULL_FACE);
      gl.cullFace(gl.BACK);
    }
    gl.bindVertexArray(prim.geometry.vao);
    gl.drawElements(prim.mode, prim.geometry.count, gl.UNSIGNED_INT, 0);
    stats.drawCalls++;
    stats.triangles += prim.triangles;
  }

  private bindVertexAo(program: Program, ao: VertexAoMap | null): void {
    if (!ao) return;
    const gl = this.gl;
    gl.activeTexture(gl.TEXTURE0 + VERTEX_AO_UNIT);
    gl.bindTexture(gl.TEXTURE_2D, ao.texture);
    gl.uniform1i(program.location('u_vertexAoMap'), VERTEX_AO_UNIT);
    gl.uniform1i(program.location('u_vertexAoWidth'), ao.width);
  }

  private uploadMaterial(program: Program, prim: GpuPrimitive): void {
    const gl = this.gl;
    const m = prim.material;
    const d = m.desc;
    gl.uniform4fv(program.location('u_baseColorFactor'), d.baseColorFactor);
    gl.uniform1f(program.location('u_metallicFactor'), d.metallicFactor);
    gl.uniform1f(program.location('u_roughnessFactor'), d.roughnessFactor);
    gl.uniform1f(program.location('u_normalScale'), d.normalScale);
    gl.uniform1f(program.location('u_occlusionStrength'), d.occlusionStrength);
    const s = d.emissiveStrength;
    gl.uniform3f(program.location('u_emissive'), d.emissiveFactor[0] * s, d.emissiveFactor[1] * s, d.emissiveFactor[2] * s);
    gl.uniform1f(program.location('u_alphaCutoff'), d.alphaCutoff);
    materialTextures(m).forEach(({ uniform: name, texture: tex }, unit) => {
      if (!tex) return;
      gl.activeTexture(gl.TEXTURE0 + unit);
      gl.bindTexture(gl.TEXTURE_2D, tex.texture);
      gl.uniform1i(program.location(`u_${name}Map`), unit);
      gl.uniformMatrix3fv(program.location(`u_${name}UvTransform`), false, tex.uvTransform);
    });
  }

  dispose(): void {
    this.programs.dispose();
  }
}
