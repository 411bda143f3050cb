#version 300 es
// Contact-shadow depth pass: an orthographic camera under the floor looking up. The floor square
// maps to clip x/y, the slab from the floor up to u_shadowHeight maps to depth 0..1, so the depth
// test keeps, per texel, the part of the model nearest the floor (as model-viewer's Shadow.ts).
// Out: v_height, that part's height above the floor in units of u_shadowHeight.

precision highp float;

layout(location = 0) in vec3 a_position;

uniform vec4 u_floor; // (centreX, floorY, centreZ, halfSize)
uniform float u_shadowHeight;

out float v_height;

void main() {
  vec2 xz = (a_position.xz - u_floor.xz) / u_floor.w;
  v_height = (a_position.y - u_floor.y) / u_shadowHeight;
  gl_Position = vec4(xz, v_height * 2.0 - 1.0, 1.0);
}
