// Schema values → GLSL uniforms and #defines. Colours are stored as sRGB hex (UI space) and
// uploaded linear; enums become the index of their option in their #define.
//
// Uniform values are converted once per frame (`frameUniforms`) and the ready list is uploaded to
// each program that draws (`uploadFrameUniforms`), instead of converting per primitive.

import { PARAMS, enumIndex, type Params, type SchemaParam, type Vec3Value } from '../params/schema';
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

type With<K extends 'uniform' | 'define'> = SchemaParam & Required<Pick<SchemaParam, K>>;
const UNIFORM_PARAMS = PARAMS.filter((p): p is With<'uniform'> => !!p.uniform);
const DEFINE_PARAMS = PARAMS.filter((p): p is With<'define'> => !!p.define);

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

/** One schema uniform, its value already in GPU form: linear colours, booleans 0/1, integers. */
export type FrameUniform =
  | { name: string; kind: 'int'; value: number }
  | { name: string; kind: 'float'; value: number }
  | { name: string; kind: 'vec3'; value: Vec3Value };

/** Every schema uniform's value for this frame; computed once, uploaded to each program. */
export function frameUniforms(params: Readonly<Params>): readonly FrameUniform[] {
  const out: FrameUniform[] = [];
  for (const p of UNIFORM_PARAMS) {
    const v = params[p.id];
    const name = p.uniform;
    switch (p.type) {
      case 'number':
        out.push(p.integer ? { name, kind: 'int', value: Math.round(v as number) } : { name, kind: 'float', value: v as number });
        break;
      case 'boolean':
        out.push({ name, kind: 'int', value: v ? 1 : 0 });
        break;
      case 'color':
        out.push({ name, kind: 'vec3', value: hexToLinear(v as string) });
        break;
      case 'vec3':
        out.push({ name, kind: 'vec3', value: v as Vec3Value });
        break;
      case 'enum':
        break; // enums are defines
    }
  }
  return out;
}

/** Uploads the frame's uniform values to the bound program (those it does not use are skipped). */
export function uploadFrameUniforms(gl: WebGL2RenderingContext, program: Program, values: readonly FrameUniform[]): void {
  for (const u of values) {
    const loc = program.location(u.name);
    if (!loc) continue;
    if (u.kind === 'int') gl.uniform1i(loc, u.value);
    else if (u.kind === 'float') gl.uniform1f(loc, u.value);
    else gl.uniform3fv(loc, u.value);
  }
}
