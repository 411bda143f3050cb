// brdf/geometry.glsl — geometric shadowing/masking of the microfacets.
//
// float G_SchlickGGX(float NdotX, float k)
//   in:  NdotX  cosine between normal and view or light vector, in [0,1]
//        k      Schlick remapping of roughness
//   out: G1 = NdotX / (NdotX (1 - k) + k)
// float G_Smith(float NdotV, float NdotL, float roughness)
//   in:  NdotV, NdotL in [0,1]; perceptual roughness in [0,1]
//   out: G = G1(NdotV) * G1(NdotL), with k = (roughness + 1)^2 / 8
//        (the "direct lighting" remapping for point/directional lights;
//        image-based lighting would use k = roughness^4 / 2 instead)
//
// Smith 1967, "Geometrical shadowing of a random rough surface"
// Schlick 1994, "An Inexpensive BRDF Model for Physically-Based Rendering"
// k = (roughness + 1)^2 / 8: Karis 2013, "Real Shading in Unreal Engine 4"
// LearnOpenGL, PBR/Theory (GeometrySchlickGGX, GeometrySmith)
//
// Mirror: src/math/brdf.ts (geometrySchlickGGX, geometrySmith) — change both together.

#ifndef BRDF_GEOMETRY_GLSL
#define BRDF_GEOMETRY_GLSL

float G_SchlickGGX(float NdotX, float k) {
  return NdotX / (NdotX * (1.0 - k) + k);
}

float G_Smith(float NdotV, float NdotL, float roughness) {
  float r = roughness + 1.0;
  float k = (r * r) / 8.0;
  return G_SchlickGGX(NdotV, k) * G_SchlickGGX(NdotL, k);
}

#endif // BRDF_GEOMETRY_GLSL
