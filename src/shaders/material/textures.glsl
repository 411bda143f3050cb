// glTF texture lookups: texture-coordinate set selection and KHR_texture_transform.
// Inputs: the two UV sets (zero when absent) and a 3×3 UV transform per texture.
// Reference: KHR_texture_transform, "offset, rotation, scale" applied as T·R·S to (u, v, 1).

#ifndef MATERIAL_TEXTURES_GLSL
#define MATERIAL_TEXTURES_GLSL

vec2 pickUv(int set, vec2 uv0, vec2 uv1) {
  return set == 1 ? uv1 : uv0;
}

vec2 transformUv(mat3 transform, vec2 uv) {
  return (transform * vec3(uv, 1.0)).xy;
}

#endif
