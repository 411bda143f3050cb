// brdf/fresnel.glsl — Fresnel reflectance for the Cook-Torrance specular term.
//
// vec3 F_Schlick(float VdotH, vec3 f0)
//   in:  VdotH  cosine between view vector and half vector, expected in [0,1]
//        f0     reflectance at normal incidence (linear RGB)
//   out: F = f0 + (1 - f0)(1 - VdotH)^5; F(VdotH = 1) = f0, F(VdotH -> 0) -> 1
// vec3 F0_metallic(vec3 albedo, float metallic)
//   in:  albedo (linear RGB base colour), metallic in [0,1]
//   out: F0 = mix(vec3(0.04), albedo, metallic)
//
// Schlick 1994, "An Inexpensive BRDF Model for Physically-Based Rendering"
// Metallic workflow F0 (4% dielectric): Karis 2013, "Real Shading in Unreal Engine 4";
//   LearnOpenGL, PBR/Theory
//
// Mirror: src/math/brdf.ts (fresnelSchlick, f0Metallic) — change both together.

#ifndef BRDF_FRESNEL_GLSL
#define BRDF_FRESNEL_GLSL

vec3 F_Schlick(float VdotH, vec3 f0) {
  float m = clamp(1.0 - VdotH, 0.0, 1.0);
  float m2 = m * m;
  float m5 = m2 * m2 * m;
  return f0 + (vec3(1.0) - f0) * m5;
}

vec3 F0_metallic(vec3 albedo, float metallic) {
  return mix(vec3(0.04), albedo, metallic);
}

#endif // BRDF_FRESNEL_GLSL
