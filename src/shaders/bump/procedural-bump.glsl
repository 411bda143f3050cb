// bump/procedural-bump.glsl -- the procedural bump of thesis section 3.2: the height
// h(p) = min(threshold, f(p)) of the fractal BUMP_FRACTAL picks, and the shading normal it gives.
//
//   bumpThreshold(t)              t with BUMP_THRESHOLD, else 1e9 (no clamp: every point bumped)
//   bumpHeight(f, t)              (h, grad h) from the field's fractal f = (value, gradient),
//                                 negated with BUMP_INVERT (pits become ridges)
//   bumpHeightAt(q, np, fp, t, volume, tileOffsets)
//                                 h alone at another point q (a fresh value-only field,
//                                 material/field-sample.glsl: exact, or from the fast noise volume;
//                                 with USER_HEIGHT the live height function, bump/user-height.glsl)
//   bumpedNormal(N, P, p, h, np, fp, t, strength, volume, tileOffsets)
//                                 BUMP_METHOD_THESIS: the thesis' four screen-space neighbours
//                                 p -/+ dFdx(p), p -/+ dFdy(p) (four more field evaluations);
//                                 otherwise the analytic gradient, taken through the screen
//                                 derivatives of p for NOISE_SPACE_UV (its gradient is not in
//                                 surface units) and for HAS_DEFORM (it is in the rest pose)
//   P is the world position, p the noise-space point, fp the band-limit footprint.
// Reference: thesis 3.2.2-3.2.3; bump/height.glsl and bump/perturb.glsl for the formulas.

#ifndef BUMP_PROCEDURAL_BUMP_GLSL
#define BUMP_PROCEDURAL_BUMP_GLSL

#include "material/field-sample.glsl"
#include "bump/height.glsl"
#include "bump/perturb.glsl"
#ifdef USER_HEIGHT
#include "bump/user-height.glsl"
#endif

float bumpThreshold(float threshold) {
#ifdef BUMP_THRESHOLD
  return threshold;
#else
  return 1e9; // "none": every point is perturbed
#endif
}

vec4 bumpHeight(vec4 fractalValue, float threshold) {
  vec4 height = clampHeight(fractalValue, threshold);
#ifdef BUMP_INVERT
  height = -height;
#endif
  return height;
}

float bumpHeightAt(vec3 q, NoiseParams np, float footprint, float threshold, TILED_NOISE_PARAMS) {
#ifdef USER_HEIGHT
  return bumpHeight(vec4(userHeightValue(q, np, footprint), 0.0, 0.0, 0.0), threshold).x;
#else
  return bumpHeight(fieldFractal(sampleNoiseFieldValue(q, np, footprint, volume, tileOffsets), BUMP_FRACTAL), threshold).x;
#endif
}

vec3 bumpedNormal(vec3 N, vec3 P, vec3 p, vec4 height, NoiseParams np, float footprint, float threshold, float strength,
                  TILED_NOISE_PARAMS) {
#if BUMP_METHOD == BUMP_METHOD_THESIS
  float hl = bumpHeightAt(p - dFdx(p), np, footprint, threshold, volume, tileOffsets);
  float hr = bumpHeightAt(p + dFdx(p), np, footprint, threshold, volume, tileOffsets);
  float hd = bumpHeightAt(p - dFdy(p), np, footprint, threshold, volume, tileOffsets);
  float hu = bumpHeightAt(p + dFdy(p), np, footprint, threshold, volume, tileOffsets);
  return bumpNormalThesis(N, P, p, hl, hr, hd, hu, strength);
#elif NOISE_SPACE == NOISE_SPACE_UV || defined(HAS_DEFORM)
  // A deformed surface's noise gradient is in its rest pose: go through the screen derivatives.
  return bumpNormalSurfaceGradient(N, P, dot(height.yzw, dFdx(p)), dot(height.yzw, dFdy(p)), strength);
#else
  return bumpNormalAnalytic(N, height.yzw, strength);
#endif
}

#endif
