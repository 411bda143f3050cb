// noise/fractal-variants.glsl -- test-only: the separate fractals of the thesis, as thin
// wrappers over the two octave loops of noise/fractal.glsl.
//
// Purpose
//   The app reads fBm, turbulence and marble together from noise/field.glsl; the GPU parity
//   test (tests/e2e/noise-parity.spec.ts) checks each one alone, with and without gradient and
//   band limit, against its CPU mirror in src/math/noise.ts. No loop here: every function is
//   octaveSums / octaveSumsGrad (unshifted lattice) plus marbleValue / marbleGradient, so the
//   test exercises the app's own octave arithmetic. Not shipped (tests/glsl, not src/shaders).
//
// Signatures (F = float frequency, float amplitude, float persistence, float lacunarity,
//             int octaves; M = vec3 axis, float k, float s)
//   float turbulence(vec3 p, F)              float marble(vec3 p, F, M)
//   vec4  turbulenceGrad(vec3 p, F)          vec4  marbleGrad(vec3 p, F, M)
//   float fbmBL / turbulenceBL(vec3 p, F, float footprint)
//   float marbleBL(vec3 p, F, M, float footprint)
//   vec4  fbmGradBL / turbulenceGradBL(vec3 p, F, float footprint)
//   vec4  marbleGradBL(vec3 p, F, M, float footprint)
//   (fbm and fbmGrad are in noise/fractal.glsl: the water study uses them.)
//
// Author: Patina. Needs noise/fractal.glsl (included). GLSL ES 3.00.

#ifndef NOISE_FRACTAL_VARIANTS_GLSL
#define NOISE_FRACTAL_VARIANTS_GLSL

#include "noise/fractal.glsl"

float turbulence(vec3 p, float frequency, float amplitude, float persistence, float lacunarity, int octaves)
{
  return octaveSums(p, frequency, amplitude, persistence, lacunarity, octaves, 0.0, GLSL_NOISE_LATTICE).y;
}

float marble(vec3 p, float frequency, float amplitude, float persistence, float lacunarity, int octaves,
             vec3 axis, float k, float s)
{
  return marbleValue(fbm(p, frequency, amplitude, persistence, lacunarity, octaves), p, axis, k, s);
}

vec4 turbulenceGrad(vec3 p, float frequency, float amplitude, float persistence, float lacunarity, int octaves)
{
  return octaveSumsGrad(p, frequency, amplitude, persistence, lacunarity, octaves, 0.0, GLSL_NOISE_LATTICE).turbulence;
}

vec4 marbleGrad(vec3 p, float frequency, float amplitude, float persistence, float lacunarity, int octaves,
                vec3 axis, float k, float s)
{
  return marbleGradient(fbmGrad(p, frequency, amplitude, persistence, lacunarity, octaves), p, axis, k, s);
}

float fbmBL(vec3 p, float frequency, float amplitude, float persistence, float lacunarity, int octaves,
            float footprint)
{
  return octaveSums(p, frequency, amplitude, persistence, lacunarity, octaves, footprint, GLSL_NOISE_LATTICE).x;
}

float turbulenceBL(vec3 p, float frequency, float amplitude, float persistence, float lacunarity, int octaves,
                   float footprint)
{
  return octaveSums(p, frequency, amplitude, persistence, lacunarity, octaves, footprint, GLSL_NOISE_LATTICE).y;
}

float marbleBL(vec3 p, float frequency, float amplitude, float persistence, float lacunarity, int octaves,
               vec3 axis, float k, float s, float footprint)
{
  return marbleValue(fbmBL(p, frequency, amplitude, persistence, lacunarity, octaves, footprint), p, axis, k, s);
}

vec4 fbmGradBL(vec3 p, float frequency, float amplitude, float persistence, float lacunarity, int octaves,
               float footprint)
{
  return octaveSumsGrad(p, frequency, amplitude, persistence, lacunarity, octaves, footprint, GLSL_NOISE_LATTICE).fbm;
}

vec4 turbulenceGradBL(vec3 p, float frequency, float amplitude, float persistence, float lacunarity, int octaves,
                      float footprint)
{
  return octaveSumsGrad(p, frequency, amplitude, persistence, lacunarity, octaves, footprint, GLSL_NOISE_LATTICE).turbulence;
}

vec4 marbleGradBL(vec3 p, float frequency, float amplitude, float persistence, float lacunarity, int octaves,
                  vec3 axis, float k, float s, float footprint)
{
  return marbleGradient(fbmGradBL(p, frequency, amplitude, persistence, lacunarity, octaves, footprint), p, axis, k, s);
}

#endif // NOISE_FRACTAL_VARIANTS_GLSL
