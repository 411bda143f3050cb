// studies/clouds.glsl -- thesis Figure 4: fBm mixes sky blue and white.
//   cover c moves the level: t = smoothstep(l - w, l + w, fbm01), l = 1 - c, w = softness / 2,
//   with fbm01 = fbm * 0.5 + 0.5 remapped to 0-1, and colour = mix(sky, cloud, t).
// Reference: thesis section 1 (clouds), after Perlin 1985 and Ebert et al., "Texturing and
//   Modeling", ch. "Procedural clouds".

#ifndef STUDIES_CLOUDS_GLSL
#define STUDIES_CLOUDS_GLSL

vec3 cloudsColor(float fbmValue, vec3 sky, vec3 cloud, float cover, float softness) {
  float level = 1.0 - cover;
  float w = 0.5 * softness;
  float t = smoothstep(level - w, level + w, fbmValue * 0.5 + 0.5);
  return mix(sky, cloud, t);
}

#endif
