#version 300 es
// Renders one face of one level of the prefiltered specular cube (environment/prefilter.glsl).
//   u_source the source cube with its mips, u_sourceSize its level-0 width, u_face, u_size this
//   level's width, u_levelRoughness this level's roughness, u_sampleCount GGX samples per texel.

precision highp float;

#include "environment/cube-face.glsl"
#include "environment/prefilter.glsl"

uniform samplerCube u_source;
uniform float u_sourceSize;
uniform int u_face;
uniform float u_size;
uniform float u_levelRoughness;
uniform int u_sampleCount;

out vec4 fragColor;

void main() {
  vec3 R = cubeFaceDirection(u_face, gl_FragCoord.xy / u_size * 2.0 - 1.0);
  fragColor = vec4(prefilteredRadiance(u_source, R, u_levelRoughness, u_sourceSize, u_sampleCount), 1.0);
}
