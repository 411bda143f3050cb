// material/layers.glsl -- how the noise field becomes a material change (thesis 3.1, 3.2.3).
//
//   layerWeight(f, amount, contrast, bias) = amount * clamp(contrast * f + bias, 0, 1)
//     the blend factor of a layer; with amount 1, contrast 1, bias 0 it is the thesis' raw
//     `a` (clamped, so fBm's negative half cannot push the colour past its ends).
//   dirt:      albedo' = mix(albedo, dirtColor, a)          thesis: objectColor(1-a) + dirtColor a
//   roughness: r' = mix(r, target, a)                        thesis Figure 15a (noise as roughness map)
//   albedo:    albedo' = albedo * mix(1, clamp(contrast f + bias), amount)
//                                                            thesis Figure 15b (noise as albedo map)
//   metallic:  m' = mix(m, target, a)
//   applyMaterialLayers(s, field, layers, masks): the four above, each where its *_LAYER define
//     is on, reading the fractal its *_FRACTAL define picks, its amount times its placement mask
//     (LayerMasks: 1 everywhere unless the layer's *_MASK picks one, masks/placement.glsl).
//   applyRelief(s, f, threshold, relief): with RELIEF_LAYER, mixes colour, roughness and metallic
//     towards the relief material by amount * reliefMask(f, level, sharpness), level = the bump
//     threshold (0 without BUMP_THRESHOLD), so colour lands exactly where the bump is
//     (Figure 21), times the relief's placement mask; returns that mask (0 without the layer).
// Reference: thesis section 3.1 (Figures 13-15) and 3.2.3.

#ifndef MATERIAL_LAYERS_GLSL
#define MATERIAL_LAYERS_GLSL

#include "noise/field.glsl"
#include "bump/height.glsl"
#include "material/surface-point.glsl"

// A layer's weight curve: amount * clamp(contrast * f + bias, 0, 1).
struct LayerCurve {
  float amount;
  float contrast;
  float bias;
};

struct MaterialLayers {
  vec3 dirtColor;
  LayerCurve dirt;
  float roughnessTarget;
  LayerCurve roughness;
  LayerCurve albedo;
  float metallicTarget;
  LayerCurve metallic;
};

// Each layer's placement mask (1 where the layer applies fully).
struct LayerMasks {
  float dirt;
  float roughness;
  float albedo;
  float metallic;
  float bump;
  float relief;
};

LayerMasks everywhere() {
  return LayerMasks(1.0, 1.0, 1.0, 1.0, 1.0, 1.0);
}

struct ReliefLayer {
  vec3 color;
  float amount;
  float sharpness;
  float roughness;
  float metallic;
};

float layerWeight(float f, float amount, float contrast, float bias) {
  return amount * clamp(contrast * f + bias, 0.0, 1.0);
}

vec3 albedoNoise(vec3 albedo, float f, float amount, float contrast, float bias) {
  return albedo * mix(1.0, clamp(contrast * f + bias, 0.0, 1.0), amount);
}

float layerWeight(float f, LayerCurve c) {
  return layerWeight(f, c.amount, c.contrast, c.bias);
}

void applyMaterialLayers(inout SurfacePoint s, NoiseField field, MaterialLayers l, LayerMasks masks) {
#ifdef DIRT_LAYER
  s.albedo = mix(s.albedo, l.dirtColor, masks.dirt * layerWeight(fieldFractal(field, DIRT_FRACTAL).x, l.dirt));
#endif
#ifdef ALBEDO_LAYER
  s.albedo = albedoNoise(s.albedo, fieldFractal(field, ALBEDO_FRACTAL).x, masks.albedo * l.albedo.amount, l.albedo.contrast, l.albedo.bias);
#endif
#ifdef ROUGHNESS_LAYER
  s.roughness = mix(s.roughness, l.roughnessTarget, masks.roughness * layerWeight(fieldFractal(field, ROUGHNESS_FRACTAL).x, l.roughness));
#endif
#ifdef METALLIC_LAYER
  s.metallic = mix(s.metallic, l.metallicTarget, masks.metallic * layerWeight(fieldFractal(field, METALLIC_FRACTAL).x, l.metallic));
#endif
}

float applyRelief(inout SurfacePoint s, float height, float threshold, ReliefLayer r, float mask) {
#ifdef RELIEF_LAYER
#ifdef BUMP_THRESHOLD
  float level = threshold;
#else
  float level = 0.0; // unclamped height: colour the valleys below zero
#endif
  float relief = mask * r.amount * reliefMask(height, level, r.sharpness);
  s.albedo = mix(s.albedo, r.color, relief);
  s.roughness = mix(s.roughness, r.roughness, relief);
  s.metallic = mix(s.metallic, r.metallic, relief);
  return relief;
#else
  return 0.0;
#endif
}

#endif
