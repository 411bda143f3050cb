// studies/water.glsl -- thesis Figures 7-8: a grid displaced by fBm(x, y + t flow, t speed).
//
//   waterHeight(xz): H * fbmGrad at q = (x, z + t flow, t speed): (h, dh/dx, dh/dz, 0)
//   waterNormalAnalytic(g)  = normalize(-dh/dx, 1, -dh/dz)
//   waterNormalThesis(h, hx, hz, d) — Figure 7: U = (d, h(x+d) - h, 0), V = (0, h(z+d) - h, d),
//                                     N = normalize(cross(V, U)), d the grid spacing.
//   waterSkyReflection(NdotV, sky) = F_Schlick(NdotV, 0.02) * sky: the Fresnel reflection of
//                                     the sky that makes grazing water bright (F0 of water 0.02).
// Reference: thesis sections 1 (water) and Figure 7; Schlick 1994 for the Fresnel term.
// Needs noise/fractal.glsl and brdf/fresnel.glsl (included).

#ifndef STUDIES_WATER_GLSL
#define STUDIES_WATER_GLSL

#include "noise/fractal.glsl"
#include "brdf/fresnel.glsl"

#ifndef NOISE_OCTAVES
#define NOISE_OCTAVES 4
#endif

struct WaterParams {
  float time;
  float height;
  float flow;
  float speed;
  float frequency;
  float amplitude;
  float persistence;
  float lacunarity;
};

vec3 waterNoisePoint(vec2 xz, WaterParams w) {
  return vec3(xz.x, xz.y + w.time * w.flow, w.time * w.speed);
}

// (h, dh/dx, dh/dz, 0)
vec4 waterHeight(vec2 xz, WaterParams w) {
  vec4 f = fbmGrad(waterNoisePoint(xz, w), w.frequency, w.amplitude, w.persistence, w.lacunarity, NOISE_OCTAVES);
  return w.height * vec4(f.x, f.y, f.z, 0.0);
}

float waterHeightValue(vec2 xz, WaterParams w) {
  return w.height * fbm(waterNoisePoint(xz, w), w.frequency, w.amplitude, w.persistence, w.lacunarity, NOISE_OCTAVES);
}

vec3 waterNormalAnalytic(vec4 h) {
  return normalize(vec3(-h.y, 1.0, -h.z));
}

vec3 waterNormalThesis(float h, float hx, float hz, float spacing) {
  vec3 U = vec3(spacing, hx - h, 0.0);
  vec3 V = vec3(0.0, hz - h, spacing);
  return normalize(cross(V, U));
}

vec3 waterSkyReflection(float NdotV, vec3 sky) {
  return F_Schlick(clamp(NdotV, 0.0, 1.0), vec3(0.02)) * sky;
}

#endif
