// Which source lines a set of defines compiles, for tests that ask it of the shipped GLSL: the
// app's model of the GLSL ES 3.00 preprocessor (src/render/glsl-preprocess.ts, also the shader
// export's), keeping the lines as written (comments removed) and other directives in place.

import { preprocess } from '../../../src/render/glsl-preprocess';

export type MacroValue = string | number | boolean;

/**
 * The lines of `code` (conditional directives removed) that the preprocessor keeps with `defines`
 * (false: not defined; true: defined as 1), in order.
 */
export function activeLines(code: string, defines: Readonly<Record<string, MacroValue>>): string[] {
  const lines = code.split('\n');
  const src = { code, lineMap: lines.map((_, i) => ({ file: '<code>', line: i + 1 })) };
  const out = preprocess(src, defines, { expand: false }).code;
  return out === '' ? [] : out.split('\n');
}
