#version 300 es
// Texture bake, edge padding: one step of a dilation that grows the covered texels outwards.
// Each texel holds the offset to the covered texel it copies (rg: offset + 128, in 1/255 steps;
// b = 1: has one). An uncovered texel takes, among its 8 neighbours that have one, the source
// nearest to itself. N steps pad N texels, so mipmaps and bilinear filtering near a UV seam read
// the chart's own colours, not the empty space between charts. Offsets fit in ±127 texels.
// Reference: the "push" of a push-pull / the dilation filter of texture bakers (e.g. Blender's
//   bake margin, "extend" mode).

precision highp float;

uniform highp sampler2D u_offsets;

out vec4 next;

void main() {
  ivec2 c = ivec2(gl_FragCoord.xy);
  vec4 self = texelFetch(u_offsets, c, 0);
  if (self.b > 0.5) {
    next = self;
    return;
  }
  ivec2 last = textureSize(u_offsets, 0) - 1;
  float best = 1e9;
  vec2 bestOffset = vec2(0.0);
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      ivec2 q = clamp(c + ivec2(dx, dy), ivec2(0), last);
      vec4 o = texelFetch(u_offsets, q, 0);
      vec2 offset = vec2(q - c) + round(o.rg * 255.0) - 128.0;
      float d = o.b > 0.5 ? dot(offset, offset) : 1e9;
      if (d < best) {
        best = d;
        bestOffset = offset;
      }
    }
  }
  next = best < 1e8 ? vec4((bestOffset + 128.0) / 255.0, 1.0, 1.0) : vec4(0.0);
}
