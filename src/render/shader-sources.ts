// The shader library the app ships: every .glsl file under src/shaders, as text keyed by its
// path relative to src/shaders ("noise/perlin.glsl"). Vite inlines them at build time.
// Only what an entry point reaches belongs there (tests/unit/render/shader-sources.test.ts
// checks every file and every function); GLSL that only tests use lives in tests/glsl. The shader
// export's entry (src/shaders/export/) is not the renderer's: the lazy export module imports it
// (src/export/shader-export.ts), so it stays out of first paint.

const modules = import.meta.glob(['../shaders/**/*.glsl', '!../shaders/export/**'], { query: '?raw', import: 'default', eager: true }) as Record<string, string>;

export const SHADER_SOURCES: Readonly<Record<string, string>> = Object.fromEntries(
  Object.entries(modules).map(([path, text]) => [path.replace(/^\.\.\/shaders\//, ''), text]),
);
