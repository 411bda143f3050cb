// Draws a model's point and line sets: unlit, in the material's base colour (entry/lines.*.glsl),
// depth-tested with the triangles. The renderer calls it twice: the opaque and masked sets after
// the opaque triangles, the blended ones with the blended triangles (after the floor, without
// depth writes), so a translucent line hides nothing behind it.

import { mat4 } from 'gl-matrix';
import { ShaderError } from '../gl/program';
import { ALPHA_MODES } from './enum-defines';
import type { GpuModel } from './gpu-model';
import type { Defines, ProgramCache } from './program-cache';

const LINES_VS = 'entry/lines.vert.glsl';
const LINES_FS = 'entry/lines.frag.glsl';
const IDENTITY = mat4.create();

/**
 * Draws the blended sets (`blended`) or the others; returns the first compile error (the sets
 * are then skipped) or null. Blending and depth writes are the caller's.
 */
export function drawLineSets(gl: WebGL2RenderingContext, programs: ProgramCache, model: GpuModel, viewProjection: mat4, height: number, blended: boolean): { error: ShaderError | null; drawCalls: number } {
  let drawCalls = 0;
  // A few pixels on any canvas: 2 px at 240 lines, 7 px at 1080.
  const pointSize = Math.max(2, Math.round(height / 150));
  for (const set of model.lines) {
    if ((set.material.desc.alphaMode === 'BLEND') !== blended) continue;
    const defines: Defines = { ALPHA_MODE: ALPHA_MODES[set.material.desc.alphaMode] };
    if (set.hasColors) defines.HAS_COLOR_0 = true;
    if (set.hasUv0) defines.HAS_UV0 = true;
    const map = set.material.baseColor;
    if (map && set.hasUv0) defines.HAS_BASECOLOR_MAP = true;
    const program = programs.get(LINES_VS, LINES_FS, defines);
    if (program instanceof ShaderError) return { error: program, drawCalls };
    gl.useProgram(program.handle);
    gl.uniformMatrix4fv(program.location('u_viewProjection'), false, viewProjection);
    gl.uniformMatrix4fv(program.location('u_lineMatrix'), false, set.source.node !== undefined && model.motion ? model.motion.lineMatrix(set.source.node) : IDENTITY);
    gl.uniform1f(program.location('u_pointSize'), pointSize);
    gl.uniform1i(program.location('u_roundPoints'), set.mode === gl.POINTS ? 1 : 0);
    gl.uniform4fv(program.location('u_baseColorFactor'), set.material.desc.baseColorFactor);
    gl.uniform1f(program.location('u_alphaCutoff'), set.material.desc.alphaCutoff);
    if (map && set.hasUv0) {
      gl.activeTexture(gl.TEXTURE0);
      gl.bindTexture(gl.TEXTURE_2D, map.texture);
      gl.uniform1i(program.location('u_baseColorMap'), 0);
    }
    gl.bindVertexArray(set.geometry.vao);
    gl.drawElements(set.mode, set.geometry.count, gl.UNSIGNED_INT, 0);
    drawCalls++;
  }
  return { error: null, drawCalls };
}
