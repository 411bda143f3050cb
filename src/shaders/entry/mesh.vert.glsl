#version 300 es
// Mesh vertex stage: model → world → clip, and the varyings the material and the procedural
// layers need. Positions arrive already in the normalised model space (unit bounding sphere),
// which is also the noise space of the procedural layers (v_modelPosition). With HAS_VERTEX_AO,
// the vertex's ambient occlusion (masks/vertex-ao.glsl, by gl_VertexID) goes out as v_ao.
// With HAS_DEFORM (an animated, skinned or morphing primitive, geometry/deform.glsl), a_position
// is the rest pose and the drawn vertex is deformed; the noise reads the rest pose (it stays on
// the surface) unless NOISE_ANCHOR is NOISE_ANCHOR_SPACE.
// With BAKE (the texture bake of src/export/bake/), the triangle is drawn where its bake UV
// (a_bakeUv, glTF orientation) puts it in the texture, unindexed, one vertex per corner:
// a_sourceVertex names the vertex whose per-vertex data (the AO map) the corner reads.

precision highp float;

#ifdef STUDY
#if STUDY == STUDY_WATER
#define WATER_SURFACE
#endif
#endif

#ifdef BAKE
layout(location = 14) in vec2 a_bakeUv;
layout(location = 15) in float a_sourceVertex;
#define VERTEX_NUMBER int(a_sourceVertex)
#else
#define VERTEX_NUMBER gl_VertexID
#endif

#ifdef HAS_VERTEX_AO
#include "masks/vertex-ao.glsl"
// The primitive's AO map (render/masks/vertex-ao.ts) and its row width in texels.
uniform highp sampler2D u_vertexAoMap;
uniform int u_vertexAoWidth;
#endif

#ifdef WATER_SURFACE
// (height, normal) per grid vertex, from the water height pass (entry/water-height.frag.glsl).
uniform highp sampler2D u_waterHeightMap;
uniform float u_gridSpacing;  // distance between neighbouring grid vertices
uniform float u_gridHalfSize; // the grid spans [-half, half] in x and z
#endif

#ifdef HAS_DEFORM
#include "geometry/deform.glsl"
// The deformation's inputs (render/deform/): mesh-local attributes, the skin's joints and weights
// and its joint texture, or the node matrix; the morph targets' texture and weights.
layout(location = 9) in vec3 a_localPosition;
layout(location = 10) in vec3 a_localNormal;
#ifdef HAS_TANGENTS
layout(location = 11) in vec4 a_localTangent;
#endif
#ifdef HAS_SKIN
layout(location = 12) in vec4 a_joints;
layout(location = 13) in vec4 a_jointWeights;
uniform highp sampler2D u_jointMatrices;
#else
uniform mat4 u_deformMatrix;
// −1 while the node's matrix mirrors relative to the rest pose: the bitangent's handedness flips.
uniform float u_deformMirror;
#endif
#if defined(MORPH_TARGETS) && MORPH_TARGETS > 0
uniform highp sampler2D u_morphTargets;
uniform int u_morphWidth;
uniform int u_morphVertices;
uniform float u_morphWeights[MORPH_TARGETS];
#endif

Deformed deformVertex() {
  vec3 p = a_localPosition;
  vec3 n = a_localNormal;
#ifdef HAS_TANGENTS
  vec3 t = a_localTangent.xyz;
#else
  vec3 t = vec3(1.0, 0.0, 0.0);
#endif
#if defined(MORPH_TARGETS) && MORPH_TARGETS > 0
  for (int k = 0; k < MORPH_TARGETS; ++k) {
    float w = u_morphWeights[k];
    p += w * morphDelta(u_morphTargets, u_morphWidth, u_morphVertices, k, 0, gl_VertexID);
#if MORPH_NORMAL_SLOT >= 0
    n += w * morphDelta(u_morphTargets, u_morphWidth, u_morphVertices, k, MORPH_NORMAL_SLOT, gl_VertexID);
#endif
#if MORPH_TANGENT_SLOT >= 0
    t += w * morphDelta(u_morphTargets, u_morphWidth, u_morphVertices, k, MORPH_TANGENT_SLOT, gl_VertexID);
#endif
  }
#endif
#ifdef HAS_SKIN
  return deformed(skinMatrix(u_jointMatrices, a_joints, a_jointWeights), p, n, t);
#else
  return deformed(u_deformMatrix, p, n, t);
#endif
}
#endif
#ifndef NOISE_ANCHOR
#define NOISE_ANCHOR NOISE_ANCHOR_SURFACE
#endif

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
#ifdef HAS_UV0
layout(location = 2) in vec2 a_uv0;
#endif
#ifdef HAS_UV1
layout(location = 3) in vec2 a_uv1;
#endif
#ifdef HAS_TANGENTS
layout(location = 4) in vec4 a_tangent;
#endif
#ifdef HAS_COLOR_0
layout(location = 5) in vec4 a_color;
#endif

#ifdef PLACEMENT_MASKS
// Placement-mask data per vertex (src/masks/mesh-analysis.ts, masks/placement.glsl): distances to
// the nearest convex / concave feature edge and R·H, and the per-corner exact edge distances.
#ifdef HAS_MESH_MASKS
layout(location = 6) in vec3 a_maskVertex;
layout(location = 7) in vec3 a_convexEdges;
layout(location = 8) in vec3 a_concaveEdges;
#endif
out vec3 v_maskVertex;
out vec3 v_convexEdges;
out vec3 v_concaveEdges;
// "No feature edge here" (FAR of src/masks/mesh-analysis.ts), until the model's data arrives.
const float NO_EDGE_DISTANCE = 1000.0;
#endif

uniform mat4 u_model;
uniform mat3 u_normalMatrix;
uniform mat4 u_viewProjection;

out vec3 v_worldPosition;
out vec3 v_modelPosition;
out vec3 v_normal;
#ifdef HAS_UV0
out vec2 v_uv0;
#endif
#ifdef HAS_UV1
out vec2 v_uv1;
#endif
#ifdef HAS_TANGENTS
out vec4 v_tangent;
#endif
#ifdef HAS_COLOR_0
out vec4 v_color;
#endif
#ifdef HAS_VERTEX_AO
out float v_ao;
#endif

void main() {
  vec3 position = a_position;
  vec3 normal = a_normal;
#ifdef HAS_TANGENTS
  vec3 tangent = a_tangent.xyz;
#endif
#ifdef HAS_DEFORM
  Deformed deformed = deformVertex();
  position = deformed.position;
  normal = deformed.normal;
#ifdef HAS_TANGENTS
  tangent = deformed.tangent;
#endif
#endif
#ifdef WATER_SURFACE
  // Water: displace the flat grid (y = 0) by the fBm height of this vertex (thesis Figure 8).
  ivec2 cell = ivec2(round((position.xz + u_gridHalfSize) / u_gridSpacing));
  vec4 hn = texelFetch(u_waterHeightMap, cell, 0);
  position.y += hn.x;
  normal = hn.yzw;
#endif
  vec4 world = u_model * vec4(position, 1.0);
  v_worldPosition = world.xyz;
#if defined(HAS_DEFORM) && NOISE_ANCHOR != NOISE_ANCHOR_SPACE
  v_modelPosition = a_position; // the rest pose: the noise moves with the surface
#else
  v_modelPosition = position;
#endif
  v_normal = normalize(u_normalMatrix * normal);
#ifdef HAS_UV0
  v_uv0 = a_uv0;
#endif
#ifdef HAS_UV1
  v_uv1 = a_uv1;
#endif
#ifdef HAS_TANGENTS
#if defined(HAS_DEFORM) && !defined(HAS_SKIN)
  v_tangent = vec4(normalize(mat3(u_model) * tangent), a_tangent.w * u_deformMirror);
#else
  v_tangent = vec4(normalize(mat3(u_model) * tangent), a_tangent.w);
#endif
#endif
#ifdef HAS_COLOR_0
  v_color = a_color;
#endif
#ifdef PLACEMENT_MASKS
#ifdef HAS_MESH_MASKS
  v_maskVertex = a_maskVertex;
  v_convexEdges = a_convexEdges;
  v_concaveEdges = a_concaveEdges;
#else
  v_maskVertex = vec3(NO_EDGE_DISTANCE, NO_EDGE_DISTANCE, 0.0);
  v_convexEdges = vec3(NO_EDGE_DISTANCE);
  v_concaveEdges = vec3(NO_EDGE_DISTANCE);
#endif
#endif
#ifdef HAS_VERTEX_AO
  v_ao = vertexAo(u_vertexAoMap, u_vertexAoWidth, VERTEX_NUMBER);
#endif
#ifdef BAKE
  // Texel row v·size counts from the top of the image, as glTF's v does; readPixels returns
  // rows bottom first, so row 0 read back is v = 0 and the image needs no flip.
  gl_Position = vec4(a_bakeUv * 2.0 - 1.0, 0.0, 1.0);
#else
  gl_Position = u_viewProjection * world;
#endif
}
