// Schema values → GLSL uniforms and #defines. Colours are stored as sRGB hex (UI space) and
// uploaded linear; enums become the index of their option in their #define.

import { PARAMS, enumIndex, type ParamDef, type Params, type Vec3Value } from '../params/schema';
import type { Defines, Program } from './program-cache';

export function srgbChannelToLinear(c: number): number {
  return c <= 0.04045 ? c / 12.92 : Math.pow((c + 0.055) / 1.055, 2.4);
}

export function hexToSrgb(hex: string): Vec3Value {
  const n = parseInt(hex.slice(1), 16);
  return [((n >> 16) & 255) / 255, ((n >> 8) & 255) / 255, (n & 255) / 255];
}

export function hexToLinear(hex: string): Vec3Value {
  return hexToSrgb(hex).map(srgbChannelToLinear) as Vec3Value;
}

const UNIFORM_PARAMS = PARAMS.filter((p): p is ParamDef & { uniform: string } => !!p.uniform);
const DEFINE_PARAMS = PARAMS.filter((p): p is ParamDef & { define: string } => !!p.define);

/** The #defines the current parameters select. */
export function paramDefines(params: Readonly<Params>): Defines {
  const out: Defines = {};
  for (const p of DEFINE_PARAMS) {
    const v = params[p.id];
    if (p.type === 'enum') out[p.define] = enumIndex(p, v as string);
    else if (p.type === 'boolean') out[p.define] = v as boolean;
    else if (p.type === 'number') out[p.define] = p.integer ? Math.round(v as number) : (v as number).toFixed(6);
  }
  return out;
}

/** Uploads every schema uniform that the bound program uses. */
export function uploadParamUniforms(gl: WebGL2RenderingContext, program: Program, params: Readonly<Params>): void {
  for (const p of UNIFORM_PARAMS) {
    const loc = program.location(p.uniform);
    if (!loc) continue;
    const v = params[p.id];
    switch (p.type) {
      case 'number':
        if (p.integer) gl.uniform1i(loc, v as number);
        else gl.uniform1f(loc, v as number);
        break;
      case 'boolean':
        gl.uniform1i(loc, v ? 1 : 0);
        break;
      case 'color':
        gl.uniform3fv(loc, hexToLinear(v as string));
        break;
      case 'vec3':
        gl.uniform3fv(loc, v as Vec3Value);
        break;
      case 'enum':
        break; // enums are defines
    }
  }
}
