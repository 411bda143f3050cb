// brdf/distribution.glsl — normal distribution function (NDF) of the microfacets.
//
// float D_GGX(float NdotH, float perceptualRoughness)
//   in:  NdotH                cosine between surface normal and half vector, in [0,1]
//        perceptualRoughness  perceptual roughness in [0,1]; alpha = perceptualRoughness^2
//   out: D = a^2 / (PI * (NdotH^2 (a^2 - 1) + 1)^2), normalised so that
//        the hemisphere integral of D(h) (n.h) dw equals 1
//
// Walter et al. 2007, "Microfacet Models for Refraction through Rough Surfaces" (GGX)
// Trowbridge and Reitz 1975, "Average irregularity representation of a rough surface"
// alpha = roughness^2 remapping: Burley 2012, "Physically-Based Shading at Disney"
// LearnOpenGL, PBR/Theory (DistributionGGX)
//
// Mirror: src/math/brdf.ts (distributionGGX) — change both together.

#ifndef BRDF_DISTRIBUTION_GLSL
#define BRDF_DISTRIBUTION_GLSL

#include "common/constants.glsl"

float D_GGX(float NdotH, float perceptualRoughness) {
  float a = perceptualRoughness * perceptualRoughness;
  float a2 = a * a;
  float NdotH2 = NdotH * NdotH;
  float denom = NdotH2 * (a2 - 1.0) + 1.0;
  return a2 / (PI * denom * denom);
}

#endif // BRDF_DISTRIBUTION_GLSL
