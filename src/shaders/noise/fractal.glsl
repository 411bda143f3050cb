// noise/fractal.glsl -- octave sums of classic noise: fBm, turbulence and marble, each with
// an analytic-gradient variant and a band-limited (anti-aliased) variant.
//
// Purpose
//   The thesis' "sum of octaves" (chapter 1): octave i samples cnoise at frequency
//   f_i = frequency * lacunarity^i with amplitude a_i = amplitude * persistence^i.
//     fbm(p)        = sum_i a_i * n_i                       n_i = cnoise(f_i * p)
//     turbulence(p) = sum_i a_i * |n_i|                     (thesis Figure 3; >= 0)
//     marble(p)     = |sin(k * dot(axis, p) + s * fbm(p))|  (in [0, 1]; thesis: axis = x,
//                                                            k = s = 1: vertical veins)
//   The *Grad variants return vec4(value, d/dx, d/dy, d/dz), built on cnoiseGrad:
//     grad fbm        = sum_i a_i * f_i * grad n(f_i p)
//     grad turbulence = sum_i a_i * f_i * sign(n_i) * grad n(f_i p)   (kink where n_i = 0)
//     grad marble     = sign(sin T) * cos(T) * (k * axis + s * grad fbm),
//                       T = k * dot(axis, p) + s * fbm(p)              (kink where sin T = 0)
//   The value-only functions call cnoise only (cheaper); their value equals .x of the
//   *Grad variant with the same arguments (same operations; bit-identical on SwiftShader).
//
// Signatures (p: noise-space position, e.g. the normalised model-frame position)
//   float fbm       (vec3 p, float frequency, float amplitude, float persistence,
//                    float lacunarity, int octaves)
//   float turbulence(... same ...)
//   float marble    (... same ..., vec3 axis, float k, float s)
//   vec4  fbmGrad / turbulenceGrad / marbleGrad        (same arguments as above)
//   float fbmBL / turbulenceBL / marbleBL              (same arguments + float footprint)
//   vec4  fbmGradBL / turbulenceGradBL / marbleGradBL  (same arguments + float footprint)
//   float octaveWeight(float frequency, float footprint)
//   Thesis / CONTRACT.md section 7 parameters: frequency 4, amplitude 0.5, persistence 0.5,
//   lacunarity 2, octaves 4, i.e. fbm(p, 4.0, 0.5, 0.5, 2.0, 4) is the contract's fbm(p).
//
// Octaves: 1..NOISE_MAX_OCTAVES (8). The loops run to the constant 8 and break at
//   `octaves`; octaves <= 0 gives 0, octaves > 8 is treated as 8.
//
// Band-limiting (the *BL variants): `footprint` is the size of one pixel in the space of p,
//   computed by the caller, e.g. length(fwidth(p)) (or max of the two screen derivatives).
//   Octave i's weight is multiplied by
//     octaveWeight(f_i, footprint) = 1 - smoothstep(0.25, 0.5, f_i * footprint)
//   f_i * footprint is the pixel size in lattice cells of octave i (the noise has about one
//   feature per lattice cell). Below 0.25 (4 or more pixels per cell) the octave is kept
//   whole; at 0.5 and above (2 pixels per cell or fewer: the Nyquist limit for features one
//   cell wide) it would only alias, so its weight is 0 and it is not evaluated at all; between
//   it fades out smoothly, so octaves disappear without popping as the camera moves away.
//   footprint = 0.0 turns band-limiting off: every weight is exactly 1 and each *BL
//   function returns exactly what its unlimited counterpart returns. The weight is a
//   constant for the purpose of the gradient (footprint is a per-pixel input, not a
//   function of p). Removed octaves of turbulence also remove their mean (|n| > 0 on
//   average), so distant turbulence gets slightly lower; callers may compensate. The sine
//   carrier of marble is not band-limited (only its fBm is).
//
// Time: the functions have no time argument; animate with f(p + velocity * t, ...) or
//   f(vec3(p.xy, p.z + t), ...) (the thesis animates water with fbm(x, y + t * flow, t)).
//
// Author / credit: Patina. Octave sums after K. Perlin, "An image synthesizer", SIGGRAPH
//   1985 (turbulence, marble) and F. K. Musgrave in D. Ebert et al., "Texturing and
//   Modeling: A Procedural Approach" (fBm, lacunarity); band-limiting ("clamping") after
//   A. Norton, A. Rockwood, P. Skolmoski, "Clamping: a method of antialiasing textured
//   surfaces by bandwidth limiting in object space", SIGGRAPH 1982.
//   Thesis: B. F. D. Fragoso, "Aplicacao de textura e bump procedural em superficies",
//   PUC-Rio 2019 (/work/shared/reference/THESIS.md, chapters 1 and 3).
// Licence of the algorithm: the noise is MIT (see noise/perlin.glsl); the octave sums are
//   textbook techniques under no licence.
//
// Needs noise/perlin.glsl (included). GLSL ES 3.00; no state, no uniforms, no in/out.
// Mirror: src/math/noise.ts -- change both together.

#ifndef NOISE_FRACTAL_GLSL
#define NOISE_FRACTAL_GLSL

#include "noise/perlin.glsl"

#define NOISE_MAX_OCTAVES 8

// Weight of an octave of frequency `frequency` for a pixel footprint `footprint` (both in
// the space of p): 1 when the octave is coarse, 0 when it is finer than about 2 pixels.
float octaveWeight(float frequency, float footprint)
{
  return 1.0 - smoothstep(0.25, 0.5, frequency * footprint);
}

// ---- value only (cnoise) -----------------------------------------------------------------

float fbm(vec3 p, float frequency, float amplitude, float persistence, float lacunarity, int octaves)
{
  float sum = 0.0;
  float f = frequency;
  float a = amplitude;
  for (int i = 0; i < NOISE_MAX_OCTAVES; ++i) {
    if (i >= octaves) break;
    sum += a * cnoise(f * p);
    f *= lacunarity;
    a *= persistence;
  }
  return sum;
}

float turbulence(vec3 p, float frequency, float amplitude, float persistence, float lacunarity, int octaves)
{
  float sum = 0.0;
  float f = frequency;
  float a = amplitude;
  for (int i = 0; i < NOISE_MAX_OCTAVES; ++i) {
    if (i >= octaves) break;
    sum += a * abs(cnoise(f * p));
    f *= lacunarity;
    a *= persistence;
  }
  return sum;
}

float marble(vec3 p, float frequency, float amplitude, float persistence, float lacunarity, int octaves,
             vec3 axis, float k, float s)
{
  return abs(sin(k * dot(axis, p) + s * fbm(p, frequency, amplitude, persistence, lacunarity, octaves)));
}

// ---- value and gradient (cnoiseGrad) -----------------------------------------------------

vec4 fbmGrad(vec3 p, float frequency, float amplitude, float persistence, float lacunarity, int octaves)
{
  vec4 sum = vec4(0.0);
  float f = frequency;
  float a = amplitude;
  for (int i = 0; i < NOISE_MAX_OCTAVES; ++i) {
    if (i >= octaves) break;
    vec4 n = cnoiseGrad(f * p);
    sum += a * vec4(n.x, f * n.yzw);
    f *= lacunarity;
    a *= persistence;
  }
  return sum;
}

vec4 turbulenceGrad(vec3 p, float frequency, float amplitude, float persistence, float lacunarity, int octaves)
{
  vec4 sum = vec4(0.0);
  float f = frequency;
  float a = amplitude;
  for (int i = 0; i < NOISE_MAX_OCTAVES; ++i) {
    if (i >= octaves) break;
    vec4 n = cnoiseGrad(f * p);
    sum += a * vec4(abs(n.x), sign(n.x) * f * n.yzw);
    f *= lacunarity;
    a *= persistence;
  }
  return sum;
}

vec4 marbleGrad(vec3 p, float frequency, float amplitude, float persistence, float lacunarity, int octaves,
                vec3 axis, float k, float s)
{
  vec4 n = fbmGrad(p, frequency, amplitude, persistence, lacunarity, octaves);
  float theta = k * dot(axis, p) + s * n.x;
  float sinTheta = sin(theta);
  return vec4(abs(sinTheta), sign(sinTheta) * cos(theta) * (k * axis + s * n.yzw));
}

// ---- band-limited value only -------------------------------------------------------------

float fbmBL(vec3 p, float frequency, float amplitude, float persistence, float lacunarity, int octaves,
            float footprint)
{
  float sum = 0.0;
  float f = frequency;
  float a = amplitude;
  for (int i = 0; i < NOISE_MAX_OCTAVES; ++i) {
    if (i >= octaves) break;
    float w = octaveWeight(f, footprint);
    if (w > 0.0) sum += (a * w) * cnoise(f * p);
    f *= lacunarity;
    a *= persistence;
  }
  return sum;
}

float turbulenceBL(vec3 p, float frequency, float amplitude, float persistence, float lacunarity, int octaves,
                   float footprint)
{
  float sum = 0.0;
  float f = frequency;
  float a = amplitude;
  for (int i = 0; i < NOISE_MAX_OCTAVES; ++i) {
    if (i >= octaves) break;
    float w = octaveWeight(f, footprint);
    if (w > 0.0) sum += (a * w) * abs(cnoise(f * p));
    f *= lacunarity;
    a *= persistence;
  }
  return sum;
}

float marbleBL(vec3 p, float frequency, float amplitude, float persistence, float lacunarity, int octaves,
               vec3 axis, float k, float s, float footprint)
{
  return abs(sin(k * dot(axis, p) + s * fbmBL(p, frequency, amplitude, persistence, lacunarity, octaves, footprint)));
}

// ---- band-limited value and gradient -----------------------------------------------------

vec4 fbmGradBL(vec3 p, float frequency, float amplitude, float persistence, float lacunarity, int octaves,
               float footprint)
{
  vec4 sum = vec4(0.0);
  float f = frequency;
  float a = amplitude;
  for (int i = 0; i < NOISE_MAX_OCTAVES; ++i) {
    if (i >= octaves) break;
    float w = octaveWeight(f, footprint);
    if (w > 0.0) {
      vec4 n = cnoiseGrad(f * p);
      sum += (a * w) * vec4(n.x, f * n.yzw);
    }
    f *= lacunarity;
    a *= persistence;
  }
  return sum;
}

vec4 turbulenceGradBL(vec3 p, float frequency, float amplitude, float persistence, float lacunarity, int octaves,
                      float footprint)
{
  vec4 sum = vec4(0.0);
  float f = frequency;
  float a = amplitude;
  for (int i = 0; i < NOISE_MAX_OCTAVES; ++i) {
    if (i >= octaves) break;
    float w = octaveWeight(f, footprint);
    if (w > 0.0) {
      vec4 n = cnoiseGrad(f * p);
      sum += (a * w) * vec4(abs(n.x), sign(n.x) * f * n.yzw);
    }
    f *= lacunarity;
    a *= persistence;
  }
  return sum;
}

vec4 marbleGradBL(vec3 p, float frequency, float amplitude, float persistence, float lacunarity, int octaves,
                  vec3 axis, float k, float s, float footprint)
{
  vec4 n = fbmGradBL(p, frequency, amplitude, persistence, lacunarity, octaves, footprint);
  float theta = k * dot(axis, p) + s * n.x;
  float sinTheta = sin(theta);
  return vec4(abs(sinTheta), sign(sinTheta) * cos(theta) * (k * axis + s * n.yzw));
}

#endif // NOISE_FRACTAL_GLSL
