#version 300 es
// Computes the split-sum LUT once (environment/brdf-lut.glsl): texel (x, y) of a size × size
// target holds (A, B) at n·v = (x + ½) / size, roughness = (y + ½) / size.

precision highp float;

#include "environment/brdf-lut.glsl"

uniform float u_size;
uniform int u_sampleCount;

out vec4 fragColor;

void main() {
  vec2 t = gl_FragCoord.xy / u_size;
  fragColor = vec4(integrateSplitSum(t.x, t.y, u_sampleCount), 0.0, 1.0);
}
