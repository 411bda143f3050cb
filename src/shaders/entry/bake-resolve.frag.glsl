#version 300 es
// Texture bake, read-out: each texel of a baked channel copies the covered texel its dilation
// offset names (bake-dilate.frag.glsl); texels no step reached get u_background. With
// u_seed set, it writes the dilation's first offsets instead: 0 where u_source's alpha says
// the texel is covered.

precision highp float;

uniform highp sampler2D u_source;
uniform highp sampler2D u_offsets;
uniform vec4 u_background;
uniform bool u_seed;

out vec4 color;

void main() {
  ivec2 c = ivec2(gl_FragCoord.xy);
  if (u_seed) {
    color = texelFetch(u_source, c, 0).a > 0.5 ? vec4(128.0 / 255.0, 128.0 / 255.0, 1.0, 1.0) : vec4(0.0);
    return;
  }
  vec4 o = texelFetch(u_offsets, c, 0);
  if (o.b < 0.5) {
    color = u_background;
    return;
  }
  color = texelFetch(u_source, c + ivec2(round(o.rg * 255.0) - 128.0), 0);
}
