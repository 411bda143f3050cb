#version 300 es
// Texture bake, second pass (src/export/bake/texture-bake.ts): the exported primitive drawn in
// texture space with its own frame — its normals and the MikkTSpace tangents written into the
// file — so the bumped normal of the first pass can be stored relative to exactly the frame a
// viewer will rebuild. Directions go through the node's matrices (u_normalMatrix: inverse
// transpose; u_tangentMatrix: the upper 3×3), as a viewer transforms them.

precision highp float;

layout(location = 1) in vec3 a_normal;
layout(location = 4) in vec4 a_tangent;
layout(location = 14) in vec2 a_bakeUv;

uniform mat3 u_normalMatrix;
uniform mat3 u_tangentMatrix;

out vec3 v_normal;
out vec4 v_tangent;

void main() {
  v_normal = u_normalMatrix * a_normal;
  v_tangent = vec4(u_tangentMatrix * a_tangent.xyz, a_tangent.w);
  gl_Position = vec4(a_bakeUv * 2.0 - 1.0, 0.0, 1.0); // as mesh.vert.glsl under BAKE
}
