// The pixel inspector's pass (shaders/inspect/), out of the first-paint shader library:
// importing this module (from the lazy inspector chunks) registers it.
import { libraryPaths, registerShaderSources } from '../render/shader-sources';

export const INSPECT_SHADER_SOURCES = libraryPaths(import.meta.glob('../shaders/inspect/**/*.glsl', { query: '?raw', import: 'default', eager: true }) as Record<string, string>);
registerShaderSources(INSPECT_SHADER_SOURCES);
