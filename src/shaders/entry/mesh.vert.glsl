#version 300 es
// Mesh vertex stage: model → world → clip, and the varyings the material and the procedural
// layers need. Positions arrive already in the normalised model space (unit bounding sphere),
// which is also the noise space of the procedural layers (v_modelPosition).

precision highp float;

#ifdef STUDY
#if STUDY == 4
#define WATER_SURFACE
#endif
#endif

#ifdef WATER_SURFACE
#include "studies/water.glsl"
uniform float u_time;
uniform float u_waterHeight;
uniform float u_waterFlow;
uniform float u_waterSpeed;
uniform float u_frequency;
uniform float u_amplitude;
uniform float u_persistence;
uniform float u_lacunarity;
uniform float u_gridSpacing; // distance between neighbouring grid vertices
#endif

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
  vec3 position = a_position;
  vec3 normal = a_normal;
#ifdef WATER_SURFACE
  // Water: displace the flat grid (y = 0) by the fBm height, per vertex (thesis Figure 8).
  WaterParams w = WaterParams(u_time, u_waterHeight, u_waterFlow, u_waterSpeed, u_frequency, u_amplitude, u_persistence, u_lacunarity);
#if WATER_NORMALS == 1
  float h = waterHeightValue(position.xz, w);
  float hx = waterHeightValue(position.xz + vec2(u_gridSpacing, 0.0), w);
  float hz = waterHeightValue(position.xz + vec2(0.0, u_gridSpacing), w);
  normal = waterNormalThesis(h, hx, hz, u_gridSpacing);
#else
  vec4 hg = waterHeight(position.xz, w);
  float h = hg.x;
  normal = waterNormalAnalytic(hg);
#endif
  position.y += h;
#endif
  vec4 world = u_model * vec4(position, 1.0);
  v_worldPosition = world.xyz;
  v_modelPosition = position;
  v_normal = normalize(u_normalMatrix * normal);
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
