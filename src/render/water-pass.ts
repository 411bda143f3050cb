// The water study's height pass: renders (height, normal) of every grid vertex into an RGBA32F
// texture, once per frame, which the mesh vertex shader fetches. One fBm evaluation per vertex,
// whatever the vertex cache does (SwiftShader re-shades shared vertices often: 737 ms per frame
// for the 512² grid with the noise in the vertex shader, against a fraction of that here).

import { ShaderError } from '../gl/program';
import { WATER_PASS_PARAMS, type Params } from '../params/schema';
import { paramDefines, uploadFrameUniforms, type FrameUniform } from './uniforms';
import type { ProgramCache } from './program-cache';

export const WATER_VS = 'entry/fullscreen.vert.glsl';
export const WATER_FS = 'entry/water-height.frag.glsl';

export interface WaterGrid {
  resolution: number; // quads per side; the map has resolution + 1 texels per side
  spacing: number;
  halfSize: number;
}

export class WaterPass {
  private texture: WebGLTexture | null = null;
  private fbo: WebGLFramebuffer | null = null;
  private size = 0;
  /** Inputs of the map on the GPU: a still water (paused, camera moving) is not recomputed. */
  private key = '';

  constructor(
    private gl: WebGL2RenderingContext,
    private programs: ProgramCache,
  ) {}

  /** Renders the map for `grid` under `params` at `time` (`uniforms`: the frame's converted schema uniforms); the texture, or a ShaderError. */
  update(grid: WaterGrid, params: Readonly<Params>, time: number, uniforms: readonly FrameUniform[]): WebGLTexture | ShaderError {
    const gl = this.gl;
    if (!gl.getExtension('EXT_color_buffer_float')) {
      return new ShaderError('the water study needs EXT_color_buffer_float (float render targets), which this GPU lacks');
    }
    const d = paramDefines(params);
    const program = this.programs.get(WATER_VS, WATER_FS, { NOISE_OCTAVES: d.NOISE_OCTAVES, WATER_NORMALS: d.WATER_NORMALS });
    if (program instanceof ShaderError) return program;
    // Read the caller's framebuffer first (a screenshot's off-screen one): ensureTarget binds ours.
    const previous = gl.getParameter(gl.FRAMEBUFFER_BINDING) as WebGLFramebuffer | null;
    this.ensureTarget(grid.resolution + 1);
    gl.bindFramebuffer(gl.FRAMEBUFFER, previous);
    const key = [time, grid.resolution, ...WATER_PASS_PARAMS.map((id) => String(params[id]))].join('|');
    if (key === this.key) return this.texture!;
    this.key = key;

    const viewport = gl.getParameter(gl.VIEWPORT) as Int32Array;
    gl.bindFramebuffer(gl.FRAMEBUFFER, this.fbo);
    gl.viewport(0, 0, this.size, this.size);
    gl.disable(gl.DEPTH_TEST);
    gl.disable(gl.BLEND);
    gl.useProgram(program.handle);
    uploadFrameUniforms(gl, program, uniforms);
    gl.uniform1f(program.location('u_time'), time);
    gl.uniform1f(program.location('u_gridSpacing'), grid.spacing);
    gl.uniform1f(program.location('u_gridHalfSize'), grid.halfSize);
    gl.bindVertexArray(null);
    gl.drawArrays(gl.TRIANGLES, 0, 3);
    gl.bindFramebuffer(gl.FRAMEBUFFER, previous);
    gl.viewport(viewport[0], viewport[1], viewport[2], viewport[3]);
    gl.enable(gl.DEPTH_TEST);
    return this.texture!;
  }

  private ensureTarget(size: number): void {
    if (this.size === size && this.texture) return;
    const gl = this.gl;
    this.dispose();
    this.texture = gl.createTexture();
    gl.bindTexture(gl.TEXTURE_2D, this.texture);
    gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA32F, size, size);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
    this.fbo = gl.createFramebuffer();
    gl.bindFramebuffer(gl.FRAMEBUFFER, this.fbo);
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, this.texture, 0);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    this.size = size;
  }

  dispose(): void {
    this.gl.deleteTexture(this.texture);
    this.gl.deleteFramebuffer(this.fbo);
    this.texture = null;
    this.fbo = null;
    this.size = 0;
    this.key = '';
  }
}
