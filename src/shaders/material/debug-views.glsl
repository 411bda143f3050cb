// material/debug-views.glsl -- the teaching views (schema "Pipeline stage"): one stage of the
// procedural pipeline shown in place of the lit image, as a display colour.
//
//   debugViewColor(field, height, s, relief, ao) for DEBUG_VIEW:
//     DEBUG_VIEW_FBM         fBm * 0.5 + 0.5        DEBUG_VIEW_NORMAL     N * 0.5 + 0.5
//     DEBUG_VIEW_TURBULENCE  turbulence             DEBUG_VIEW_ALBEDO     sRGB(albedo after layers)
//     DEBUG_VIEW_MARBLE      marble                 DEBUG_VIEW_ROUGHNESS  roughness after layers
//     DEBUG_VIEW_HEIGHT      clamp(2 h + 0.5, 0, 1) DEBUG_VIEW_METALLIC   metallic after layers
//     DEBUG_VIEW_RELIEF      the relief colour mask DEBUG_VIEW_AO         vertex AO (1 without a map)
//   (DEBUG_VIEW_FINAL is the lit image: the caller does not ask for a view.)
//   octavesKeptColor(np, footprint)  DEBUG_VIEW_OCTAVES: Σ_i octaveWeight(f_i, footprint) / NOISE_OCTAVES,
//                                    the share of the octaves band-limiting keeps (1 white: all of them)
//   heightContourColor(f, threshold, height)
//                                    DEBUG_VIEW_HEIGHT_CONTOUR: the height view's grey with the line
//                                    f = threshold in red (one pixel wide, via fwidth) — where the
//                                    threshold starts to clamp (thesis Figs 17–19)
// Reference: the debug channels of KhronosGroup/glTF-Sample-Viewer (source/Renderer/shaders).

#ifndef MATERIAL_DEBUG_VIEWS_GLSL
#define MATERIAL_DEBUG_VIEWS_GLSL

#include "common/color.glsl"
#include "noise/field.glsl"
#include "material/surface-point.glsl"

vec3 debugViewColor(NoiseField field, vec4 height, SurfacePoint s, float relief, float ao) {
#if DEBUG_VIEW == DEBUG_VIEW_FBM
  return vec3(field.fbm.x * 0.5 + 0.5);
#elif DEBUG_VIEW == DEBUG_VIEW_TURBULENCE
  return vec3(field.turbulence.x);
#elif DEBUG_VIEW == DEBUG_VIEW_MARBLE
  return vec3(field.marble.x);
#elif DEBUG_VIEW == DEBUG_VIEW_HEIGHT
  return vec3(clamp(height.x * 2.0 + 0.5, 0.0, 1.0));
#elif DEBUG_VIEW == DEBUG_VIEW_NORMAL
  return s.N * 0.5 + 0.5;
#elif DEBUG_VIEW == DEBUG_VIEW_ALBEDO
  return linearToSrgb(s.albedo);
#elif DEBUG_VIEW == DEBUG_VIEW_ROUGHNESS
  return vec3(s.roughness);
#elif DEBUG_VIEW == DEBUG_VIEW_METALLIC
  return vec3(s.metallic);
#elif DEBUG_VIEW == DEBUG_VIEW_RELIEF
  return vec3(relief);
#elif DEBUG_VIEW == DEBUG_VIEW_AO
  return vec3(ao); // grey as stored: the caller skips tone mapping and sRGB encoding
#else
  return vec3(0.0);
#endif
}

// The share of the NOISE_OCTAVES octaves the band-limit keeps at this pixel (noise/fractal.glsl).
vec3 octavesKeptColor(NoiseParams np, float footprint) {
  float kept = 0.0;
  float f = np.frequency;
  for (int i = 0; i < NOISE_OCTAVES; ++i) {
    kept += octaveWeight(f, footprint);
    f *= np.lacunarity;
  }
  return vec3(kept / float(NOISE_OCTAVES));
}

// f: the bump's fractal before the clamp; height: after it (bump/procedural-bump.glsl).
vec3 heightContourColor(float f, float threshold, vec4 height) {
  vec3 grey = vec3(clamp(height.x * 2.0 + 0.5, 0.0, 1.0));
  float pixels = abs(f - threshold) / max(fwidth(f), 1e-6);
  float line = 1.0 - smoothstep(0.5, 1.5, pixels);
  return mix(grey, vec3(1.0, 0.1, 0.05), line);
}

#endif
