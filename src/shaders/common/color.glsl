// common/color.glsl — sRGB transfer functions (exact piecewise curves, not gamma 2.2).
//
// vec3 srgbToLinear(vec3 c)   sRGB-encoded [0,1] -> linear
//   c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055)^2.4
// vec4 srgbToLinear(vec4 c)   same on .rgb, alpha passed through untouched
// vec3 linearToSrgb(vec3 c)   linear -> sRGB-encoded
//   c <= 0.0031308 ? 12.92 c : 1.055 c^(1/2.4) - 0.055
//
// IEC 61966-2-1:1999, "Default RGB colour space - sRGB"
//
// Mirror: src/math/brdf.ts (srgbToLinear, linearToSrgb) — change both together.

#ifndef COMMON_COLOR_GLSL
#define COMMON_COLOR_GLSL

vec3 srgbToLinear(vec3 c) {
    vec3 lo = c / 12.92;
    vec3 hi = pow((max(c, vec3(0.0)) + 0.055) / 1.055, vec3(2.4));
    return mix(hi, lo, lessThanEqual(c, vec3(0.04045)));
}

vec4 srgbToLinear(vec4 c) {
    return vec4(srgbToLinear(c.rgb), c.a);
}

vec3 linearToSrgb(vec3 c) {
    vec3 lo = c * 12.92;
    vec3 hi = 1.055 * pow(max(c, vec3(0.0)), vec3(1.0 / 2.4)) - 0.055;
    return mix(hi, lo, lessThanEqual(c, vec3(0.0031308)));
}

#endif // COMMON_COLOR_GLSL
