// common/constants.glsl — shared numeric constants for the shading chunks.
//
// Provides (preprocessor macros, no storage):
//   PI       π
//   INV_PI   1/π
//   EPSILON  small positive guard for divisions (e.g. the 4·NdotV·NdotL
//            Cook-Torrance denominator, as in LearnOpenGL, PBR/Lighting)
//
// Mirror: src/math/brdf.ts (PI, INV_PI, EPSILON) — change both together.

#ifndef COMMON_CONSTANTS_GLSL
#define COMMON_CONSTANTS_GLSL

#define PI 3.14159265359
#define INV_PI 0.31830988618
#define EPSILON 1e-4

#endif // COMMON_CONSTANTS_GLSL
