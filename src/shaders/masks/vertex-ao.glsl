// masks/vertex-ao.glsl -- the per-vertex ambient occlusion of render/masks/vertex-ao.ts, read
// in the mesh vertex stage (entry/mesh.vert.glsl, under HAS_VERTEX_AO; without it AO is 1).
//
//   float vertexAo(aoMap, width, vertex)  1 open … 0 occluded
//     aoMap   RGBA float, texel i at (i % width, i / width): r = Σ w·visible, g = Σ w over the
//             directions done so far (w = max(n·d, 0)); the ratio is the cosine-weighted
//             visibility, 1 before any direction
//     vertex  gl_VertexID: under drawElements it is the index value of the element, i.e. the
//             vertex number the map is laid out by (GLSL ES 3.00 §7.1)
// Method: depth-map AO as in geo-ambient-occlusion, with Substance's max occluder distance.

#ifndef MASKS_VERTEX_AO_GLSL
#define MASKS_VERTEX_AO_GLSL

float vertexAo(highp sampler2D aoMap, int width, int vertex) {
  vec2 sums = texelFetch(aoMap, ivec2(vertex % width, vertex / width), 0).rg;
  return sums.g > 0.0 ? clamp(sums.r / sums.g, 0.0, 1.0) : 1.0; // no direction done yet: open
}

#endif
