// studies/marble.glsl -- thesis Figure 6: marble veins from |sin(k axis.p + s fBm)|.
//   The veins are where the sine crosses zero: vein = (1 - |sin|)^sharpness,
//   albedo = mix(stone, veinColour, vein). Lit as a polished dielectric by the caller.
// Reference: K. Perlin, "An image synthesizer", SIGGRAPH 1985 (marble); thesis section 1.

#ifndef STUDIES_MARBLE_GLSL
#define STUDIES_MARBLE_GLSL

vec3 marbleAlbedo(float marbleValue, vec3 stone, vec3 vein, float sharpness) {
  float v = pow(clamp(1.0 - marbleValue, 0.0, 1.0), sharpness);
  return mix(stone, vein, v);
}

#endif
