// common/color.glsl — the sRGB encoding of the output (the exact piecewise curve, not gamma
// 2.2). Decoding needs no GLSL: sRGB textures are SRGB8_ALPHA8 (the sampler returns linear
// values) and sRGB colour parameters are made linear once, at upload (render/uniforms.ts).
//
// vec3 linearToSrgb(vec3 c)   linear -> sRGB-encoded
//   c <= 0.0031308 ? 12.92 c : 1.055 c^(1/2.4) - 0.055
//
// IEC 61966-2-1:1999, "Default RGB colour space - sRGB"
//
// Mirror: src/math/brdf.ts (linearToSrgb) — change both together.

#ifndef COMMON_COLOR_GLSL
#define COMMON_COLOR_GLSL

vec3 linearToSrgb(vec3 c) {
  vec3 lo = c * 12.92;
  vec3 hi = 1.055 * pow(max(c, vec3(0.0)), vec3(1.0 / 2.4)) - 0.055;
  return mix(hi, lo, lessThanEqual(c, vec3(0.0031308)));
}

#endif // COMMON_COLOR_GLSL
