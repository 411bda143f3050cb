// material/textures.glsl -- glTF texture lookups: texture-coordinate set selection and
// KHR_texture_transform.
//
//   pickUv(set, uv0, uv1)                     TEXCOORD_<set> (zero when the mesh has none)
//   transformUv(T, uv)                        (T · (u, v, 1)).xy
//   slotUv(T, set, uv0, uv1)                  the coordinates a texture slot reads at
//   sampleSlot(map, T, set, uv0, uv1)         the slot's texel there
// Reference: glTF 2.0 section 3.8 (textures, texCoord); KHR_texture_transform, "offset,
//   rotation, scale" applied as T·R·S to (u, v, 1).

#ifndef MATERIAL_TEXTURES_GLSL
#define MATERIAL_TEXTURES_GLSL

vec2 pickUv(int set, vec2 uv0, vec2 uv1) {
  return set == 1 ? uv1 : uv0;
}

vec2 transformUv(mat3 transform, vec2 uv) {
  return (transform * vec3(uv, 1.0)).xy;
}

vec2 slotUv(mat3 transform, int set, vec2 uv0, vec2 uv1) {
  return transformUv(transform, pickUv(set, uv0, uv1));
}

vec4 sampleSlot(sampler2D map, mat3 transform, int set, vec2 uv0, vec2 uv1) {
  return texture(map, slotUv(transform, set, uv0, uv1));
}

#endif
