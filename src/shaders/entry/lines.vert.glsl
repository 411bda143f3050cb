#version 300 es
// Point and line primitives (render/line-pass.ts): positions in the normalised model space,
// moved rigidly by u_lineMatrix when an animation moves their node (identity otherwise).
// Points are u_pointSize pixels across.

precision highp float;

layout(location = 0) in vec3 a_position;
#ifdef HAS_UV0
layout(location = 2) in vec2 a_uv0;
out vec2 v_uv0;
#endif
#ifdef HAS_COLOR_0
layout(location = 5) in vec4 a_color;
out vec4 v_color;
#endif

uniform mat4 u_viewProjection;
uniform mat4 u_lineMatrix;
uniform float u_pointSize;

void main() {
#ifdef HAS_UV0
  v_uv0 = a_uv0;
#endif
#ifdef HAS_COLOR_0
  v_color = a_color;
#endif
  gl_PointSize = u_pointSize;
  gl_Position = u_viewProjection * (u_lineMatrix * vec4(a_position, 1.0));
}
