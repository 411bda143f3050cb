#version 300 es
// Bakes one z layer of the fast noise's tiled volume (noise/tiled.glsl): fragment (i, j) of
// layer k is the periodic noise and its gradient at the texel centre ((i, j, k) + 0.5) / 8,
// period u_cells lattice cells, packed into RGBA8. Drawn once per layer with
// entry/fullscreen.vert.glsl into a TEXTURE_3D layer (render/noise-volume/noise-volume.ts).
//   u_layer the layer k, u_cells the period C (8 or 16).

precision highp float;

#include "noise/perlin.glsl"
#include "noise/tiled.glsl"

uniform float u_layer;
uniform float u_cells;

out vec4 fragColor;

void main() {
  vec3 P = vec3(gl_FragCoord.xy, u_layer + 0.5) / TILED_TEXELS_PER_CELL; // gl_FragCoord.xy is the texel centre
  fragColor = packTiledNoise(pnoiseGrad(P, vec3(u_cells)));
}
