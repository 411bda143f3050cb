#version 300 es
// Depth pass of the vertex AO (render/masks/vertex-ao.ts): the primitive seen from one
// direction through an orthographic camera fitted to its bounding sphere.
//   u_lightViewProjection  render/masks/ao-directions.ts directionalOrtho

precision highp float;

layout(location = 0) in vec3 a_position;

uniform mat4 u_lightViewProjection;

void main() {
  gl_Position = u_lightViewProjection * vec4(a_position, 1.0);
}
