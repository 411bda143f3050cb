// environment/sh9.glsl -- the nine real spherical harmonics of bands 0-2, which carry the
// diffuse irradiance of an environment (its higher bands are filtered away by the cosine lobe).
//
//   float shBasis(int i, vec3 n)   Y_i(n), i = 0..8 in the order (0,0) (1,-1) (1,0) (1,1) (2,-2)
//                                  (2,-1) (2,0) (2,1) (2,2); n unit
//   Constants: 0.282095, 0.488603, 1.092548, 0.315392, 0.546274.
// Reference: Ramamoorthi and Hanrahan 2001, "An Efficient Representation for Irradiance
//   Environment Maps" (eq. 3, 12); Sloan 2008, "Stupid Spherical Harmonics Tricks".
// Mirror: src/math/ibl.ts (shBasis) -- change both together.

#ifndef ENVMAP_SH9_GLSL
#define ENVMAP_SH9_GLSL

float shBasis(int i, vec3 n) {
  if (i == 0) return 0.282095;
  if (i == 1) return 0.488603 * n.y;
  if (i == 2) return 0.488603 * n.z;
  if (i == 3) return 0.488603 * n.x;
  if (i == 4) return 1.092548 * n.x * n.y;
  if (i == 5) return 1.092548 * n.y * n.z;
  if (i == 6) return 0.315392 * (3.0 * n.z * n.z - 1.0);
  if (i == 7) return 1.092548 * n.x * n.z;
  return 0.546274 * (n.x * n.x - n.y * n.y);
}

#endif
