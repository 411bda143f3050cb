#version 300 es
// Gather pass of the vertex AO: writes the point's (w · visible, w); blending ONE, ONE sums it.

precision highp float;

in vec2 v_sample;

out vec4 fragColor;

void main() {
  fragColor = vec4(v_sample, 0.0, 0.0);
}
