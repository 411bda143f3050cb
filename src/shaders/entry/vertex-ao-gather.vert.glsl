#version 300 es
// Gather pass of the vertex AO (render/masks/vertex-ao.ts): one point per vertex, drawn into
// texel i = gl_VertexID of the accumulation target, (i % width, i / width), carrying that
// direction's (w · visible, w) (masks/ao-gather.glsl); the target sums them by additive blending.
//   u_targetSize  the accumulation target in texels (width, height)

precision highp float;

#include "masks/ao-gather.glsl"

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;

uniform ivec2 u_targetSize;
uniform mat4 u_lightViewProjection;
uniform vec3 u_direction;
uniform highp sampler2D u_depthMap;
uniform float u_normalOffset;
uniform float u_depthBias;
uniform float u_maxGap;

out vec2 v_sample;

void main() {
  ivec2 texel = ivec2(gl_VertexID % u_targetSize.x, gl_VertexID / u_targetSize.x);
  gl_Position = vec4((vec2(texel) + 0.5) / vec2(u_targetSize) * 2.0 - 1.0, 0.0, 1.0);
  gl_PointSize = 1.0;
  v_sample = aoDirectionSample(a_position, normalize(a_normal), u_direction, u_lightViewProjection, u_depthMap,
                               u_normalOffset, u_depthBias, u_maxGap);
}
