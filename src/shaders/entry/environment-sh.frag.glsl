#version 300 es
// Projects the source cube onto the nine spherical harmonics: fragment i of a 9 × 1 target
// sums L(d) Y_i(d) dω over every texel of one mip level of the six faces (a quadrature over
// the cube, dω the texel's solid angle), scaled by the cosine-lobe factor of its band so the
// result is the irradiance coefficient (Ramamoorthi and Hanrahan 2001).
//   u_source the source cube, u_lod the level summed, u_size that level's width.

precision highp float;

#include "environment/cube-face.glsl"
#include "environment/sh9.glsl"

uniform samplerCube u_source;
uniform float u_lod;
uniform int u_size;

out vec4 fragColor;

void main() {
  int i = int(gl_FragCoord.x);
  float texel = 2.0 / float(u_size);
  vec3 sum = vec3(0.0);
  float total = 0.0;
  for (int face = 0; face < 6; face++) {
    for (int y = 0; y < u_size; y++) {
      for (int x = 0; x < u_size; x++) {
        vec2 uv = (vec2(x, y) + 0.5) * texel - 1.0;
        vec3 d = cubeFaceDirection(face, uv);
        float dw = cubeTexelSolidAngle(uv, texel);
        sum += textureLod(u_source, d, u_lod).rgb * shBasis(i, d) * dw;
        total += dw;
      }
    }
  }
  sum *= 4.0 * 3.14159265359 / total; // the quadrature's solid angles sum to exactly 4π
  float band = i == 0 ? 1.0 : (i < 4 ? 2.0 / 3.0 : 0.25);
  fragColor = vec4(sum * band, 1.0);
}
