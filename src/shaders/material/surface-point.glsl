// material/surface-point.glsl -- the shaded point: what the material stages produce and the
// lighting consumes.
//
//   SurfacePoint  position (world), N (unit shading normal), V (unit, towards the eye),
//                 albedo (linear RGB), metallic [0,1], roughness (perceptual) [0.02,1], ao [0,1]
// Reference: the metallic-roughness parameterisation of glTF 2.0 (section 3.9.2) and
//   LearnOpenGL, "PBR / Theory".

#ifndef MATERIAL_SURFACE_POINT_GLSL
#define MATERIAL_SURFACE_POINT_GLSL

struct SurfacePoint {
  vec3 position; // world
  vec3 N;        // unit shading normal
  vec3 V;        // unit, towards the eye
  vec3 albedo;   // linear
  float metallic;
  float roughness; // perceptual
  float ao;
};

#endif
