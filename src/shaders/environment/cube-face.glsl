// environment/cube-face.glsl -- the direction a texel of a cube-map face stands for, for the
// passes that render into a cube face one texel per fragment.
//
//   vec3 cubeFaceDirection(int face, vec2 uv)
//     in:  face 0..5 = +X, -X, +Y, -Y, +Z, -Z; uv in [-1, 1] across the face (s, t of the spec)
//     out: unit direction (world frame of the environment)
//   float cubeTexelSolidAngle(vec2 uv, float texelSize)
//     the solid angle of a texel at uv, texelSize its width in uv units: dA / (1 + u² + v²)^(3/2)
// Reference: OpenGL ES 3.0 spec, section 3.8.10 (cube map face selection, Table 3.21);
//   the solid angle of a texel: Driscoll 2012, "Cubemap texel solid angle" (differential form).

#ifndef ENVMAP_CUBE_FACE_GLSL
#define ENVMAP_CUBE_FACE_GLSL

vec3 cubeFaceDirection(int face, vec2 uv) {
  vec3 d;
  if (face == 0) d = vec3(1.0, -uv.y, -uv.x);
  else if (face == 1) d = vec3(-1.0, -uv.y, uv.x);
  else if (face == 2) d = vec3(uv.x, 1.0, uv.y);
  else if (face == 3) d = vec3(uv.x, -1.0, -uv.y);
  else if (face == 4) d = vec3(uv.x, -uv.y, 1.0);
  else d = vec3(-uv.x, -uv.y, -1.0);
  return normalize(d);
}

float cubeTexelSolidAngle(vec2 uv, float texelSize) {
  float r2 = 1.0 + dot(uv, uv);
  return texelSize * texelSize / (r2 * sqrt(r2));
}

#endif
