// noise/common.glsl -- lattice hashing and fade helpers of the textureless GLSL noise.
//
// Purpose
//   The building blocks of noise/perlin.glsl (and of the test-only noise/simplex.glsl in
//   tests/glsl): a permutation polynomial replaces Perlin's permutation table, so the noise
//   needs no texture and no uniform. The first five functions are copied verbatim from the reference (names and
//   operation order kept, so the noise code reads like the paper and stays bit-identical
//   to it); fadeDerivative is Patina's addition for the analytic gradients.
//
// Functions (inputs -> outputs)
//   vec3 mod289(vec3 x)          x mod 289, as x - floor(x * (1/289)) * 289; exact for the
//   vec4 mod289(vec4 x)          integers the noise feeds it (all below 2^24, float32-safe)
//   vec4 permute(vec4 x)         (34 x^2 + x) mod 289, a permutation of the integers 0..288
//                                (input: integers in [0, 578); output: integers in [0, 289))
//   vec4 taylorInvSqrt(vec4 r)   1.79284291400159 - 0.85373472095314 * r, the first-order
//                                Taylor expansion of 1/sqrt(r) around r = 0.7; scales the
//                                lattice gradients g by about 1/|g| (r = |g|^2; exact at 0.7
//                                only, so normalised lengths vary: part of the reference)
//   vec3 fade(vec3 t)            Perlin's quintic 6t^5 - 15t^4 + 10t^3 (t in [0, 1]); its
//                                first and second derivatives vanish at 0 and 1 (C2 noise)
//   vec3 fadeDerivative(vec3 t)  d/dt fade(t) = 30 t^2 (t - 1)^2, as 30 t^2 (t (t - 2) + 1)
//
// No state, no uniforms, no in/out; GLSL ES 3.00 (also valid GLSL ES 1.00).
//
// Author / credit
//   mod289, permute, taylorInvSqrt, fade: Stefan Gustavson and Ian McEwan (Ashima Arts),
//   webgl-noise, classic noise version 2011-10-11; here as in the npm package glsl-noise
//   (node_modules/glsl-noise/classic/3d.glsl). fadeDerivative: Patina.
// Licence of the algorithm / code: MIT -- Copyright (C) 2011 Ashima Arts, Copyright (C) 2011
//   Stefan Gustavson (see node_modules/glsl-noise/LICENSE).
// References
//   S. Gustavson, I. McEwan, "Efficient computational noise in GLSL", JGT 16(2), 2012,
//   https://github.com/ashima/webgl-noise (now https://github.com/stegu/webgl-noise);
//   K. Perlin, "Improving noise", SIGGRAPH 2002 (the quintic fade).
//
// Mirror: src/math/noise.ts -- change both together. tests/unit/shaders/noise/common.test.ts
// checks that the reference bodies here equal glsl-noise's (whitespace and comments ignored).

#ifndef NOISE_COMMON_GLSL
#define NOISE_COMMON_GLSL

vec3 mod289(vec3 x)
{
  return x - floor(x * (1.0 / 289.0)) * 289.0;
}

vec4 mod289(vec4 x)
{
  return x - floor(x * (1.0 / 289.0)) * 289.0;
}

vec4 permute(vec4 x)
{
  return mod289(((x*34.0)+1.0)*x);
}

vec4 taylorInvSqrt(vec4 r)
{
  return 1.79284291400159 - 0.85373472095314 * r;
}

vec3 fade(vec3 t) {
  return t*t*t*(t*(t*6.0-15.0)+10.0);
}

vec3 fadeDerivative(vec3 t) {
  return 30.0 * t * t * (t * (t - 2.0) + 1.0);
}

#endif // NOISE_COMMON_GLSL
