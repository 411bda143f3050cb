#version 300 es
// Mesh vertex stage: model → world → clip, and the varyings the material and the procedural
// layers need. Positions arrive already in the normalised model space (unit bounding sphere),
// which is also the noise space of the procedural layers (v_modelPosition).

precision highp float;

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
#ifdef HAS_UV0
layout(location = 2) in vec2 a_uv0;
#endif
#ifdef HAS_UV1
layout(location = 3) in vec2 a_uv1;
#endif
#ifdef HAS_TANGENTS
layout(location = 4) in vec4 a_tangent;
#endif
#ifdef HAS_COLOR_0
layout(location = 5) in vec4 a_color;
#endif

uniform mat4 u_model;
uniform mat3 u_normalMatrix;
uniform mat4 u_viewProjection;

out vec3 v_worldPosition;
out vec3 v_modelPosition;
out vec3 v_normal;
#ifdef HAS_UV0
out vec2 v_uv0;
#endif
#ifdef HAS_UV1
out vec2 v_uv1;
#endif
#ifdef HAS_TANGENTS
out vec4 v_tangent;
#endif
#ifdef HAS_COLOR_0
out vec4 v_color;
#endif

void main() {
  vec4 world = u_model * vec4(a_position, 1.0);
  v_worldPosition = world.xyz;
  v_modelPosition = a_position;
  v_normal = normalize(u_normalMatrix * a_normal);
#ifdef HAS_UV0
  v_uv0 = a_uv0;
#endif
#ifdef HAS_UV1
  v_uv1 = a_uv1;
#endif
#ifdef HAS_TANGENTS
  v_tangent = vec4(normalize(mat3(u_model) * a_tangent.xyz), a_tangent.w);
#endif
#ifdef HAS_COLOR_0
  v_color = a_color;
#endif
  gl_Position = u_viewProjection * world;
}
