// environment/sampling.glsl -- low-discrepancy GGX importance sampling, shared by the
// prefilter and the split-sum LUT.
//
//   vec2 hammersley(int i, int n)                 point i of n: (i / n, radical inverse of i)
//   vec3 importanceSampleGgx(vec2 xi, vec3 N, float alpha)
//        half vector H around N with pdf(H) = D(H) (N·H); cosθ = sqrt((1 - ξ2) / (1 + (α² - 1) ξ2))
// Reference: Karis 2013, "Real Shading in Unreal Engine 4" (ImportanceSampleGGX, Hammersley);
//   Walter et al. 2007 (GGX sampling); Hammersley point set: Dammertz 2012, "Hammersley points
//   on the hemisphere" (radical inverse by bit reversal).
// Mirror: src/math/ibl.ts (hammersley, importanceSampleGgx) -- change both together.

#ifndef ENVMAP_SAMPLING_GLSL
#define ENVMAP_SAMPLING_GLSL

#include "common/constants.glsl"

vec2 hammersley(int i, int n) {
  uint b = uint(i);
  b = (b << 16u) | (b >> 16u);
  b = ((b & 0x55555555u) << 1u) | ((b & 0xAAAAAAAAu) >> 1u);
  b = ((b & 0x33333333u) << 2u) | ((b & 0xCCCCCCCCu) >> 2u);
  b = ((b & 0x0F0F0F0Fu) << 4u) | ((b & 0xF0F0F0F0u) >> 4u);
  b = ((b & 0x00FF00FFu) << 8u) | ((b & 0xFF00FF00u) >> 8u);
  return vec2(float(i) / float(n), float(b) * 2.3283064365386963e-10);
}

vec3 importanceSampleGgx(vec2 xi, vec3 N, float alpha) {
  float phi = 2.0 * PI * xi.x;
  float cosTheta = sqrt((1.0 - xi.y) / (1.0 + (alpha * alpha - 1.0) * xi.y));
  float sinTheta = sqrt(max(0.0, 1.0 - cosTheta * cosTheta));
  vec3 h = vec3(sinTheta * cos(phi), sinTheta * sin(phi), cosTheta);
  vec3 up = abs(N.z) < 0.999 ? vec3(0.0, 0.0, 1.0) : vec3(1.0, 0.0, 0.0);
  vec3 tx = normalize(cross(up, N));
  vec3 ty = cross(N, tx);
  return normalize(tx * h.x + ty * h.y + N * h.z);
}

#endif
