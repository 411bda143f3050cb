// brdf/terms.glsl -- the Cook-Torrance terms of one light, kept apart for the teaching views and
// the pixel inspector (the lit image itself uses brdf/cook-torrance.glsl, the same formulas).
//
// BrdfTerms cookTorranceTerms(vec3 N, vec3 V, vec3 L, vec3 albedo, float metallic, float roughness)
//   in:  N, V, L unit normal / to-viewer / to-light; albedo linear RGB; metallic; perceptual roughness
//   out: NdotL, NdotV, NdotH, VdotH (clamped to >= 0); D = D_GGX(NdotH), G = G_Smith(NdotV, NdotL),
//        F = F_Schlick(VdotH, F0); kd = (1 - F)(1 - metallic);
//        diffuse = kd albedo / PI * NdotL, specular = D G F / (4 NdotV NdotL + EPSILON) * NdotL
//        (both 0 where NdotL <= 0): diffuse + specular == cookTorrance(N, V, L, ...).
// float D_GGXPeak(float roughness)  D_GGX at NdotH = 1, 1 / (PI alpha^2): the D view's white.
// References: as brdf/cook-torrance.glsl (Cook and Torrance 1982; Walter et al. 2007; Schlick
//   1994; LearnOpenGL, PBR/Lighting).
// Mirror: src/math/brdf.ts (cookTorranceTerms) -- change both together.

#ifndef BRDF_TERMS_GLSL
#define BRDF_TERMS_GLSL

#include "common/constants.glsl"
#include "brdf/fresnel.glsl"
#include "brdf/distribution.glsl"
#include "brdf/geometry.glsl"

struct BrdfTerms {
  float NdotL;
  float NdotV;
  float NdotH;
  float VdotH;
  float D;
  float G;
  vec3 F;
  vec3 kd;
  vec3 diffuse;   // times the light's radiance: outgoing radiance
  vec3 specular;
};

BrdfTerms cookTorranceTerms(vec3 N, vec3 V, vec3 L, vec3 albedo, float metallic, float roughness) {
  BrdfTerms t;
  vec3 H = normalize(V + L);
  t.NdotL = max(dot(N, L), 0.0);
  t.NdotV = max(dot(N, V), 0.0);
  t.NdotH = max(dot(N, H), 0.0);
  t.VdotH = max(dot(V, H), 0.0);
  t.D = D_GGX(t.NdotH, roughness);
  t.G = G_Smith(t.NdotV, t.NdotL, roughness);
  t.F = F_Schlick(t.VdotH, F0_metallic(albedo, metallic));
  t.kd = (vec3(1.0) - t.F) * (1.0 - metallic);
  float lit = t.NdotL > 0.0 ? 1.0 : 0.0;
  t.diffuse = lit * t.kd * albedo / PI * t.NdotL;
  t.specular = lit * (t.D * t.G * t.F) / (4.0 * t.NdotV * t.NdotL + EPSILON) * t.NdotL;
  return t;
}

float D_GGXPeak(float roughness) {
  return D_GGX(1.0, roughness);
}

#endif // BRDF_TERMS_GLSL
