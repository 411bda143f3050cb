// masks/ao-gather.glsl -- one direction's contribution to a vertex's ambient occlusion, from an
// orthographic depth map of the whole primitive seen from that direction (render/masks/vertex-ao.ts).
//
//   vec2 aoDirectionSample(p, n, d, lightViewProjection, depthMap, normalOffset, depthBias, maxGap)
//     p, n   vertex position and unit normal (model space); d unit direction towards the "sky"
//     returns (w · visible, w), w = max(n·d, 0): summed over a uniform direction set, r / g is
//     the cosine-weighted hemisphere visibility (Zhukov et al. 1998 obscurance with a distance
//     limit; Substance "AO from Mesh" max occluder distance).
//   The surface point is moved along its normal by normalOffset (normal-offset shadow mapping,
//   Holbert 2011) and counts as occluded when the first surface seen from d lies in front of it by
//   more than depthBias and less than maxGap (all in depth units: 1 = 2R, the map's depth range),
//   filtered over 2 × 2 texels.
//   An occluder farther away than maxGap does not occlude. Limitation: the map holds only the
//   surface nearest to the camera, so a near occluder hidden behind a far one is not seen.

#ifndef MASKS_AO_GATHER_GLSL
#define MASKS_AO_GATHER_GLSL

vec2 aoDirectionSample(vec3 p, vec3 n, vec3 d, mat4 lightViewProjection, highp sampler2D depthMap,
                       float normalOffset, float depthBias, float maxGap) {
  float w = max(dot(n, d), 0.0);
  if (w <= 0.0) return vec2(0.0);
  vec4 clip = lightViewProjection * vec4(p + n * normalOffset, 1.0); // orthographic: w = 1
  vec3 ndc = clip.xyz * 0.5 + 0.5;
  // Percentage-closer filtering over the 2 × 2 nearest texels (Reeves et al. 1987): the test is
  // bilinearly weighted, so an occluder's outline does not print the map's texel staircase.
  ivec2 size = textureSize(depthMap, 0);
  vec2 f = ndc.xy * vec2(size) - 0.5;
  ivec2 base = ivec2(floor(f));
  vec2 t = f - floor(f);
  float visible = 0.0;
  for (int k = 0; k < 4; k++) {
    ivec2 offset = ivec2(k & 1, k >> 1);
    ivec2 texel = clamp(base + offset, ivec2(0), size - 1);
    float gap = ndc.z - texelFetch(depthMap, texel, 0).r; // > 0: something lies between the point and the sky
    float open = (gap > depthBias && gap < maxGap) ? 0.0 : 1.0;
    vec2 b = mix(1.0 - t, t, vec2(offset));
    visible += open * b.x * b.y;
  }
  return vec2(w * visible, w);
}

#endif
