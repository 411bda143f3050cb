// user/height.glsl -- placeholder of the live height function (the editor's `float height(vec3 p)`).
// The renderer replaces this chunk's text with the user's source under USER_HEIGHT
// (render/user-height.ts), so a compile error's line in this file is the user's own line. The
// placeholder itself is never drawn; it touches every function of the scope (bump/user-height.glsl).
float height(vec3 p) {
  return fbm(p) + 0.0 * (turbulence(p) + marble(p) + bandWeight(frequency));
}
