// environment/prefilter.glsl -- one level of the prefiltered specular mip chain: the source
// radiance convolved with the GGX lobe around R, under the split-sum assumption N = V = R.
//
//   vec3 prefilteredRadiance(samplerCube source, vec3 R, float roughness, float sourceSize, int count)
//     Σ L(l_k) (N·l_k) / Σ (N·l_k) over `count` GGX-sampled half vectors (Karis 2013, eq. 8-9)
//     Filtered importance sampling: each sample reads the source's mip whose texel matches the
//     sample's solid angle, lod = ½ log2(Ωs / Ωp) with Ωs = 1 / (count · pdf(l)),
//     pdf(l) = D(h) (N·h) / (4 (v·h)) = D / 4 here, Ωp = 4π / (6 · size²)
//     (Křivánek and Colbert 2008, "Real-time Shading with Filtered Importance Sampling", GPU Gems 3
//     ch. 20; KhronosGroup/glTF-Sample-Viewer ibl_filtering.frag computeLod uses the same original
//     formulation; Babylon's +1 bias blurs measurably more than the reference, see src/math/ibl.ts).
//   Roughness 0 reads the source unfiltered.
// Mirror: src/math/ibl.ts (prefilter) -- change both together.

#ifndef ENVMAP_PREFILTER_GLSL
#define ENVMAP_PREFILTER_GLSL

#include "brdf/distribution.glsl"
#include "environment/sampling.glsl"

vec3 prefilteredRadiance(samplerCube source, vec3 R, float roughness, float sourceSize, int count) {
  if (roughness <= 0.0) return textureLod(source, R, 0.0).rgb;
  float alpha = roughness * roughness;
  float texelSolidAngle = 4.0 * PI / (6.0 * sourceSize * sourceSize);
  vec3 sum = vec3(0.0);
  float weight = 0.0;
  for (int i = 0; i < count; i++) {
    vec3 H = importanceSampleGgx(hammersley(i, count), R, alpha);
    float NdotH = dot(R, H);
    vec3 L = 2.0 * NdotH * H - R;
    float NdotL = dot(R, L);
    if (NdotL <= 0.0) continue;
    float pdf = D_GGX(NdotH, roughness) * 0.25;
    float sampleSolidAngle = 1.0 / (float(count) * pdf + 1e-6);
    float lod = max(0.5 * log2(sampleSolidAngle / texelSolidAngle), 0.0);
    sum += textureLod(source, L, lod).rgb * NdotL;
    weight += NdotL;
  }
  return sum / max(weight, 1e-6);
}

#endif
