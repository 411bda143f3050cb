#version 300 es
// Water height pass: one texel per grid vertex, (height, normal.xyz), computed once per frame
// so the mesh's vertex shader only fetches it (a vertex shared by six triangles would otherwise
// evaluate the fBm up to six times where the vertex cache misses).
// Defines: NOISE_OCTAVES, WATER_NORMALS (WATER_NORMALS_ANALYTIC, or WATER_NORMALS_THESIS: grid
// neighbours, Figure 7).

precision highp float;

#include "studies/water.glsl"

uniform float u_time;
uniform float u_waterHeight;
uniform float u_waterFlow;
uniform float u_waterSpeed;
uniform float u_frequency;
uniform float u_amplitude;
uniform float u_persistence;
uniform float u_lacunarity;
uniform float u_gridSpacing;  // distance between neighbouring vertices
uniform float u_gridHalfSize; // the grid spans [-half, half] in x and z

out vec4 o_heightNormal;

void main() {
  vec2 xz = -u_gridHalfSize + floor(gl_FragCoord.xy) * u_gridSpacing;
  WaterParams w = WaterParams(u_time, u_waterHeight, u_waterFlow, u_waterSpeed, u_frequency, u_amplitude, u_persistence, u_lacunarity);
#if WATER_NORMALS == WATER_NORMALS_THESIS
  float h = waterHeightValue(xz, w);
  float hx = waterHeightValue(xz + vec2(u_gridSpacing, 0.0), w);
  float hz = waterHeightValue(xz + vec2(0.0, u_gridSpacing), w);
  vec3 n = waterNormalThesis(h, hx, hz, u_gridSpacing);
#else
  vec4 hg = waterHeight(xz, w);
  float h = hg.x;
  vec3 n = waterNormalAnalytic(hg);
#endif
  o_heightNormal = vec4(h, n);
}
