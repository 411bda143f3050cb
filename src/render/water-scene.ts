// The water study's scene (thesis Figures 7–8), in one place: the grid it draws instead of the
// model (rebuilt when the resolution changes), the height pass that displaces it, the uniforms
// the mesh shaders need to fetch the height map, and the camera home that frames the sheet.
// Context loss: dispose() forgets the dead handles; the next frame rebuilds what it needs.

import type { CameraState } from '../scene/camera';
import { WATER_HALF_SIZE, waterGridAsset, waterGridSpacing } from '../scene/water-grid';
import type { Params } from '../params/schema';
import { ShaderError } from '../gl/program';
import { GpuModel } from './gpu-model';
import type { Program, ProgramCache } from './program-cache';
import { WaterPass, type WaterGrid } from './water-pass';
import type { FrameUniform } from './uniforms';

/** The water is a flat sheet: framed from above, a little closer than a model. */
export const WATER_CAMERA_HOME: Partial<CameraState> = { pitch: 32, distance: 2.6 };

/** Texture unit of the height map (units 0–4 are the glTF material's). */
const HEIGHT_MAP_UNIT = 5;

/** A scene a nature study draws instead of the loaded model. */
export interface StudyScene {
  /** Prepares the frame (passes that run before the mesh) and returns what to draw. */
  prepare(params: Readonly<Params>, time: number, uniforms: readonly FrameUniform[]): { model: GpuModel; error: ShaderError | null };
  /** Binds the scene's own inputs of the mesh program. */
  bind(program: Program): void;
  dispose(): void;
}

export class WaterScene implements StudyScene {
  private grid: { spec: WaterGrid; model: GpuModel } | null = null;
  private pass: WaterPass;
  private heightMap: WebGLTexture | null = null;

  constructor(
    private gl: WebGL2RenderingContext,
    programs: ProgramCache,
  ) {
    this.pass = new WaterPass(gl, programs);
  }

  prepare(params: Readonly<Params>, time: number, uniforms: readonly FrameUniform[]): { model: GpuModel; error: ShaderError | null } {
    const resolution = Number(params.waterResolution);
    if (this.grid?.spec.resolution !== resolution) {
      this.grid?.model.dispose();
      const spec = { resolution, spacing: waterGridSpacing(resolution), halfSize: WATER_HALF_SIZE };
      this.grid = { spec, model: new GpuModel(this.gl, waterGridAsset(resolution), []) };
    }
    const map = this.pass.update(this.grid.spec, params, time, uniforms);
    this.heightMap = map instanceof ShaderError ? null : map;
    return { model: this.grid.model, error: map instanceof ShaderError ? map : null };
  }

  bind(program: Program): void {
    if (!this.grid || !this.heightMap) return;
    const gl = this.gl;
    gl.activeTexture(gl.TEXTURE0 + HEIGHT_MAP_UNIT);
    gl.bindTexture(gl.TEXTURE_2D, this.heightMap);
    gl.uniform1i(program.location('u_waterHeightMap'), HEIGHT_MAP_UNIT);
    gl.uniform1f(program.location('u_gridSpacing'), this.grid.spec.spacing);
    gl.uniform1f(program.location('u_gridHalfSize'), this.grid.spec.halfSize);
  }

  dispose(): void {
    this.grid?.model.dispose();
    this.grid = null;
    this.pass.dispose();
    this.heightMap = null;
  }
}
