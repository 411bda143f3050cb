// studies/nature-study.glsl -- the thesis' nature studies (chapter 1, Figures 4-8) on top of the
// layered surface, selected by STUDY.
//
//   NatureStudy                 the studies' colours and settings (schema group "Nature study")
//   studyEmission(field, s, st, exposure)
//                               STUDY_CLOUDS and STUDY_SUN are emissive: the displayed colour
//                               (sRGB-encoded; the sun tone-mapped) that replaces the lit surface
//   studyEmissionLinear(field, st)
//                               the same light, linear and before exposure, for the texture bake:
//                               the sun without its limb darkening (a view-dependent term no
//                               emissive texture can carry)
//   applyStudyMaterial(s, field, st)
//                               STUDY_MARBLE: the vein albedo; STUDY_WATER: the water colour, a
//                               dielectric; the others leave s as it is
//   studyReflection(s, st)      STUDY_WATER: the sky's Fresnel reflection added to the lit
//                               colour; vec3(0) otherwise
// Reference: studies/clouds.glsl, sun.glsl, marble.glsl, water.glsl (one study each).

#ifndef STUDIES_NATURE_STUDY_GLSL
#define STUDIES_NATURE_STUDY_GLSL

#include "common/color.glsl"
#include "common/tonemap.glsl"
#include "noise/field.glsl"
#include "material/surface-point.glsl"
#include "studies/clouds.glsl"
#include "studies/sun.glsl"
#include "studies/marble.glsl"
#include "studies/water.glsl"

struct NatureStudy {
  vec3 skyColor;
  vec3 cloudColor;
  float cloudCover;
  float cloudSoftness;
  vec3 sunColorA;
  vec3 sunColorB;
  float sunIntensity;
  float limbDarkening;
  vec3 marbleColorA;
  vec3 marbleColorB;
  float marbleSharpness;
  vec3 waterColor;
};

vec3 studyEmission(NoiseField field, SurfacePoint s, NatureStudy st, float exposure) {
#if STUDY == STUDY_CLOUDS
  return linearToSrgb(cloudsColor(field.fbm.x, st.skyColor, st.cloudColor, st.cloudCover, st.cloudSoftness));
#elif STUDY == STUDY_SUN
  vec3 sun = sunColor(field.turbulence.x, st.sunColorA, st.sunColorB, st.sunIntensity) * limbDarkening(dot(s.N, s.V), st.limbDarkening);
  return linearToSrgb(toneMap(sun, exposure));
#else
  return vec3(0.0);
#endif
}

vec3 studyEmissionLinear(NoiseField field, NatureStudy st) {
#if STUDY == STUDY_CLOUDS
  return cloudsColor(field.fbm.x, st.skyColor, st.cloudColor, st.cloudCover, st.cloudSoftness);
#elif STUDY == STUDY_SUN
  return sunColor(field.turbulence.x, st.sunColorA, st.sunColorB, st.sunIntensity);
#else
  return vec3(0.0);
#endif
}

void applyStudyMaterial(inout SurfacePoint s, NoiseField field, NatureStudy st) {
#if STUDY == STUDY_MARBLE
  s.albedo = marbleAlbedo(field.marble.x, st.marbleColorA, st.marbleColorB, st.marbleSharpness);
#elif STUDY == STUDY_WATER
  s.albedo = st.waterColor;
  s.metallic = 0.0;
#endif
}

vec3 studyReflection(SurfacePoint s, NatureStudy st) {
#if STUDY == STUDY_WATER
  return waterSkyReflection(dot(s.N, s.V), st.skyColor);
#else
  return vec3(0.0);
#endif
}

#endif
