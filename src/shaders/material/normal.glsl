// Shading normal from a tangent-space normal map.
// With file tangents the TBN comes from them (glTF 2.0 §3.7.2.1, bitangent = cross(N, T)·w);
// without, it is built from screen-space derivatives of position and UV.
// Reference: Schüler 2013, "Normal Mapping Without Precomputed Tangents" (cotangent frame).

#ifndef MATERIAL_NORMAL_GLSL
#define MATERIAL_NORMAL_GLSL

mat3 tbnFromTangent(vec3 N, vec4 tangent) {
  vec3 T = normalize(tangent.xyz - N * dot(N, tangent.xyz));
  vec3 B = cross(N, T) * tangent.w;
  return mat3(T, B, N);
}

// Schüler 2013: solve the 2×2 system of dFdx/dFdy(position) and dFdx/dFdy(uv).
mat3 tbnFromDerivatives(vec3 N, vec3 position, vec2 uv) {
  vec3 dp1 = dFdx(position);
  vec3 dp2 = dFdy(position);
  vec2 duv1 = dFdx(uv);
  vec2 duv2 = dFdy(uv);
  vec3 dp2perp = cross(dp2, N);
  vec3 dp1perp = cross(N, dp1);
  vec3 T = dp2perp * duv1.x + dp1perp * duv2.x;
  vec3 B = dp2perp * duv1.y + dp1perp * duv2.y;
  float invmax = inversesqrt(max(max(dot(T, T), dot(B, B)), 1e-20));
  return mat3(T * invmax, B * invmax, N);
}

vec3 perturbNormal(mat3 tbn, vec3 mapTexel, float scale) {
  vec3 n = mapTexel * 2.0 - 1.0;
  n.xy *= scale; // glTF normalTexture.scale scales X and Y
  return normalize(tbn * n);
}

#endif
