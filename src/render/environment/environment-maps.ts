// Builds the image-based light of one procedural environment on the GPU, no image files:
// the source cube (the radiance of environment/procedural.glsl, with box-filtered mips), the
// prefiltered specular mip chain (GGX with filtered importance sampling), the SH9 irradiance
// (projected on the GPU, nine values read back once) and the split-sum LUT (computed once per
// context). Every pass draws a full-screen triangle into one face / level.

import { ShaderError } from '../../gl/program';
import type { Defines, Program, ProgramCache } from '../program-cache';

export const FULLSCREEN_VS = 'entry/fullscreen.vert.glsl';
export const SOURCE_FS = 'entry/environment-source.frag.glsl';
export const PREFILTER_FS = 'entry/environment-prefilter.frag.glsl';
export const SH_FS = 'entry/environment-sh.frag.glsl';
export const BRDF_LUT_FS = 'entry/brdf-lut.frag.glsl';

/** Face width of the source cube (its level 0). */
export const SOURCE_SIZE = 128;
/** Face width of the prefiltered cube's level 0; its levels halve down to 4 texels. */
export const SPECULAR_SIZE = 128;
export const SPECULAR_LEVELS = 6;
/**
 * GGX samples per texel of prefiltered level `level` (≥ 1): 32 at the first, doubling per level
 * while the texel count quarters, so the rough levels (wide lobes over few texels) stay within
 * 5 % of a 4096-sample reference (tests/unit/math/ibl.test.ts) at a fraction of the cost.
 */
export function prefilterSampleCount(level: number): number {
  return 32 << Math.max(0, level - 1);
}
/** Source level projected on the SH (16² per face: 1536 texels). */
const SH_LEVEL = 3;
export const BRDF_LUT_SIZE = 32;
const BRDF_LUT_SAMPLES = 256;

/** Storage of the prefiltered cube: R11F_G11F_B10F samples markedly faster than RGBA16F on SwiftShader. */
export type SpecularFormat = 'R11F_G11F_B10F' | 'RGBA16F';

export interface EnvironmentMaps {
  /** The prefiltered specular cube: level m holds roughness m / (SPECULAR_LEVELS - 1). */
  specular: WebGLTexture;
  maxLod: number;
  /** 9 RGB SH coefficients of the irradiance / π (cosine lobe applied). */
  sh: Float32Array;
}

/** The split-sum LUT, once per context: (A, B) at (n·v, roughness), RG16F, linear filtering. */
export function buildBrdfLut(gl: WebGL2RenderingContext, programs: ProgramCache): WebGLTexture | ShaderError {
  const program = programs.get(FULLSCREEN_VS, BRDF_LUT_FS, {});
  if (program instanceof ShaderError) return program;
  const tex = texture2d(gl, gl.RG16F, BRDF_LUT_SIZE, BRDF_LUT_SIZE);
  withTarget(gl, () => {
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, tex, 0);
    gl.viewport(0, 0, BRDF_LUT_SIZE, BRDF_LUT_SIZE);
    gl.useProgram(program.handle);
    gl.uniform1f(program.location('u_size'), BRDF_LUT_SIZE);
    gl.uniform1i(program.location('u_sampleCount'), BRDF_LUT_SAMPLES);
    gl.drawArrays(gl.TRIANGLES, 0, 3);
  });
  return tex;
}

/** Renders and prefilters the environment selected by `environmentDefine` (the ENVIRONMENT index). */
export function buildEnvironmentMaps(
  gl: WebGL2RenderingContext,
  programs: ProgramCache,
  environmentDefine: number,
  format: SpecularFormat = 'R11F_G11F_B10F',
): EnvironmentMaps | ShaderError {
  const defines: Defines = { ENVIRONMENT: environmentDefine };
  const sourceProgram = programs.get(FULLSCREEN_VS, SOURCE_FS, defines);
  const prefilterProgram = programs.get(FULLSCREEN_VS, PREFILTER_FS, {});
  const shProgram = programs.get(FULLSCREEN_VS, SH_FS, {});
  for (const p of [sourceProgram, prefilterProgram, shProgram]) if (p instanceof ShaderError) return p;

  const sourceLevels = Math.log2(SOURCE_SIZE) + 1;
  const source = cubeTexture(gl, gl.RGBA16F, SOURCE_SIZE, sourceLevels);
  const specular = cubeTexture(gl, gl[format], SPECULAR_SIZE, SPECULAR_LEVELS);
  const sh = new Float32Array(27);
  withTarget(gl, () => {
    // 1. the procedural radiance into the source's level 0, then its box-filtered mips
    drawFaces(gl, sourceProgram as Program, source, 0, SOURCE_SIZE);
    gl.bindTexture(gl.TEXTURE_CUBE_MAP, source);
    gl.generateMipmap(gl.TEXTURE_CUBE_MAP);

    // 2. the prefiltered levels, reading the source's mips
    const pre = prefilterProgram as Program;
    useWithSource(gl, pre, source);
    gl.uniform1f(pre.location('u_sourceSize'), SOURCE_SIZE);
    for (let level = 0; level < SPECULAR_LEVELS; level++) {
      const size = SPECULAR_SIZE >> level;
      gl.uniform1f(pre.location('u_levelRoughness'), level / (SPECULAR_LEVELS - 1));
      gl.uniform1i(pre.location('u_sampleCount'), prefilterSampleCount(level));
      drawFaces(gl, pre, specular, level, size);
    }

    // 3. the SH9 irradiance: nine fragments, one coefficient each, read back once
    const shTarget = texture2d(gl, gl.RGBA32F, 9, 1);
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, shTarget, 0);
    gl.viewport(0, 0, 9, 1);
    const shp = shProgram as Program;
    useWithSource(gl, shp, source);
    gl.uniform1f(shp.location('u_lod'), SH_LEVEL);
    gl.uniform1i(shp.location('u_size'), SOURCE_SIZE >> SH_LEVEL);
    gl.drawArrays(gl.TRIANGLES, 0, 3);
    const rgba = new Float32Array(36);
    gl.readPixels(0, 0, 9, 1, gl.RGBA, gl.FLOAT, rgba);
    for (let i = 0; i < 9; i++) sh.set(rgba.subarray(i * 4, i * 4 + 3), i * 3);
    gl.deleteTexture(shTarget);
  });
  gl.deleteTexture(source);
  return { specular, maxLod: SPECULAR_LEVELS - 1, sh };
}

/** Makes `program` current with the source cube on unit 0 as its u_source. */
function useWithSource(gl: WebGL2RenderingContext, program: Program, source: WebGLTexture): void {
  gl.useProgram(program.handle);
  gl.activeTexture(gl.TEXTURE0);
  gl.bindTexture(gl.TEXTURE_CUBE_MAP, source);
  gl.uniform1i(program.location('u_source'), 0);
}

/** Draws `program` into the six faces of `cube`'s `level` (width `size`). */
function drawFaces(gl: WebGL2RenderingContext, program: Program, cube: WebGLTexture, level: number, size: number): void {
  gl.useProgram(program.handle);
  gl.viewport(0, 0, size, size);
  gl.uniform1f(program.location('u_size'), size);
  for (let face = 0; face < 6; face++) {
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_CUBE_MAP_POSITIVE_X + face, cube, level);
    gl.uniform1i(program.location('u_face'), face);
    gl.drawArrays(gl.TRIANGLES, 0, 3);
  }
}

/** Runs `draw` with a temporary framebuffer bound and depth/blend off; restores the caller's framebuffer and viewport. */
export function withTarget(gl: WebGL2RenderingContext, draw: () => void): void {
  const previous = gl.getParameter(gl.FRAMEBUFFER_BINDING) as WebGLFramebuffer | null;
  const viewport = gl.getParameter(gl.VIEWPORT) as Int32Array;
  const depth = gl.isEnabled(gl.DEPTH_TEST);
  const fbo = gl.createFramebuffer()!;
  gl.bindFramebuffer(gl.FRAMEBUFFER, fbo);
  gl.disable(gl.DEPTH_TEST);
  gl.disable(gl.BLEND);
  gl.disable(gl.CULL_FACE);
  gl.bindVertexArray(null);
  draw();
  gl.bindFramebuffer(gl.FRAMEBUFFER, previous);
  gl.deleteFramebuffer(fbo);
  gl.viewport(viewport[0], viewport[1], viewport[2], viewport[3]);
  if (depth) gl.enable(gl.DEPTH_TEST);
}

function cubeTexture(gl: WebGL2RenderingContext, format: number, size: number, levels: number): WebGLTexture {
  const tex = gl.createTexture()!;
  gl.bindTexture(gl.TEXTURE_CUBE_MAP, tex);
  gl.texStorage2D(gl.TEXTURE_CUBE_MAP, levels, format, size, size);
  gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_MIN_FILTER, gl.LINEAR_MIPMAP_LINEAR);
  gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_MAG_FILTER, gl.LINEAR);
  for (const wrap of [gl.TEXTURE_WRAP_S, gl.TEXTURE_WRAP_T, gl.TEXTURE_WRAP_R]) gl.texParameteri(gl.TEXTURE_CUBE_MAP, wrap, gl.CLAMP_TO_EDGE);
  return tex;
}

function texture2d(gl: WebGL2RenderingContext, format: number, width: number, height: number): WebGLTexture {
  const tex = gl.createTexture()!;
  gl.bindTexture(gl.TEXTURE_2D, tex);
  gl.texStorage2D(gl.TEXTURE_2D, 1, format, width, height);
  const filter = format === gl.RGBA32F ? gl.NEAREST : gl.LINEAR; // 32-bit float is not filterable in WebGL2
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, filter);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, filter);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
  return tex;
}
