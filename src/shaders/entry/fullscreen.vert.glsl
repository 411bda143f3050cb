#version 300 es
// A full-screen triangle from gl_VertexID alone (no buffers), for passes that compute one
// value per texel of their target.

precision highp float;

void main() {
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
