// The live height function in the renderer: its source becomes the virtual chunk
// user/height.glsl (bump/user-height.glsl gives it its scope), named by USER_HEIGHT = the
// source's hash so the variant cache keys on it; a compile error of that chunk comes back at
// the user's own lines.

import type { ShaderError } from '../gl/program';
import type { HeightError } from '../params/height-source';
import type { Defines } from './program-cache';
import { sourceHash } from './include';

/** The library file the user's source replaces (its placeholder ships in src/shaders/user/). */
export const USER_HEIGHT_CHUNK = 'user/height.glsl';

/** The define that switches the live height function in; its value names the source. */
export function userHeightDefines(source: string | null): Defines {
  return source === null ? {} : { USER_HEIGHT: sourceHash(source) };
}

/** The chunks a variant with this source compiles with (undefined: the library as it is). */
export function userHeightChunks(source: string | null): Record<string, string> | undefined {
  return source === null ? undefined : { [USER_HEIGHT_CHUNK]: source };
}

/**
 * A compile error as the user's own lines: the chunk's diagnostics keep their lines (the chunk is
 * the source verbatim); anything the compiler reports elsewhere is put at line 1 with where it was.
 */
export function userHeightErrors(error: ShaderError): HeightError[] {
  const errors = error.diagnostics.map((d) =>
    d.file === USER_HEIGHT_CHUNK ? { line: d.line, message: d.message } : { line: 1, message: `${d.file}:${d.line}: ${d.message}` },
  );
  return errors.length ? errors : [{ line: 1, message: error.message }];
}
