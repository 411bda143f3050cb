// The lighting teaching views (debugView brdf-d … light-contribution, lighting/light-views.glsl),
// out of the first-paint shader library: the app imports this module lazily when a frame asks for
// one of those views (App.ensureShaders), which registers the chunk.
import { libraryPaths, registerShaderSources } from './shader-sources';

export const LIGHT_VIEW_SHADER_SOURCES = libraryPaths(import.meta.glob('../shaders/lighting/light-views.glsl', { query: '?raw', import: 'default', eager: true }) as Record<string, string>);
registerShaderSources(LIGHT_VIEW_SHADER_SOURCES);
