// lighting/point-lights.glsl -- the thesis' direct lighting: four point lights,
// radiance = colour · intensity / d² (no range cut-off, no shadows), summed through the BRDF
// SHADING selects (SHADING_PBR: Cook-Torrance, SHADING_PHONG: Blinn-Phong).
//
//   shadePointLights(s, on, position, colour, intensity) -> outgoing radiance at s towards s.V
// The constant ambient term (strength · albedo · AO) is added by the caller.
// Reference: LearnOpenGL, "PBR / Lighting"; thesis chapter 2.

#ifndef LIGHTING_POINT_LIGHTS_GLSL
#define LIGHTING_POINT_LIGHTS_GLSL

#include "brdf/cook-torrance.glsl"
#include "brdf/blinn-phong.glsl"
#include "material/surface-point.glsl"

#define LIGHT_COUNT 4

// Radiance arriving at P from light i (inverse-square falloff).
vec3 pointLightRadiance(vec3 lightPosition, vec3 lightColor, float intensity, vec3 P, out vec3 L) {
  vec3 toLight = lightPosition - P;
  float d2 = max(dot(toLight, toLight), 1e-8);
  L = toLight * inversesqrt(d2);
  return lightColor * (intensity / d2);
}

vec3 shadePointLights(SurfacePoint s, bool lightOn[LIGHT_COUNT], vec3 lightPosition[LIGHT_COUNT],
                      vec3 lightColor[LIGHT_COUNT], float lightIntensity[LIGHT_COUNT]) {
  vec3 Lo = vec3(0.0);
  for (int i = 0; i < LIGHT_COUNT; i++) {
    if (!lightOn[i]) continue;
    vec3 L;
    vec3 radiance = pointLightRadiance(lightPosition[i], lightColor[i], lightIntensity[i], s.position, L);
#if SHADING == SHADING_PHONG
    // Classic Phong look: full albedo as diffuse, white highlight; /π puts the diffuse on the
    // same scale as Lambert's c/π so the two models can be compared side by side.
    Lo += blinnPhong(s.N, s.V, L, s.albedo, shininessFromRoughness(s.roughness), 1.0) * INV_PI * radiance;
#else
    Lo += cookTorrance(s.N, s.V, L, s.albedo, s.metallic, s.roughness) * radiance;
#endif
  }
  return Lo;
}

#endif
