// material/layers.glsl -- how one noise value becomes a material change (thesis 3.1).
//
//   layerWeight(f, amount, contrast, bias) = amount * clamp(contrast * f + bias, 0, 1)
//     the blend factor of a layer; with amount 1, contrast 1, bias 0 it is the thesis' raw
//     `a` (clamped, so fBm's negative half cannot push the colour past its ends).
//   dirt:      albedo' = mix(albedo, dirtColor, a)          thesis: objectColor(1-a) + dirtColor a
//   roughness: r' = mix(r, target, a)                        thesis Figure 15a (noise as roughness map)
//   albedo:    albedo' = albedo * mix(1, clamp(contrast f + bias), amount)
//                                                            thesis Figure 15b (noise as albedo map)
//   metallic:  m' = mix(m, target, a)
// Reference: thesis section 3.1 (Figures 13-15).

#ifndef MATERIAL_LAYERS_GLSL
#define MATERIAL_LAYERS_GLSL

float layerWeight(float f, float amount, float contrast, float bias) {
  return amount * clamp(contrast * f + bias, 0.0, 1.0);
}

vec3 albedoNoise(vec3 albedo, float f, float amount, float contrast, float bias) {
  return albedo * mix(1.0, clamp(contrast * f + bias, 0.0, 1.0), amount);
}

#endif
