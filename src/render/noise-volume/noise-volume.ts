// The fast noise's tiled volume (noiseQuality = fast): periodic classic noise and its gradient,
// baked on the GPU into an RGBA8 3D texture once, at 8 or 16 cells per side (tiled-noise.ts picks
// per model), and bound for the mesh programs that read it (noise/tiled.glsl). Owned by the app
// like the floor: created when the fast noise is first drawn, dropped with a lost context and
// baked again on the next frame.

import { ShaderError } from '../../gl/program';
import type { Program, ProgramCache } from '../program-cache';
import { FULLSCREEN_VS, withTarget } from '../environment/environment-maps';
import { TEXELS_PER_CELL, tileOffsets, type TileCells } from './tiled-noise';

const BAKE_FS = 'entry/noise-volume.frag.glsl';
/** Texture unit of the volume (after the material's 0–4, the scene's 5–7, vertex AO 8 and the floor's shadow 9). */
export const NOISE_VOLUME_UNIT = 10;

export interface NoiseVolumeInfo {
  /** Lattice cells per side (the period). */
  cells: TileCells;
  /** Texels per side. */
  size: number;
  /** Bytes on the GPU. */
  bytes: number;
  /** Milliseconds the bake took (CPU clock, including its compile and a finishing read). */
  bakeMs: number;
}

export class NoiseVolume {
  private texture: WebGLTexture | null = null;
  private baked: NoiseVolumeInfo | null = null;
  private error: ShaderError | null = null;
  private offsets: { seed: number; cells: TileCells; values: Float32Array } | null = null;

  constructor(
    private gl: WebGL2RenderingContext,
    private programs: ProgramCache,
  ) {}

  /** The volume now on the GPU (null before the first bake or after a failed one). */
  get info(): NoiseVolumeInfo | null {
    return this.texture ? this.baked : null;
  }

  /** Bakes the volume with `cells` cells per side unless it is baked already; the bake's error, if any. */
  prepare(cells: TileCells): ShaderError | null {
    if (this.baked?.cells === cells && (this.texture || this.error)) return this.error;
    const t0 = performance.now();
    this.disposeTexture();
    const baked = bakeVolume(this.gl, this.programs, cells);
    const size = cells * TEXELS_PER_CELL;
    if (baked instanceof ShaderError) this.error = baked;
    else {
      this.error = null;
      this.texture = baked;
    }
    this.baked = { cells, size, bytes: size ** 3 * 4, bakeMs: performance.now() - t0 };
    return this.error;
  }

  /** Binds the volume to its unit; every program that declares u_noiseVolume gets that unit (bindUnit). */
  bind(): void {
    const gl = this.gl;
    gl.activeTexture(gl.TEXTURE0 + NOISE_VOLUME_UNIT);
    gl.bindTexture(gl.TEXTURE_3D, this.texture);
  }

  /** Sets a program's u_noiseTileOffsets for `seed` (the volume must be prepared). */
  uploadOffsets(program: Program, seed: number): void {
    const cells = this.baked?.cells;
    if (!cells) return;
    if (this.offsets?.seed !== seed || this.offsets.cells !== cells) this.offsets = { seed, cells, values: tileOffsets(seed, cells) };
    const loc = program.location('u_noiseTileOffsets');
    if (loc) this.gl.uniform3fv(loc, this.offsets.values);
  }

  dispose(): void {
    this.disposeTexture();
  }

  private disposeTexture(): void {
    if (this.texture) this.gl.deleteTexture(this.texture);
    this.texture = null;
  }
}

/**
 * Points a program's u_noiseVolume at the volume's unit. Every mesh program declares it, and an exact
 * variant still uses it statically (it is passed along, never sampled), so it must not stay on unit 0,
 * where the base colour map, a 2D texture, would conflict with it.
 */
export function bindNoiseVolumeUnit(gl: WebGL2RenderingContext, program: Program): void {
  const loc = program.location('u_noiseVolume');
  if (loc) gl.uniform1i(loc, NOISE_VOLUME_UNIT);
}

/** One draw per z layer of a fullscreen triangle into the layer (fragment (i, j) = texel (i, j, k)). */
function bakeVolume(gl: WebGL2RenderingContext, programs: ProgramCache, cells: TileCells): WebGLTexture | ShaderError {
  const program = programs.get(FULLSCREEN_VS, BAKE_FS, {});
  if (program instanceof ShaderError) return program;
  const size = cells * TEXELS_PER_CELL;
  const tex = gl.createTexture()!;
  gl.activeTexture(gl.TEXTURE0 + NOISE_VOLUME_UNIT);
  gl.bindTexture(gl.TEXTURE_3D, tex);
  gl.texStorage3D(gl.TEXTURE_3D, 1, gl.RGBA8, size, size, size);
  gl.texParameteri(gl.TEXTURE_3D, gl.TEXTURE_MIN_FILTER, gl.LINEAR); // no mipmaps: one trilinear fetch (fast-noise.md)
  gl.texParameteri(gl.TEXTURE_3D, gl.TEXTURE_MAG_FILTER, gl.LINEAR);
  for (const wrap of [gl.TEXTURE_WRAP_S, gl.TEXTURE_WRAP_T, gl.TEXTURE_WRAP_R]) gl.texParameteri(gl.TEXTURE_3D, wrap, gl.REPEAT);
  gl.bindTexture(gl.TEXTURE_3D, null); // not bound while it is the render target
  withTarget(gl, () => {
    gl.viewport(0, 0, size, size);
    gl.useProgram(program.handle);
    gl.uniform1f(program.location('u_cells'), cells);
    for (let layer = 0; layer < size; layer++) {
      gl.framebufferTextureLayer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, tex, 0, layer);
      gl.uniform1f(program.location('u_layer'), layer);
      gl.drawArrays(gl.TRIANGLES, 0, 3);
    }
    const pixel = new Uint8Array(4);
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel); // waits for the bake, so bakeMs is its real cost
  });
  return tex;
}
