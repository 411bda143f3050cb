// studies/sun.glsl -- thesis Figure 5: turbulence mixes orange and yellow on a sphere,
// emissive, boiling as the noise moves through time; optional limb darkening.
//   colour = intensity * mix(cool, hot, clamp(2 * turbulence, 0, 1)) * limb
//   limb = 1 - u (1 - mu), mu = N.V: the linear limb-darkening law.
// Reference: thesis section 1 (sun surface); linear limb darkening after K. Schwarzschild
//   (1906), see e.g. Gray, "The Observation and Analysis of Stellar Photospheres".

#ifndef STUDIES_SUN_GLSL
#define STUDIES_SUN_GLSL

vec3 sunColor(float turbulenceValue, vec3 cool, vec3 hot, float intensity) {
  return intensity * mix(cool, hot, clamp(2.0 * turbulenceValue, 0.0, 1.0));
}

float limbDarkening(float NdotV, float u) {
  return 1.0 - u * (1.0 - clamp(NdotV, 0.0, 1.0));
}

#endif
