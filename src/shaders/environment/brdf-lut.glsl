// environment/brdf-lut.glsl -- the split-sum BRDF term: the directional albedo of the GGX
// specular lobe split into the scale A and bias B of F0, so that ∫ f_spec (n·l) dl = F0·A + B.
//
//   vec2 integrateSplitSum(float NdotV, float roughness, int count)  -> (A, B)
//     A = (1/N) Σ (1 - Fc) G_vis,  B = (1/N) Σ Fc G_vis,  Fc = (1 - v·h)^5,
//     G_vis = G (v·h) / ((n·h)(n·v)), G Smith-Schlick-GGX with k = α/2 for image-based light
// Reference: Karis 2013, "Real Shading in Unreal Engine 4" (IntegrateBRDF, k = α/2);
//   KhronosGroup/glTF-Sample-Viewer ibl_filtering.frag (LUT computed on the GPU).
// Mirror: src/math/ibl.ts (integrateSplitSum) -- change both together.

#ifndef ENVMAP_BRDF_LUT_GLSL
#define ENVMAP_BRDF_LUT_GLSL

#include "brdf/geometry.glsl"
#include "environment/sampling.glsl"

vec2 integrateSplitSum(float NdotV, float roughness, int count) {
  vec3 V = vec3(sqrt(1.0 - NdotV * NdotV), 0.0, NdotV);
  vec3 N = vec3(0.0, 0.0, 1.0);
  float alpha = roughness * roughness;
  float k = alpha * 0.5;
  vec2 ab = vec2(0.0);
  for (int i = 0; i < count; i++) {
    vec3 H = importanceSampleGgx(hammersley(i, count), N, alpha);
    float VdotH = dot(V, H);
    vec3 L = 2.0 * VdotH * H - V;
    float NdotL = L.z;
    if (NdotL <= 0.0) continue;
    float NdotH = max(H.z, 0.0);
    VdotH = max(VdotH, 0.0);
    float G = G_SchlickGGX(NdotV, k) * G_SchlickGGX(NdotL, k);
    float Gvis = G * VdotH / (NdotH * NdotV);
    float Fc = pow(1.0 - VdotH, 5.0);
    ab += vec2(1.0 - Fc, Fc) * Gvis;
  }
  return ab / float(count);
}

#endif
