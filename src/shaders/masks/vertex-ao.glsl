// masks/vertex-ao.glsl -- the per-vertex ambient occlusion of render/masks/vertex-ao.ts, read
// in the mesh vertex stage.
//
//   float vertexAo()  1 open … 0 occluded for this vertex; 1.0 without HAS_VERTEX_AO.
//   in:  u_vertexAoMap (RGBA float, texel i at (i % width, i / width): r = Σ w·visible,
//        g = Σ w over the directions done so far, w = max(n·d, 0)), u_vertexAoWidth, gl_VertexID.
// Under drawElements gl_VertexID is the index value of the element, i.e. the vertex number the
// AO map is laid out by (GLSL ES 3.00 §7.1). The ratio is the cosine-weighted visibility
// (depth-map AO as in geo-ambient-occlusion, with Substance's max occluder distance).

#ifndef MASKS_VERTEX_AO_GLSL
#define MASKS_VERTEX_AO_GLSL

#ifdef HAS_VERTEX_AO
uniform highp sampler2D u_vertexAoMap;
uniform int u_vertexAoWidth;
#endif

float vertexAo() {
#ifdef HAS_VERTEX_AO
  vec2 sums = texelFetch(u_vertexAoMap, ivec2(gl_VertexID % u_vertexAoWidth, gl_VertexID / u_vertexAoWidth), 0).rg;
  return sums.g > 0.0 ? clamp(sums.r / sums.g, 0.0, 1.0) : 1.0; // no direction done yet: open
#else
  return 1.0;
#endif
}

#endif
