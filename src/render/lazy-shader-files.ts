// The library files that are not in the first-paint shader set (render/shader-sources.ts): a lazy
// chunk registers each before it compiles a variant that needs it. Path → the module that does.
export const LAZY_SHADER_FILES: Readonly<Record<string, string>> = {
  'entry/bake-dilate.frag.glsl': 'src/export/bake/bake-shaders.ts',
  'entry/bake-normal.frag.glsl': 'src/export/bake/bake-shaders.ts',
  'entry/bake-normal.vert.glsl': 'src/export/bake/bake-shaders.ts',
  'entry/bake-resolve.frag.glsl': 'src/export/bake/bake-shaders.ts',
  'inspect/inspect-pass.glsl': 'src/inspect/inspect-shaders.ts',
  'lighting/light-views.glsl': 'src/render/light-view-shaders.ts',
  'bump/user-height.glsl': 'src/render/user-height-shaders.ts',
  'user/height.glsl': 'src/render/user-height-shaders.ts',
};

/** debugView values drawn by lighting/light-views.glsl (its #if in entry/mesh.frag.glsl lists the same). */
export const LIGHT_VIEW_DEBUG_VIEWS: ReadonlySet<string> = new Set(['brdf-d', 'brdf-g', 'brdf-f', 'brdf-kd', 'diffuse', 'specular', 'light-contribution']);
