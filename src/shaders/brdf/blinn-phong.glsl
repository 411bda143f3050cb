// brdf/blinn-phong.glsl — classic (empirical) Blinn-Phong shading, kept as the
// thesis' Phong comparison model (Figures 11-12) next to Cook-Torrance.
// Deliberately NOT energy-conserving and NOT normalised: no 1/PI on the diffuse
// term and no (n+8)/(8 PI) factor on the lobe, so it looks like the textbook
// model the thesis compares against.
//
// vec3 blinnPhong(vec3 N, vec3 V, vec3 L, vec3 albedo, float shininess, float specularStrength)
//   in:  N, V, L unit normal / to-viewer / to-light vectors; albedo linear RGB;
//        shininess  Blinn-Phong exponent; specularStrength scalar weight (white highlight)
//   out: albedo * NdotL + specularStrength * pow(NdotH, shininess),
//        H = normalize(V + L); returns vec3(0) when NdotL <= 0 (specular gated,
//        not multiplied, by NdotL)
// float shininessFromRoughness(float roughness)
//   in:  perceptual roughness [0,1]
//   out: 2 / max(roughness^4, 1e-4) - 2, clamped to [1, 2048]
//        (Blinn-Phong exponent matching a Beckmann/GGX lobe of alpha = roughness^2)
//
// Phong 1975, "Illumination for Computer Generated Pictures"
// Blinn 1977, "Models of Light Reflection for Computer Synthesized Pictures"
// Blinn-Phong <-> Beckmann mapping n = 2/alpha^2 - 2: Walter et al. 2007,
//   "Microfacet Models for Refraction through Rough Surfaces";
//   Karis 2013, "Specular BRDF Reference" (graphicrants.blogspot.com)
//
// Mirror: src/math/brdf.ts (blinnPhong, shininessFromRoughness) — change both together.

#ifndef BRDF_BLINN_PHONG_GLSL
#define BRDF_BLINN_PHONG_GLSL

vec3 blinnPhong(vec3 N, vec3 V, vec3 L, vec3 albedo, float shininess, float specularStrength) {
  float NdotL = max(dot(N, L), 0.0);
  if (NdotL <= 0.0) {
    return vec3(0.0);
  }
  vec3 H = normalize(V + L);
  float NdotH = max(dot(N, H), 0.0);
  vec3 diffuse = albedo * NdotL;
  vec3 specular = vec3(specularStrength * pow(NdotH, shininess));
  return diffuse + specular;
}

float shininessFromRoughness(float roughness) {
  float r2 = roughness * roughness;
  float a2 = max(r2 * r2, 1e-4);
  return clamp(2.0 / a2 - 2.0, 1.0, 2048.0);
}

#endif // BRDF_BLINN_PHONG_GLSL
