#version 300 es
// One direction of a separable Gaussian blur (sigma = u_radius / 2 texels, 2·u_radius + 1 taps),
// run horizontally then vertically over the contact-shadow map.

precision highp float;

uniform sampler2D u_source;
uniform vec2 u_direction; // one texel along the blur axis, in uv
uniform int u_radius;

out vec4 o_value;

void main() {
  vec2 uv = gl_FragCoord.xy / vec2(textureSize(u_source, 0));
  float sigma = float(u_radius) * 0.5;
  float sum = 0.0;
  float weights = 0.0;
  for (int i = -u_radius; i <= u_radius; i++) {
    float w = exp(-0.5 * float(i * i) / (sigma * sigma));
    sum += w * texture(u_source, uv + float(i) * u_direction).r;
    weights += w;
  }
  o_value = vec4(sum / weights, 0.0, 0.0, 1.0);
}
