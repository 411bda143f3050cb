// bump/height.glsl -- the thesis' clamped height h(p) = min(threshold, f(p)) and the relief
// colour mask that shares it.
//
//   clampHeight(f, t):  (min(t, f), grad) — the gradient is zero where the clamp holds,
//                       so only the valleys below the threshold are bumped (thesis 3.2.3).
//   reliefMask(f, t, k): clamp((t - f) * k, 0, 1) — 0 outside the bumped valleys, rising to
//                       1 inside them, so colour lands exactly where the relief is.
// Reference: thesis section 3.2.3 ("z = min(0.3, turbulence(pos))").

#ifndef BUMP_HEIGHT_GLSL
#define BUMP_HEIGHT_GLSL

vec4 clampHeight(vec4 f, float threshold) {
  return f.x < threshold ? f : vec4(threshold, 0.0, 0.0, 0.0);
}

float reliefMask(float f, float threshold, float sharpness) {
  return clamp((threshold - f) * sharpness, 0.0, 1.0);
}

#endif
