#version 300 es
// Texture bake, second pass: the first pass' world-space shading normal (u_worldNormal, w = 1
// where covered) in the tangent frame (T, B, N) a viewer builds from this texel's interpolated
// normal and tangent: T Gram-Schmidt-orthogonalised against N, B = cross(N, T) · w. The frame is
// orthonormal, so its inverse is its transpose: n_tangent = (N'·T, N'·B, N'·N), stored as n/2 + 1/2.
// Reference: glTF 2.0 section 3.7.2.1 (bitangent = cross(normal, tangent.xyz) · tangent.w) and
//   3.9.3 (normal textures); material/normal.glsl tbnFromTangent (the same frame when shading).

precision highp float;

uniform highp sampler2D u_worldNormal;

in vec3 v_normal;
in vec4 v_tangent;

out vec4 encoded;

void main() {
  vec4 shading = texelFetch(u_worldNormal, ivec2(gl_FragCoord.xy), 0);
  if (shading.w < 0.5) {
    encoded = vec4(0.0); // not covered by the first pass: left to the dilation
    return;
  }
  vec3 N = normalize(v_normal);
  vec3 T = normalize(v_tangent.xyz - N * dot(N, v_tangent.xyz));
  vec3 B = cross(N, T) * (v_tangent.w < 0.0 ? -1.0 : 1.0);
  vec3 n = normalize(vec3(dot(shading.xyz, T), dot(shading.xyz, B), dot(shading.xyz, N)));
  encoded = vec4(n * 0.5 + 0.5, 1.0);
}
