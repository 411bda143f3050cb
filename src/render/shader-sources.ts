// The shader library the app ships: every .glsl file under src/shaders, as text keyed by its
// path relative to src/shaders ("noise/perlin.glsl"). Vite inlines them at build time.
// Only what an entry point reaches belongs there (tests/unit/render/shader-sources.test.ts
// checks every file and every function); GLSL that only tests use lives in tests/glsl. The shader
// export's entry (src/shaders/export/) is not the renderer's: the lazy export module imports it
// (src/export/shader-export.ts), so it stays out of first paint.
//
// First paint carries only what the first frames compile. GLSL that only a lazy feature compiles
// (the bake's entry points, the pixel inspector's pass, the lighting teaching views, the live
// height function's scope) is left out
// here and registered by that feature's chunk before it compiles (registerShaderSources). An
// #include of such a file that is not registered yet resolves to an #error line (LAZY_SHADER_FILES,
// render/include.ts), so a variant that needs it says why it cannot compile, and every other
// variant compiles: these includes sit inside the #if that needs them.

import { LAZY_SHADER_FILES } from './lazy-shader-files';

const modules = import.meta.glob(
  ['../shaders/**/*.glsl', '!../shaders/export/**', '!../shaders/entry/bake-*.glsl', '!../shaders/inspect/**', '!../shaders/lighting/light-views.glsl', '!../shaders/bump/user-height.glsl', '!../shaders/user/**'],
  { query: '?raw', import: 'default', eager: true },
) as Record<string, string>;

/** Keys of a glob result, as library paths ("../shaders/noise/perlin.glsl" → "noise/perlin.glsl"). */
export function libraryPaths(globbed: Readonly<Record<string, string>>): Record<string, string> {
  return Object.fromEntries(Object.entries(globbed).map(([path, text]) => [path.replace(/^(\.\.\/)+shaders\//, ''), text]));
}

const library: Record<string, string> = libraryPaths(modules);

/** The library as registered so far: the first-paint files, plus what lazy chunks added. */
export const SHADER_SOURCES: Readonly<Record<string, string>> = library;

/** Adds a lazy chunk's GLSL files to the library (idempotent); program caches see them on their next compile. */
export function registerShaderSources(files: Readonly<Record<string, string>>): void {
  for (const [path, text] of Object.entries(files)) {
    if (!(path in LAZY_SHADER_FILES)) throw new Error(`${path} is not a lazy shader file (render/shader-sources.ts)`);
    library[path] = text;
  }
}
