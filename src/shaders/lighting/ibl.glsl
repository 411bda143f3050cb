// lighting/ibl.glsl -- image-based light from the prefiltered environment: what the
// surroundings reflect towards the eye, diffuse and specular, replacing the constant ambient.
//
//   vec3 shIrradiance(vec3 sh[9], vec3 n)
//     E(n)/π = Σ ĉ_i Y_i(n) (the basis of environment/sh9.glsl, written out); the coefficients arrive already convolved with the clamped cosine,
//     ĉ_i = (Â_l / π) L_i, Â_0 = π, Â_1 = 2π/3, Â_2 = π/4 (Ramamoorthi and Hanrahan 2001, eq. 8-12)
//   vec3 environmentLight(SurfacePoint s, samplerCube specular, float maxLod, sampler2D brdfLut,
//                         vec3 sh[9], mat3 toEnvironment)
//     in:  s (N, V, albedo, metallic, roughness), the prefiltered cube (mip m = roughness · maxLod),
//          the split-sum LUT (A, B) at (n·v, roughness), the SH9 irradiance, the rotation from the
//          world frame to the environment's
//     out: outgoing radiance towards V (before AO, intensity, exposure)
//   Specular: prefiltered(R, roughness) · (k_S A + B), the split sum (Karis 2013, "Real Shading
//     in Unreal Engine 4"), with the roughness-dependent Fresnel
//     k_S = F0 + (max(1 - roughness, F0) - F0)(1 - n·v)^5 (Fdez-Agüera 2019).
//   Multiple scattering: E_ss = A + B, E_ms = 1 - E_ss, F_avg = F0 + (1 - F0)/21,
//     F_ms E_ms = E_ms · F_ss E_ss · F_avg / (1 - F_avg E_ms), lit by the irradiance
//     (Fdez-Agüera 2019, "A Multiple-Scattering Microfacet Model for Real-Time Image-based
//     Lighting", JCGT 8(1), eq. 10-16; as in KhronosGroup/glTF-Sample-Viewer ibl.glsl and
//     google/filament, and B. Oliveira, "Image Based Lighting", bruop.github.io/ibl).
//   Diffuse: k_D = albedo (1 - metallic)(1 - (F_ss E_ss + F_ms E_ms)), lit by the irradiance
//     (Fdez-Agüera 2019, eq. 17: what the specular lobe does not take).
// Mirror: src/math/ibl.ts (environmentReflectance, shIrradiance) -- change both together.

#ifndef LIGHTING_IBL_GLSL
#define LIGHTING_IBL_GLSL

#include "brdf/fresnel.glsl"
#include "material/surface-point.glsl"

// Σ ĉ_i Y_i(n) written out (no loop, no branches: cheaper per pixel than shBasis(i, n)).
vec3 shIrradiance(vec3 sh[9], vec3 n) {
  vec3 e = sh[0] * 0.282095
         + 0.488603 * (sh[1] * n.y + sh[2] * n.z + sh[3] * n.x)
         + 1.092548 * (sh[4] * n.x * n.y + sh[5] * n.y * n.z + sh[7] * n.x * n.z)
         + sh[6] * (0.315392 * (3.0 * n.z * n.z - 1.0))
         + sh[8] * (0.546274 * (n.x * n.x - n.y * n.y));
  return max(e, vec3(0.0));
}

vec3 environmentLight(SurfacePoint s, samplerCube specular, float maxLod, sampler2D brdfLut, vec3 sh[9], mat3 toEnvironment) {
  float NdotV = clamp(dot(s.N, s.V), 1e-4, 1.0);
  vec3 R = toEnvironment * reflect(-s.V, s.N);
  vec3 n = toEnvironment * s.N;
  vec2 ab = texture(brdfLut, vec2(NdotV, s.roughness)).rg;
  vec3 F0 = F0_metallic(s.albedo, s.metallic);

  vec3 Fr = max(vec3(1.0 - s.roughness), F0) - F0;
  vec3 kS = F0 + Fr * pow(1.0 - NdotV, 5.0);
  vec3 FssEss = kS * ab.x + ab.y;
  float Ems = 1.0 - (ab.x + ab.y);
  vec3 Favg = F0 + (1.0 - F0) / 21.0;
  vec3 FmsEms = Ems * FssEss * Favg / (1.0 - Favg * Ems);
  vec3 kD = s.albedo * (1.0 - s.metallic) * (1.0 - FssEss - FmsEms);

  vec3 radiance = textureLod(specular, R, s.roughness * maxLod).rgb;
  vec3 irradiance = shIrradiance(sh, n);
  return FssEss * radiance + (FmsEms + kD) * irradiance;
}

#endif
