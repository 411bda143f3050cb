// The live height function's scope (bump/user-height.glsl) and its placeholder (user/height.glsl),
// out of the first-paint shader library: App.setHeight and the shader export import this module
// (lazily) before they compile a USER_HEIGHT variant, which registers them.
import { libraryPaths, registerShaderSources } from './shader-sources';

export const USER_HEIGHT_SHADER_SOURCES = libraryPaths(
  import.meta.glob(['../shaders/bump/user-height.glsl', '../shaders/user/*.glsl'], { query: '?raw', import: 'default', eager: true }) as Record<string, string>,
);
registerShaderSources(USER_HEIGHT_SHADER_SOURCES);
