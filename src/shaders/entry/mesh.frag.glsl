#version 300 es
// Mesh fragment stage: glTF metallic-roughness material (or the plain override material),
// then the four point lights through Cook-Torrance or Blinn-Phong, ambient, exposure,
// tone mapping and sRGB encoding.
//
// Variant defines: HAS_UV0/1, HAS_TANGENTS, HAS_COLOR_0, HAS_*_MAP with *_UV (0|1),
// ALPHA_MODE (0 opaque, 1 mask, 2 blend), DOUBLE_SIDED, MATERIAL_OVERRIDE, SHADING
// (0 PBR, 1 Blinn-Phong), TONEMAP (0 none, 1 Reinhard, 2 ACES, 3 PBR Neutral), UNLIT_FLAT.

precision highp float;

#include "common/constants.glsl"
#include "common/color.glsl"
#include "common/tonemap.glsl"
#include "material/textures.glsl"
#include "material/normal.glsl"
#include "lighting/point-lights.glsl"

in vec3 v_worldPosition;
in vec3 v_modelPosition;
in vec3 v_normal;
#ifdef HAS_UV0
in vec2 v_uv0;
#endif
#ifdef HAS_UV1
in vec2 v_uv1;
#endif
#ifdef HAS_TANGENTS
in vec4 v_tangent;
#endif
#ifdef HAS_COLOR_0
in vec4 v_color;
#endif

uniform vec3 u_cameraPosition;

// glTF material
uniform vec4 u_baseColorFactor;
uniform float u_metallicFactor;
uniform float u_roughnessFactor;
uniform float u_normalScale;
uniform float u_occlusionStrength;
uniform vec3 u_emissive; // emissiveFactor · emissive_strength
uniform float u_alphaCutoff;
#ifdef HAS_BASECOLOR_MAP
uniform sampler2D u_baseColorMap;
uniform mat3 u_baseColorUvTransform;
#endif
#ifdef HAS_METALLIC_ROUGHNESS_MAP
uniform sampler2D u_metallicRoughnessMap;
uniform mat3 u_metallicRoughnessUvTransform;
#endif
#ifdef HAS_NORMAL_MAP
uniform sampler2D u_normalMap;
uniform mat3 u_normalUvTransform;
#endif
#ifdef HAS_OCCLUSION_MAP
uniform sampler2D u_occlusionMap;
uniform mat3 u_occlusionUvTransform;
#endif
#ifdef HAS_EMISSIVE_MAP
uniform sampler2D u_emissiveMap;
uniform mat3 u_emissiveUvTransform;
#endif

// Override material (schema: albedo, metallic, roughness, ao)
uniform vec3 u_albedo;
uniform float u_metallic;
uniform float u_roughness;
uniform float u_ao;

// Lights and rendering (schema)
uniform bool u_lightOn[LIGHT_COUNT];
uniform vec3 u_lightPosition[LIGHT_COUNT];
uniform vec3 u_lightColor[LIGHT_COUNT];
uniform float u_lightIntensity[LIGHT_COUNT];
uniform float u_ambient;
uniform float u_exposure;

out vec4 fragColor;

void main() {
#ifdef UNLIT_FLAT
  fragColor = vec4(0.8, 0.8, 0.8, 1.0);
  return;
#endif

#ifdef HAS_UV0
  vec2 uv0 = v_uv0;
#else
  vec2 uv0 = vec2(0.0);
#endif
#ifdef HAS_UV1
  vec2 uv1 = v_uv1;
#else
  vec2 uv1 = vec2(0.0);
#endif

  vec3 N = normalize(v_normal);
#ifdef DOUBLE_SIDED
  if (!gl_FrontFacing) N = -N;
#endif

  vec4 baseColor = u_baseColorFactor;
#ifdef HAS_COLOR_0
  baseColor *= v_color;
#endif
#ifdef HAS_BASECOLOR_MAP
  // SRGB8_ALPHA8 texture: the sampler returns linear values, filtered in linear space.
  baseColor *= texture(u_baseColorMap, transformUv(u_baseColorUvTransform, pickUv(BASECOLOR_UV, uv0, uv1)));
#endif
#if ALPHA_MODE == 1
  if (baseColor.a < u_alphaCutoff) discard;
#endif

  float metallic = u_metallicFactor;
  float roughness = u_roughnessFactor;
#ifdef HAS_METALLIC_ROUGHNESS_MAP
  vec4 mr = texture(u_metallicRoughnessMap, transformUv(u_metallicRoughnessUvTransform, pickUv(METALLIC_ROUGHNESS_UV, uv0, uv1)));
  roughness *= mr.g; // glTF: green = roughness, blue = metallic
  metallic *= mr.b;
#endif

  float ao = 1.0;
#ifdef HAS_OCCLUSION_MAP
  float occlusion = texture(u_occlusionMap, transformUv(u_occlusionUvTransform, pickUv(OCCLUSION_UV, uv0, uv1))).r;
  ao = 1.0 + u_occlusionStrength * (occlusion - 1.0);
#endif

#ifdef HAS_NORMAL_MAP
  vec2 normalUv = transformUv(u_normalUvTransform, pickUv(NORMAL_UV, uv0, uv1));
#ifdef HAS_TANGENTS
  vec4 tangent = v_tangent;
#ifdef DOUBLE_SIDED
  if (!gl_FrontFacing) tangent.xyz = -tangent.xyz;
#endif
  mat3 tbn = tbnFromTangent(N, tangent);
#else
  mat3 tbn = tbnFromDerivatives(N, v_worldPosition, normalUv);
#endif
  N = perturbNormal(tbn, texture(u_normalMap, normalUv).rgb, u_normalScale);
#endif

  vec3 emissive = u_emissive;
#ifdef HAS_EMISSIVE_MAP
  emissive *= texture(u_emissiveMap, transformUv(u_emissiveUvTransform, pickUv(EMISSIVE_UV, uv0, uv1))).rgb; // sRGB texture
#endif

  SurfacePoint s;
  s.position = v_worldPosition;
  s.N = N;
  s.V = normalize(u_cameraPosition - v_worldPosition);
#ifdef MATERIAL_OVERRIDE
  s.albedo = u_albedo;
  s.metallic = u_metallic;
  s.roughness = u_roughness;
  s.ao = u_ao;
#else
  s.albedo = baseColor.rgb;
  s.metallic = clamp(metallic, 0.0, 1.0);
  s.roughness = clamp(roughness, 0.02, 1.0);
  s.ao = ao;
#endif

  vec3 color = u_ambient * s.albedo * s.ao
             + shadePointLights(s, u_lightOn, u_lightPosition, u_lightColor, u_lightIntensity)
             + emissive;

  color = toneMap(color, u_exposure);
#if ALPHA_MODE == 2
  float alpha = baseColor.a;
#else
  float alpha = 1.0;
#endif
  fragColor = vec4(linearToSrgb(color) * alpha, alpha); // premultiplied for the canvas
}
