// user/height.glsl -- placeholder of the live height function (the editor's `float height(vec3 p)`).
// The renderer replaces this chunk's text with the user's source under USER_HEIGHT
// (render/user-height.ts), so a compile error's line in this file is the user's own line.
float height(vec3 p) {
  return fbm(p);
}
