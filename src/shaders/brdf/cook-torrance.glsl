// brdf/cook-torrance.glsl — Cook-Torrance microfacet BRDF with Lambert diffuse,
// metallic/roughness parameterisation, for one punctual light.
//
// vec3 cookTorrance(vec3 N, vec3 V, vec3 L, vec3 albedo, float metallic, float roughness)
//   in:  N  unit surface normal; V unit vector to the viewer; L unit vector to the light
//        albedo     linear RGB base colour
//        metallic   [0,1]
//        roughness  perceptual roughness [0,1]
//   out: f_r * NdotL (multiply by light radiance to get outgoing radiance), where
//        H   = normalize(V + L)
//        F0  = mix(0.04, albedo, metallic)
//        F   = F_Schlick(max(H.V, 0), F0)
//        kD  = (1 - F)(1 - metallic)
//        f_r = kD * albedo / PI + D * G * F / (4 NdotV NdotL + EPSILON)
//        Dot products are clamped to >= 0; returns vec3(0) when NdotL <= 0.
//
// Cook and Torrance 1982, "A Reflectance Model for Computer Graphics"
// Walter et al. 2007, "Microfacet Models for Refraction through Rough Surfaces" (D_GGX)
// Schlick 1994, "An Inexpensive BRDF Model for Physically-Based Rendering" (F, G)
// Lambert 1760, "Photometria" (diffuse albedo / PI)
// LearnOpenGL, PBR/Lighting (exact combination, kD and the EPSILON guard)
//
// Mirror: src/math/brdf.ts (cookTorrance) — change both together.

#ifndef BRDF_COOK_TORRANCE_GLSL
#define BRDF_COOK_TORRANCE_GLSL

#include "common/constants.glsl"
#include "brdf/fresnel.glsl"
#include "brdf/distribution.glsl"
#include "brdf/geometry.glsl"

vec3 cookTorrance(vec3 N, vec3 V, vec3 L, vec3 albedo, float metallic, float roughness) {
  float NdotL = max(dot(N, L), 0.0);
  if (NdotL <= 0.0) {
    return vec3(0.0);
  }
  vec3 H = normalize(V + L);
  float NdotV = max(dot(N, V), 0.0);
  float NdotH = max(dot(N, H), 0.0);
  float VdotH = max(dot(V, H), 0.0);

  vec3 F0 = F0_metallic(albedo, metallic);
  vec3 F = F_Schlick(VdotH, F0);
  float D = D_GGX(NdotH, roughness);
  float G = G_Smith(NdotV, NdotL, roughness);

  vec3 specular = (D * G * F) / (4.0 * NdotV * NdotL + EPSILON);
  vec3 kD = (vec3(1.0) - F) * (1.0 - metallic);
  vec3 diffuse = kD * albedo / PI;

  return (diffuse + specular) * NdotL;
}

#endif // BRDF_COOK_TORRANCE_GLSL
