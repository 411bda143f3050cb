// material/gltf-material.glsl -- the material inputs of a fragment: the glTF 2.0
// metallic-roughness material (factors × texels × vertex colour) or, with MATERIAL_OVERRIDE,
// the plain override material of the schema, as the SurfacePoint the layers and the lights use.
//
//   GltfFactors     the material's constant factors (emissive: emissiveFactor · emissive_strength)
//   GltfTexels      what the variant's textures return at the fragment (linear: the base colour
//                   and emissive textures are sRGB textures); whiteTexels() for the slots the
//                   primitive has no texture in, so factor × texel is the factor exactly
//   PlainMaterial   the override material: albedo, metallic, roughness, ao
//   gltfBaseColor(f, t, vertexColor)       baseColorFactor · COLOR_0 · baseColorTexture
//   gltfEmissive(f, t)                     emissiveFactor · emissiveTexture
//   gltfAlpha(baseAlpha)                   the coverage written out: baseAlpha for
//                                          ALPHA_MODE_BLEND, else 1
//   materialSurface(P, N, V, base, f, t, plain)
//                   albedo = base.rgb, metallic = clamp(metallicFactor · texel.b, 0, 1),
//                   roughness = clamp(roughnessFactor · texel.g, 0.02, 1),
//                   ao = 1 + occlusionStrength · (occlusion - 1); or the plain material
// Reference: glTF 2.0 specification, section 3.9 (materials: metallic-roughness, occlusion,
//   emissive, alpha modes); KHR_materials_emissive_strength.

#ifndef MATERIAL_GLTF_MATERIAL_GLSL
#define MATERIAL_GLTF_MATERIAL_GLSL

#include "material/surface-point.glsl"

struct GltfFactors {
  vec4 baseColor;
  float metallic;
  float roughness;
  float normalScale;
  float occlusionStrength;
  vec3 emissive;
};

struct GltfTexels {
  vec4 baseColor;
  vec4 metallicRoughness; // glTF: green = roughness, blue = metallic
  float occlusion;        // red
  vec3 emissive;
};

struct PlainMaterial {
  vec3 albedo;
  float metallic;
  float roughness;
  float ao;
};

GltfTexels whiteTexels() {
  return GltfTexels(vec4(1.0), vec4(1.0), 1.0, vec3(1.0));
}

vec4 gltfBaseColor(GltfFactors f, GltfTexels t, vec4 vertexColor) {
  return f.baseColor * vertexColor * t.baseColor;
}

vec3 gltfEmissive(GltfFactors f, GltfTexels t) {
  return f.emissive * t.emissive;
}

float gltfAlpha(float baseAlpha) {
#if ALPHA_MODE == ALPHA_MODE_BLEND
  return baseAlpha;
#else
  return 1.0;
#endif
}

SurfacePoint materialSurface(vec3 position, vec3 N, vec3 V, vec4 baseColor, GltfFactors f, GltfTexels t, PlainMaterial plain) {
  SurfacePoint s;
  s.position = position;
  s.N = N;
  s.V = V;
#ifdef MATERIAL_OVERRIDE
  s.albedo = plain.albedo;
  s.metallic = plain.metallic;
  s.roughness = plain.roughness;
  s.ao = plain.ao;
#else
  s.albedo = baseColor.rgb;
  s.metallic = clamp(f.metallic * t.metallicRoughness.b, 0.0, 1.0);
  s.roughness = clamp(f.roughness * t.metallicRoughness.g, 0.02, 1.0);
  s.ao = 1.0 + f.occlusionStrength * (t.occlusion - 1.0);
#endif
  return s;
}

#endif
