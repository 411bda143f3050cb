// Every .glsl file under src/shaders, as text keyed by its path relative to src/shaders
// ("noise/perlin.glsl"). Vite inlines them at build time.

const modules = import.meta.glob('../shaders/**/*.glsl', { query: '?raw', import: 'default', eager: true }) as Record<string, string>;

export const SHADER_SOURCES: Readonly<Record<string, string>> = Object.fromEntries(
  Object.entries(modules).map(([path, text]) => [path.replace(/^\.\.\/shaders\//, ''), text]),
);
