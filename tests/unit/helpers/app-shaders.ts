// The app's own shader programs as text: every entry point of src/shaders with its includes
// resolved (no defines applied), for tests that ask what the shipped GLSL reaches.

import { resolveIncludes } from '../../../src/render/include';
import { SHADER_ROOT, loadShaderSources } from '../../shader-sources';

export const APP_SOURCES: Readonly<Record<string, string>> = loadShaderSources([SHADER_ROOT]);
export const APP_ENTRIES = Object.keys(APP_SOURCES).filter((f) => f.startsWith('entry/'));
/** All entry points, resolved and joined. */
export const APP_PROGRAMS = APP_ENTRIES.map((e) => resolveIncludes(e, APP_SOURCES).code).join('\n');
