// The bake's own entry points (bake-normal, bake-dilate, bake-resolve), out of the first-paint
// shader library: importing this module (from the lazy export chunk) registers them.
import { libraryPaths, registerShaderSources } from '../../render/shader-sources';

export const BAKE_SHADER_SOURCES = libraryPaths(import.meta.glob('../../shaders/entry/bake-*.glsl', { query: '?raw', import: 'default', eager: true }) as Record<string, string>);
registerShaderSources(BAKE_SHADER_SOURCES);
