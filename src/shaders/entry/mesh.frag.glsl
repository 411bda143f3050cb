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
#ifdef PROCEDURAL
#include "noise/field.glsl"
#include "material/layers.glsl"
#include "bump/height.glsl"
#include "bump/perturb.glsl"
#include "studies/clouds.glsl"
#include "studies/sun.glsl"
#include "studies/marble.glsl"
#include "studies/water.glsl"
#endif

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

#ifdef PROCEDURAL
// The noise field (schema group Noise) and its layers; see src/params/procedural.ts.
uniform float u_time;
// The model's bounding sphere in its own units: normalised model space → the file's units.
uniform vec3 u_modelOrigin;
uniform float u_modelRadius;
uniform float u_noiseScale;
uniform vec3 u_noiseOffset;
uniform int u_noiseSeed;
uniform vec3 u_noiseFlow;
uniform float u_frequency;
uniform float u_amplitude;
uniform float u_persistence;
uniform float u_lacunarity;
uniform float u_marbleFrequency;
uniform float u_marbleDistortion;
uniform vec3 u_dirtColor;
uniform float u_dirtAmount, u_dirtContrast, u_dirtBias;
uniform float u_roughnessTarget;
uniform float u_roughnessAmount, u_roughnessContrast, u_roughnessBias;
uniform float u_albedoAmount, u_albedoContrast, u_albedoBias;
uniform float u_metallicTarget;
uniform float u_metallicAmount, u_metallicContrast, u_metallicBias;
uniform float u_bumpThreshold;
uniform float u_bumpStrength;
uniform vec3 u_reliefColor;
uniform float u_reliefAmount, u_reliefSharpness, u_reliefRoughness, u_reliefMetallic;
// Nature studies (schema group "Nature study").
uniform vec3 u_skyColor, u_cloudColor;
uniform float u_cloudCover, u_cloudSoftness;
uniform vec3 u_sunColorA, u_sunColorB;
uniform float u_sunIntensity, u_limbDarkening;
uniform vec3 u_marbleColorA, u_marbleColorB;
uniform float u_marbleSharpness;
uniform vec3 u_waterColor;
#endif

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

#ifdef PROCEDURAL
  // ---- Procedural imperfections: one noise field, every layer (thesis chapter 3) ----------
#if NOISE_SPACE == 2
  vec3 p = vec3(uv0, 0.0);
#elif NOISE_SPACE == 1
  vec3 p = v_modelPosition * u_modelRadius + u_modelOrigin; // the file's own units (metres in glTF)
#else
  vec3 p = v_modelPosition;
#endif
  p = p * u_noiseScale + u_noiseOffset + u_time * u_noiseFlow;
#ifdef BAND_LIMIT
  float footprint = max(length(dFdx(p)), length(dFdy(p)));
#else
  float footprint = 0.0;
#endif
  NoiseParams np;
  np.frequency = u_frequency;
  np.amplitude = u_amplitude;
  np.persistence = u_persistence;
  np.lacunarity = u_lacunarity;
  np.marbleAxis = MARBLE_AXIS == 0 ? vec3(1.0, 0.0, 0.0) : (MARBLE_AXIS == 1 ? vec3(0.0, 1.0, 0.0) : vec3(0.0, 0.0, 1.0));
  np.marbleFrequency = u_marbleFrequency;
  np.marbleDistortion = u_marbleDistortion;
  np.seed = u_noiseSeed; // a lattice shift inside the hash (noise/field.glsl), not an offset of p
#ifdef NOISE_GRADIENT
  NoiseField field = noiseField(p, np, footprint);
#else
  NoiseField field = noiseFieldValue(p, np, footprint);
#endif

#ifdef DIRT_LAYER
  s.albedo = mix(s.albedo, u_dirtColor, layerWeight(fieldFractal(field, DIRT_FRACTAL).x, u_dirtAmount, u_dirtContrast, u_dirtBias));
#endif
#ifdef ALBEDO_LAYER
  s.albedo = albedoNoise(s.albedo, fieldFractal(field, ALBEDO_FRACTAL).x, u_albedoAmount, u_albedoContrast, u_albedoBias);
#endif
#ifdef ROUGHNESS_LAYER
  s.roughness = mix(s.roughness, u_roughnessTarget, layerWeight(fieldFractal(field, ROUGHNESS_FRACTAL).x, u_roughnessAmount, u_roughnessContrast, u_roughnessBias));
#endif
#ifdef METALLIC_LAYER
  s.metallic = mix(s.metallic, u_metallicTarget, layerWeight(fieldFractal(field, METALLIC_FRACTAL).x, u_metallicAmount, u_metallicContrast, u_metallicBias));
#endif

#ifdef BUMP_THRESHOLD
  float threshold = u_bumpThreshold;
#else
  float threshold = 1e9; // "none": every point is perturbed
#endif
  vec4 heightSource = fieldFractal(field, BUMP_FRACTAL);
  vec4 height = clampHeight(heightSource, threshold);
#ifdef BUMP_INVERT
  height = -height;
#endif
#ifdef BUMP_LAYER
#if BUMP_METHOD == 1
  // The thesis' method: the height at four screen-space neighbours (four more field evaluations).
  float hl = clampHeight(fieldFractal(noiseFieldValue(p - dFdx(p), np, footprint), BUMP_FRACTAL), threshold).x;
  float hr = clampHeight(fieldFractal(noiseFieldValue(p + dFdx(p), np, footprint), BUMP_FRACTAL), threshold).x;
  float hd = clampHeight(fieldFractal(noiseFieldValue(p - dFdy(p), np, footprint), BUMP_FRACTAL), threshold).x;
  float hu = clampHeight(fieldFractal(noiseFieldValue(p + dFdy(p), np, footprint), BUMP_FRACTAL), threshold).x;
#ifdef BUMP_INVERT
  hl = -hl; hr = -hr; hd = -hd; hu = -hu;
#endif
  s.N = bumpNormalThesis(s.N, v_worldPosition, p, hl, hr, hd, hu, u_bumpStrength);
#elif NOISE_SPACE == 2
  s.N = bumpNormalSurfaceGradient(s.N, v_worldPosition, dot(height.yzw, dFdx(p)), dot(height.yzw, dFdy(p)), u_bumpStrength);
#else
  s.N = bumpNormalAnalytic(s.N, height.yzw, u_bumpStrength);
#endif
#endif

#ifdef RELIEF_LAYER
#ifdef BUMP_THRESHOLD
  float reliefLevel = threshold;
#else
  float reliefLevel = 0.0; // unclamped height: colour the valleys below zero
#endif
  float relief = u_reliefAmount * reliefMask(heightSource.x, reliefLevel, u_reliefSharpness);
  s.albedo = mix(s.albedo, u_reliefColor, relief);
  s.roughness = mix(s.roughness, u_reliefRoughness, relief);
  s.metallic = mix(s.metallic, u_reliefMetallic, relief);
#else
  float relief = 0.0;
#endif

  // ---- Nature studies (thesis chapter 1) ---------------------------------------------------
#if STUDY == 1
  fragColor = vec4(linearToSrgb(cloudsColor(field.fbm.x, u_skyColor, u_cloudColor, u_cloudCover, u_cloudSoftness)), 1.0);
  return;
#elif STUDY == 2
  vec3 sun = sunColor(field.turbulence.x, u_sunColorA, u_sunColorB, u_sunIntensity) * limbDarkening(dot(s.N, s.V), u_limbDarkening);
  fragColor = vec4(linearToSrgb(toneMap(sun, u_exposure)), 1.0);
  return;
#elif STUDY == 3
  s.albedo = marbleAlbedo(field.marble.x, u_marbleColorA, u_marbleColorB, u_marbleSharpness);
#elif STUDY == 4
  s.albedo = u_waterColor;
  s.metallic = 0.0;
#endif

#if DEBUG_VIEW > 0
  vec3 debugColor;
#if DEBUG_VIEW == 1
  debugColor = vec3(field.fbm.x * 0.5 + 0.5);
#elif DEBUG_VIEW == 2
  debugColor = vec3(field.turbulence.x);
#elif DEBUG_VIEW == 3
  debugColor = vec3(field.marble.x);
#elif DEBUG_VIEW == 4
  debugColor = vec3(clamp(height.x * 2.0 + 0.5, 0.0, 1.0));
#elif DEBUG_VIEW == 5
  debugColor = s.N * 0.5 + 0.5;
#elif DEBUG_VIEW == 6
  debugColor = linearToSrgb(s.albedo);
#elif DEBUG_VIEW == 7
  debugColor = vec3(s.roughness);
#elif DEBUG_VIEW == 8
  debugColor = vec3(s.metallic);
#else
  debugColor = vec3(relief);
#endif
  fragColor = vec4(debugColor, 1.0);
  return;
#endif
#endif

  vec3 color = u_ambient * s.albedo * s.ao
             + shadePointLights(s, u_lightOn, u_lightPosition, u_lightColor, u_lightIntensity)
             + emissive;
#ifdef PROCEDURAL
#if STUDY == 4
  color += waterSkyReflection(dot(s.N, s.V), u_skyColor);
#endif
#endif

  color = toneMap(color, u_exposure);
#if ALPHA_MODE == 2
  float alpha = baseColor.a;
#else
  float alpha = 1.0;
#endif
  fragColor = vec4(linearToSrgb(color) * alpha, alpha); // premultiplied for the canvas
}
