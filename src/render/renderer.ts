// Draws one frame of the current model: picks the shader variant per primitive, uploads the
// schema uniforms and the material, and draws opaque then blended primitives (back to front).
// Knows nothing of the DOM beyond the GL context.

import { mat3, mat4, vec3 } from 'gl-matrix';
import type { OrbitCamera } from '../scene/camera';
import { str, type Params } from '../params/schema';
import { ShaderError } from '../gl/program';
import { ProgramCache, Program, type Defines } from './program-cache';
import type { GpuMaterial, GpuModel, GpuPrimitive, GpuTexture } from './gpu-model';
import { hexToSrgb, paramDefines, uploadParamUniforms } from './uniforms';
import { SHADER_SOURCES } from './shader-sources';
import { withDerivedDefines } from './procedural-defines';
import { WaterPass, type WaterGrid } from './water-pass';

export const MESH_VS = 'entry/mesh.vert.glsl';
export const MESH_FS = 'entry/mesh.frag.glsl';

const ALPHA_MODES = { OPAQUE: 0, MASK: 1, BLEND: 2 } as const;
/** Texture unit of the water height map (units 0–4 are the glTF material's). */
const WATER_MAP_UNIT = 5;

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

export interface FrameStats {
  drawCalls: number;
  triangles: number;
}

/** Extra defines a caller adds for every primitive (the benchmark's presets use it). */
export type DefineHook = (params: Readonly<Params>) => Defines;

export class Renderer {
  readonly programs: ProgramCache;
  /** Last shader compile error, shown in the page; the previous variant keeps drawing. */
  shaderError: string | null = null;
  extraDefines: DefineHook | null = null;
  /** Seconds on the animation clock (u_time). */
  time = 0;
  /** Clear to transparent black (bg=transparent embeds: the host page shows through). */
  transparent = false;
  /** The water study's grid while it is drawn (its height map is rendered each frame). */
  waterGrid: WaterGrid | null = null;
  private waterPass: WaterPass;
  private waterMap: WebGLTexture | null = null;
  private lastGood = new Map<GpuPrimitive, Program>();
  private model = mat4.create();
  private normalMatrix = mat3.create();
  private view = mat4.create();
  private projection = mat4.create();
  private viewProjection = mat4.create();
  private eye = vec3.create();

  constructor(private gl: WebGL2RenderingContext) {
    this.programs = new ProgramCache(gl, SHADER_SOURCES);
    this.waterPass = new WaterPass(gl, this.programs);
  }

  /** Defines for one primitive under the current parameters. */
  variant(prim: GpuPrimitive, params: Readonly<Params>): Defines {
    const m = prim.material;
    const d: Defines = { ...paramDefines(params), ...(this.extraDefines?.(params) ?? {}) };
    if (prim.hasUv0) d.HAS_UV0 = true;
    if (prim.hasUv1) d.HAS_UV1 = true;
    if (prim.hasTangents) d.HAS_TANGENTS = true;
    if (prim.hasColors) d.HAS_COLOR_0 = true;
    for (const { define: name, texture: tex } of materialTextures(m)) {
      if (!tex) continue;
      d[`HAS_${name}_MAP`] = true;
      d[`${name}_UV`] = tex.texCoord === 1 && prim.hasUv1 ? 1 : 0;
    }
    d.ALPHA_MODE = ALPHA_MODES[m.desc.alphaMode];
    if (m.desc.doubleSided) d.DOUBLE_SIDED = true;
    return withDerivedDefines(d);
  }

  /** Compiles every variant the model needs now, so the first frame does not stall later. */
  warmUp(model: GpuModel, params: Readonly<Params>): void {
    for (const prim of model.primitives) this.programFor(prim, params);
  }

  render(model: GpuModel | null, camera: OrbitCamera, params: Readonly<Params>, width: number, height: number): FrameStats {
    const gl = this.gl;
    gl.viewport(0, 0, width, height);
    const bg = hexToSrgb(str(params, 'background'));
    if (this.transparent) gl.clearColor(0, 0, 0, 0);
    else gl.clearColor(bg[0], bg[1], bg[2], 1);
    gl.depthMask(true);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    const stats: FrameStats = { drawCalls: 0, triangles: 0 };
    if (!model) return stats;
    this.waterMap = null;
    if (this.waterGrid && params.study === 'water') {
      const map = this.waterPass.update(this.waterGrid, params, this.time);
      if (map instanceof ShaderError) this.shaderError = map.message;
      else this.waterMap = map;
    }

    camera.view(this.view);
    camera.projection(width / Math.max(1, height), this.projection);
    mat4.multiply(this.viewProjection, this.projection, this.view);
    camera.eye(this.eye);
    mat3.normalFromMat4(this.normalMatrix, this.model);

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
    for (const prim of opaque) this.draw(prim, params, stats);
    if (blended.length) {
      gl.enable(gl.BLEND);
      gl.blendFunc(gl.ONE, gl.ONE_MINUS_SRC_ALPHA); // the shader writes premultiplied colour
      gl.depthMask(false);
      for (const { prim } of blended) this.draw(prim, params, stats);
      gl.depthMask(true);
      gl.disable(gl.BLEND);
    }
    gl.bindVertexArray(null);
    return stats;
  }

  private programFor(prim: GpuPrimitive, params: Readonly<Params>): Program | null {
    const p = this.programs.get(MESH_VS, MESH_FS, this.variant(prim, params));
    if (p instanceof ShaderError) {
      this.shaderError = p.message;
      return this.lastGood.get(prim) ?? null;
    }
    this.lastGood.set(prim, p);
    return p;
  }

  private draw(prim: GpuPrimitive, params: Readonly<Params>, stats: FrameStats): void {
    const gl = this.gl;
    const program = this.programFor(prim, params);
    if (!program) return;
    gl.useProgram(program.handle);
    gl.uniformMatrix4fv(program.location('u_model'), false, this.model);
    gl.uniformMatrix3fv(program.location('u_normalMatrix'), false, this.normalMatrix);
    gl.uniformMatrix4fv(program.location('u_viewProjection'), false, this.viewProjection);
    gl.uniform3fv(program.location('u_cameraPosition'), this.eye);
    gl.uniform1f(program.location('u_time'), this.time);
    if (this.waterGrid && this.waterMap) {
      gl.activeTexture(gl.TEXTURE0 + WATER_MAP_UNIT);
      gl.bindTexture(gl.TEXTURE_2D, this.waterMap);
      gl.uniform1i(program.location('u_waterHeightMap'), WATER_MAP_UNIT);
      gl.uniform1f(program.location('u_gridSpacing'), this.waterGrid.spacing);
      gl.uniform1f(program.location('u_gridHalfSize'), this.waterGrid.halfSize);
    }
    uploadParamUniforms(gl, program, params);
    this.uploadMaterial(program, prim);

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
    this.waterPass.dispose();
    this.programs.dispose();
    this.lastGood.clear();
  }
}
