// material/normal.glsl -- the shading normal of a glTF primitive: the interpolated vertex
// normal, turned towards the viewer on the back of a double-sided surface, then tilted by the
// tangent-space normal map.
//
//   facingNormal(n, frontFacing)          normalize(n), negated on back faces with DOUBLE_SIDED
//   tbnFromTangent(N, tangent)            the file's tangents (glTF 2.0 section 3.7.2.1,
//                                         bitangent = cross(N, T) · w)
//   tbnFromDerivatives(N, P, uv)          without tangents: from screen-space derivatives of
//                                         position and UV
//   perturbNormal(tbn, texel, scale)      normalize(tbn · ((2 texel - 1) with xy scaled))
//   normalMapped(N, tangent, frontFacing, P, uv, texel, scale)
//                                         the above together: the frame from the tangents with
//                                         HAS_TANGENTS (flipped with the normal on back faces
//                                         of DOUBLE_SIDED), else from the derivatives
// Reference: glTF 2.0 section 3.9.3 (normalTexture.scale); Schüler 2013, "Normal Mapping
//   Without Precomputed Tangents" (cotangent frame).

#ifndef MATERIAL_NORMAL_GLSL
#define MATERIAL_NORMAL_GLSL

vec3 facingNormal(vec3 interpolated, bool frontFacing) {
  vec3 N = normalize(interpolated);
#ifdef DOUBLE_SIDED
  if (!frontFacing) N = -N;
#endif
  return N;
}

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

vec3 normalMapped(vec3 N, vec4 tangent, bool frontFacing, vec3 position, vec2 uv, vec3 mapTexel, float scale) {
#ifdef HAS_TANGENTS
#ifdef DOUBLE_SIDED
  if (!frontFacing) tangent.xyz = -tangent.xyz;
#endif
  mat3 tbn = tbnFromTangent(N, tangent);
#else
  mat3 tbn = tbnFromDerivatives(N, position, uv);
#endif
  return perturbNormal(tbn, mapTexel, scale);
}

#endif
