#version 300 es
// The floor: one square from gl_VertexID (a 4-vertex triangle strip), at the floor's height
// under the model. Out: v_uv, the position in the contact-shadow map.

precision highp float;

uniform mat4 u_viewProjection;
uniform vec4 u_floor; // (centreX, floorY, centreZ, halfSize)

out vec2 v_uv;

void main() {
  vec2 corner = vec2(float(gl_VertexID & 1), float((gl_VertexID >> 1) & 1)) * 2.0 - 1.0;
  v_uv = corner * 0.5 + 0.5;
  vec3 p = vec3(u_floor.x + corner.x * u_floor.w, u_floor.y, u_floor.z + corner.y * u_floor.w);
  gl_Position = u_viewProjection * vec4(p, 1.0);
}
