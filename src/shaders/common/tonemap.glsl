// common/tonemap.glsl — HDR -> display-range tone mapping operators (linear in,
// linear out; apply linearToSrgb from common/color.glsl afterwards).
//
// vec3 toneMapReinhard(vec3 c)   c / (1 + c), per channel
//   Reinhard et al. 2002, "Photographic Tone Reproduction for Digital Images"
// vec3 toneMapACES(vec3 c)       ACES filmic fit: sRGB -> AP1/RRT_SAT input matrix,
//                                RRT+ODT rational fit, ODT_SAT -> sRGB output matrix,
//                                clamp to [0,1]
//   Stephen Hill, ACES fit (TheRealMJP/BakingLab, BakingLab/ACES.hlsl), as in
//   KhronosGroup/glTF-Sample-Viewer, source/Renderer/shaders/tonemapping.glsl (toneMapACES_Hill)
// vec3 toneMapPbrNeutral(vec3 c) Khronos PBR Neutral (startCompression 0.8 - 0.04,
//                                desaturation 0.15); identity (minus a small
//                                offset) below startCompression
//   Khronos 2024, "Khronos PBR Neutral Tone Mapper" (KhronosGroup/ToneMapping, PBR_Neutral),
//   as in KhronosGroup/glTF-Sample-Viewer tonemapping.glsl (toneMap_KhronosPbrNeutral)
// vec3 toneMap(vec3 c, float exposure)
//   multiplies by exposure, then applies the operator selected by the
//   preprocessor define TONEMAP: TONEMAP_NONE, TONEMAP_REINHARD (default), TONEMAP_ACES,
//   TONEMAP_NEUTRAL (the named constants every program gets, render/enum-defines.ts)
//
// Mirror: src/math/brdf.ts (toneMapReinhard, toneMapACES, toneMapPbrNeutral, toneMap)
// — change both together.

#ifndef COMMON_TONEMAP_GLSL
#define COMMON_TONEMAP_GLSL

#ifndef TONEMAP
#define TONEMAP TONEMAP_REINHARD
#endif

vec3 toneMapReinhard(vec3 c) {
  return c / (vec3(1.0) + c);
}

// Stephen Hill's fit of the ACES RRT + ODT (TheRealMJP/BakingLab ACES.hlsl).
vec3 toneMapACES(vec3 c) {
  // sRGB => XYZ => D65_2_D60 => AP1 => RRT_SAT (column-major)
  const mat3 ACESInputMat = mat3(
    0.59719, 0.07600, 0.02840,
    0.35458, 0.90834, 0.13383,
    0.04823, 0.01566, 0.83777
  );
  // ODT_SAT => XYZ => D60_2_D65 => sRGB (column-major)
  const mat3 ACESOutputMat = mat3(
     1.60475, -0.10208, -0.00327,
    -0.53108,  1.10813, -0.07276,
    -0.07367, -0.00605,  1.07602
  );
  vec3 v = ACESInputMat * c;
  vec3 a = v * (v + 0.0245786) - 0.000090537;
  vec3 b = v * (0.983729 * v + 0.4329510) + 0.238081;
  v = ACESOutputMat * (a / b);
  return clamp(v, 0.0, 1.0);
}

// Khronos PBR Neutral tone mapper (reference implementation, KhronosGroup/ToneMapping).
vec3 toneMapPbrNeutral(vec3 c) {
  const float startCompression = 0.8 - 0.04;
  const float desaturation = 0.15;

  float x = min(c.r, min(c.g, c.b));
  float offset = x < 0.08 ? x - 6.25 * x * x : 0.04;
  c -= offset;

  float peak = max(c.r, max(c.g, c.b));
  if (peak < startCompression) return c;

  const float d = 1.0 - startCompression;
  float newPeak = 1.0 - d * d / (peak + d - startCompression);
  c *= newPeak / peak;

  float g = 1.0 - 1.0 / (desaturation * (peak - newPeak) + 1.0);
  return mix(c, vec3(newPeak), g);
}

vec3 toneMap(vec3 c, float exposure) {
  c *= exposure;
#if TONEMAP == TONEMAP_REINHARD
  c = toneMapReinhard(c);
#elif TONEMAP == TONEMAP_ACES
  c = toneMapACES(c);
#elif TONEMAP == TONEMAP_NEUTRAL
  c = toneMapPbrNeutral(c);
#endif
  return c;
}

#endif // COMMON_TONEMAP_GLSL
