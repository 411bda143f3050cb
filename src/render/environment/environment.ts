// The environment light of the frame, owned by the app like the water scene: builds the maps
// of the `environment` parameter once and again only when it changes (rotation and intensity
// are uniforms), binds them to the mesh programs and draws the blurred background.
// Context loss: the app drops this object with the dead context; a new one rebuilds from the
// parameters on the next frame.

import { mat3, mat4, type vec3 } from 'gl-matrix';
import { ShaderError } from '../../gl/program';
import { enumIndex, PARAM_BY_ID, type EnumParam, type Params } from '../../params/schema';
import type { Program, ProgramCache } from '../program-cache';
import { paramDefines } from '../uniforms';
import { buildBrdfLut, buildEnvironmentMaps, FULLSCREEN_VS, type EnvironmentMaps, type SpecularFormat } from './environment-maps';

export const BACKGROUND_FS = 'entry/environment-background.frag.glsl';

/** Texture units of the environment (0–4 are the glTF material's, 5 the water height map). */
const SPECULAR_UNIT = 6;
const BRDF_LUT_UNIT = 7;
/** Prefiltered level behind the model: roughness 0.6, a soft blur. */
const BACKGROUND_LOD = 3;

const ENVIRONMENT_DEF = PARAM_BY_ID.get('environment') as EnumParam;

export class Environment {
  private maps: EnvironmentMaps | null = null;
  private lut: WebGLTexture | null = null;
  private key = '';
  private error: ShaderError | null = null;
  private lastBuildMs: number | null = null;
  private toEnvironment = mat3.create();
  private rotation = mat4.create();
  private inverseViewProjection = mat4.create();

  constructor(
    private gl: WebGL2RenderingContext,
    private programs: ProgramCache,
    private format: SpecularFormat = 'R11F_G11F_B10F',
  ) {}

  /**
   * Milliseconds the last build took on the CPU clock: its programs' compiles, the LUT on the first
   * build, and the GPU work (the SH read-back waits for it). Null before the first.
   */
  get buildMs(): number | null {
    return this.lastBuildMs;
  }

  /** Builds the maps the parameters ask for unless they are built already; ready is false under none or after an error. */
  prepare(params: Readonly<Params>): { ready: boolean; error: ShaderError | null } {
    const gl = this.gl;
    if (params.environment === 'none') return { ready: false, error: null };
    if (params.environment !== this.key) {
      const t0 = performance.now();
      this.key = params.environment;
      this.disposeMaps();
      this.error = null;
      if (!gl.getExtension('EXT_color_buffer_float')) {
        this.error = new ShaderError('environment light needs EXT_color_buffer_float (float render targets), which this GPU lacks');
      } else {
        const lut = this.lut ?? buildBrdfLut(gl, this.programs);
        if (lut instanceof ShaderError) this.error = lut;
        else {
          this.lut = lut;
          const maps = buildEnvironmentMaps(gl, this.programs, enumIndex(ENVIRONMENT_DEF, params.environment), this.format);
          if (maps instanceof ShaderError) this.error = maps;
          else this.maps = maps;
        }
      }
      this.lastBuildMs = performance.now() - t0;
    }
    mat4.fromYRotation(this.rotation, (-params.environmentRotation * Math.PI) / 180);
    mat3.fromMat4(this.toEnvironment, this.rotation);
    return { ready: this.maps !== null && this.lut !== null, error: this.error };
  }

  /** Binds the maps and the rotation to a mesh program (after prepare() said ready). */
  bind(program: Program): void {
    const gl = this.gl;
    if (!this.maps || !this.lut) return;
    gl.activeTexture(gl.TEXTURE0 + SPECULAR_UNIT);
    gl.bindTexture(gl.TEXTURE_CUBE_MAP, this.maps.specular);
    gl.uniform1i(program.location('u_environmentSpecular'), SPECULAR_UNIT);
    gl.activeTexture(gl.TEXTURE0 + BRDF_LUT_UNIT);
    gl.bindTexture(gl.TEXTURE_2D, this.lut);
    gl.uniform1i(program.location('u_brdfLut'), BRDF_LUT_UNIT);
    gl.uniform1f(program.location('u_environmentMaxLod'), this.maps.maxLod);
    gl.uniform3fv(program.location('u_environmentSh'), this.maps.sh);
    gl.uniformMatrix3fv(program.location('u_environmentRotation'), false, this.toEnvironment);
  }

  /** Draws the blurred environment over the whole viewport (depth untouched); a ShaderError if its program fails. */
  drawBackground(params: Readonly<Params>, viewProjection: mat4, eye: vec3, viewport: [number, number, number, number]): ShaderError | null {
    if (!this.maps) return null;
    const gl = this.gl;
    const program = this.programs.get(FULLSCREEN_VS, BACKGROUND_FS, { TONEMAP: paramDefines(params).TONEMAP });
    if (program instanceof ShaderError) return program;
    mat4.invert(this.inverseViewProjection, viewProjection);
    gl.useProgram(program.handle);
    gl.activeTexture(gl.TEXTURE0 + SPECULAR_UNIT);
    gl.bindTexture(gl.TEXTURE_CUBE_MAP, this.maps.specular);
    gl.uniform1i(program.location('u_environmentSpecular'), SPECULAR_UNIT);
    gl.uniformMatrix4fv(program.location('u_inverseViewProjection'), false, this.inverseViewProjection);
    gl.uniform3fv(program.location('u_cameraPosition'), eye);
    gl.uniform4fv(program.location('u_viewport'), viewport);
    gl.uniformMatrix3fv(program.location('u_environmentRotation'), false, this.toEnvironment);
    gl.uniform1f(program.location('u_backgroundLod'), BACKGROUND_LOD);
    gl.uniform1f(program.location('u_environmentIntensity'), params.environmentIntensity);
    gl.uniform1f(program.location('u_exposure'), params.exposure);
    gl.disable(gl.DEPTH_TEST);
    gl.depthMask(false);
    gl.disable(gl.CULL_FACE);
    gl.bindVertexArray(null);
    gl.drawArrays(gl.TRIANGLES, 0, 3);
    gl.depthMask(true);
    gl.enable(gl.DEPTH_TEST);
    return null;
  }

  private disposeMaps(): void {
    if (this.maps) this.gl.deleteTexture(this.maps.specular);
    this.maps = null;
  }

  dispose(): void {
    this.disposeMaps();
    this.gl.deleteTexture(this.lut);
    this.lut = null;
    this.key = '';
  }
}
