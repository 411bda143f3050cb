// geometry/deform.glsl -- the vertex stage's animation: morph targets, then the skin or the
// node matrix (entry/mesh.vert.glsl, under HAS_DEFORM, declares the inputs). CPU mirror:
// src/anim/deform.ts — change both together.
//
//   vec3 morphDelta(targets, width, vertices, target, slot, vertex)
//     one target's delta of one attribute: texel (target·MORPH_SLOTS + slot)·vertices + vertex of
//     the RGBA32F `targets`, at (i % width, i / width); slot 0 positions, then MORPH_NORMAL_SLOT /
//     MORPH_TANGENT_SLOT (−1: the targets have none)
//     morphed p = p₀ + Σ wₖ·Δpₖ, likewise normals and tangents, in mesh-local space
//       glTF 2.0 §3.7.2.2 "Morph Targets"
//   mat4 skinMatrix(joints, j, w)   Σ wᵢ·jointMatrix(jᵢ); jointMatrix = normalise · world(joint) ·
//                                   inverseBind, four texels (columns) in row j of `joints`
//       glTF 2.0 §3.7.3 "Skins" (the mesh node's own transform does not apply)
//   mat3 normalMatrixOf(m)          the cofactor of m (its inverse transpose up to a positive scale)
//   Deformed deformed(m, p, n, t)   p, n, t through the vertex's matrix m (skin, or
//                                   normalise · world(node)): normals by the cofactor of its upper
//                                   3×3, tangents by the 3×3 itself

#ifndef GEOMETRY_DEFORM_GLSL
#define GEOMETRY_DEFORM_GLSL

struct Deformed {
  vec3 position;
  vec3 normal;
  vec3 tangent;
};

#if defined(MORPH_TARGETS) && MORPH_TARGETS > 0
vec3 morphDelta(highp sampler2D targets, int width, int vertices, int target, int slot, int vertex) {
  int i = (target * MORPH_SLOTS + slot) * vertices + vertex;
  return texelFetch(targets, ivec2(i % width, i / width), 0).xyz;
}
#endif

mat4 jointMatrix(highp sampler2D joints, float joint) {
  int row = int(joint + 0.5);
  return mat4(texelFetch(joints, ivec2(0, row), 0), texelFetch(joints, ivec2(1, row), 0),
              texelFetch(joints, ivec2(2, row), 0), texelFetch(joints, ivec2(3, row), 0));
}

mat4 skinMatrix(highp sampler2D joints, vec4 j, vec4 w) {
  return w.x * jointMatrix(joints, j.x) + w.y * jointMatrix(joints, j.y)
       + w.z * jointMatrix(joints, j.z) + w.w * jointMatrix(joints, j.w);
}

// The cofactor matrix of a 3×3 (columns c1×c2, c2×c0, c0×c1) is its inverse transpose times the
// determinant: the same normal direction, defined even for a singular matrix, and cheaper than
// inverse(). Its sign is flipped for a mirror so normals keep pointing out (as src/anim/deform.ts).
mat3 normalMatrixOf(mat3 m) {
  mat3 c = mat3(cross(m[1], m[2]), cross(m[2], m[0]), cross(m[0], m[1]));
  return dot(m[0], c[0]) < 0.0 ? -c : c;
}

Deformed deformed(mat4 m, vec3 p, vec3 n, vec3 t) {
  mat3 linear = mat3(m);
  Deformed d;
  d.position = (m * vec4(p, 1.0)).xyz;
  vec3 nn = normalMatrixOf(linear) * n;
  d.normal = dot(nn, nn) > 0.0 ? normalize(nn) : n; // flattened onto the normal's own line: keep it
  d.tangent = normalize(linear * t);
  return d;
}

#endif
