#version 300 es
// Renders one face of the environment's source cube map: the procedural radiance
// (environment/procedural.glsl, picked by ENVIRONMENT) of the direction of each texel.
//   u_face 0..5 (+X, -X, +Y, -Y, +Z, -Z), u_size the face's width in texels.

precision highp float;

#include "environment/cube-face.glsl"
#include "environment/procedural.glsl"

uniform int u_face;
uniform float u_size;

out vec4 fragColor;

void main() {
  vec3 d = cubeFaceDirection(u_face, gl_FragCoord.xy / u_size * 2.0 - 1.0);
  fragColor = vec4(environmentRadiance(d), 1.0);
}
