// noise/fractal.glsl -- the octave loops of classic noise: fBm and turbulence together, with
// or without their analytic gradient, optionally band-limited, on a seed-shifted lattice.
//
// Purpose
//   The thesis' "sum of octaves" (chapter 1): octave i samples cnoise at frequency
//   f_i = frequency * lacunarity^i with amplitude a_i = amplitude * persistence^i.
//     fbm(p)        = sum_i a_i * w_i * n_i      n_i = cnoise(f_i * p + phase, shift)
//     turbulence(p) = sum_i a_i * w_i * |n_i|               (thesis Figure 3; >= 0)
//     grad fbm        = sum_i a_i * w_i * f_i * grad n_i
//     grad turbulence = sum_i a_i * w_i * f_i * sign(n_i) * grad n_i   (kink where n_i = 0)
//   Every fractal of Patina is built on the two loops below (one value-only, one with the
//   gradient), so the octave arithmetic exists once: noise/field.glsl (the app's layers and
//   studies), fbm / fbmGrad here (the water study), and the test-only variants of
//   tests/glsl/noise/fractal-variants.glsl. Marble is derived from fBm (marbleValue,
//   marbleGradient): m = |sin(T)|, T = k * dot(axis, p) + s * fbm(p),
//   grad m = sign(sin T) * cos(T) * (k * axis + s * grad fbm)   (kink where sin T = 0).
//
// Signatures (p: noise-space position, e.g. the normalised model-frame position)
//   vec2        octaveSums    (vec3 p, float frequency, float amplitude, float persistence,
//                              float lacunarity, int octaves, float footprint,
//                              NoiseLattice lattice)
//                 -> vec2(fbm, turbulence)                            (cnoise only: cheaper)
//   OctaveSums  octaveSumsGrad(... same ...)
//                 -> .fbm, .turbulence: vec4(value, d/dx, d/dy, d/dz)  (cnoiseGrad)
//   float fbm    (vec3 p, float frequency, float amplitude, float persistence, float lacunarity,
//                 int octaves)               = octaveSums(..., 0.0, GLSL_NOISE_LATTICE).x
//   vec4  fbmGrad(... same ...)              = octaveSumsGrad(..., 0.0, GLSL_NOISE_LATTICE).fbm
//   float marbleValue   (float fbmValue, vec3 p, vec3 axis, float k, float s)
//   vec4  marbleGradient(vec4 fbmGradient, vec3 p, vec3 axis, float k, float s)
//   float octaveWeight(float frequency, float footprint)
//   OctaveSums  tiledOctaveSums(sampler3D volume, vec3 tileP, vec3 tileOffsets[8], float frequency,
//                               float amplitude, float persistence, float lacunarity, float footprint)
//                 the same sums from the fast noise's tiled volume (noise/tiled.glsl) for
//                 NOISE_OCTAVES octaves; only in programs with NOISE_TILED
//   The value of the value-only loop equals .x of the gradient loop (same operations;
//   bit-identical on SwiftShader). Thesis / CONTRACT.md section 7 parameters: frequency 4,
//   amplitude 0.5, persistence 0.5, lacunarity 2, octaves 4: fbm(p, 4.0, 0.5, 0.5, 2.0, 4).
//
// Octaves: 1..NOISE_MAX_OCTAVES (8); octaves <= 0 gives 0. Callers pass a compile-time
//   constant (NOISE_OCTAVES, which the schema keeps in 1..8), so after inlining the loop
//   `i < octaves` has a constant trip count and the compiler unrolls it.
// No branches: nothing inside the loops is conditional (no `break`, no `if (w > 0.0)` to skip
//   a faded-out octave). SwiftShader runs both sides of a branch, so a skip saved nothing and
//   its masking cost a lot: on the benchmark's corrosion (960x540 sphere) the frame went from
//   2.59x to 2.22x the plain PBR frame when the loop lost its `break` and its `if`. A weight
//   of 0 adds (a * 0) * n = +-0, so the sums are bit-identical to the skipping loop.
//
// Lattice: NoiseLattice(shift, phase), the same for every octave; noise/field.glsl derives it
//   from the seed. GLSL_NOISE_LATTICE (both 0) is glsl-noise's cnoise, bit for bit.
//
// Band-limiting: `footprint` is the size of one pixel in the space of p, computed by the
//   caller, e.g. max(length(dFdx(p)), length(dFdy(p))). Octave i's weight is
//     w_i = octaveWeight(f_i, footprint) = 1 - smoothstep(0.25, 0.5, f_i * footprint)
//   f_i * footprint is the pixel size in lattice cells of octave i (the noise has about one
//   feature per lattice cell). Below 0.25 (4 or more pixels per cell) the octave is kept
//   whole; at 0.5 and above (2 pixels per cell or fewer: the Nyquist limit for features one
//   cell wide) it would only alias, so its weight is 0 (it is still evaluated: see No branches); between
//   it fades out smoothly, so octaves disappear without popping as the camera moves away.
//   footprint = 0.0 turns band-limiting off: every weight is exactly 1. The weight is a
//   constant for the purpose of the gradient (footprint is a per-pixel input, not a
//   function of p). Removed octaves of turbulence also remove their mean (|n| > 0 on
//   average), so distant turbulence gets slightly lower. The sine carrier of marble is not
//   band-limited (only its fBm is).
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
// Mirror: src/math/noise.ts (octaveSums, octaveSumsGrad, fbm, fbmGrad, marble*) -- change
// both together.

#ifndef NOISE_FRACTAL_GLSL
#define NOISE_FRACTAL_GLSL

#include "noise/perlin.glsl"
#include "noise/tiled.glsl"

#define NOISE_MAX_OCTAVES 8

// Weight of an octave of frequency `frequency` for a pixel footprint `footprint` (both in
// the space of p): 1 when the octave is coarse, 0 when it is finer than about 2 pixels.
float octaveWeight(float frequency, float footprint)
{
  return 1.0 - smoothstep(0.25, 0.5, frequency * footprint);
}

// The lattice the noise is read on (noise/field.glsl derives it from the seed): each octave's
// cell coordinate f_i * p is moved by `phase`, a fraction of a cell (one float32 rounding of a
// coordinate that stays below |f_i p| + 1), and its integer cell by `shift` inside the hash
// (exact, see noise/perlin.glsl). Both zero: glsl-noise's lattice, bit for bit.
struct NoiseLattice {
  vec3 shift;  // integers
  vec3 phase;  // in [0, 1)
};

const NoiseLattice GLSL_NOISE_LATTICE = NoiseLattice(vec3(0.0), vec3(0.0));

struct OctaveSums {
  vec4 fbm;        // (value, d/dx, d/dy, d/dz)
  vec4 turbulence;
};

// vec2(fbm, turbulence), values only.
vec2 octaveSums(vec3 p, float frequency, float amplitude, float persistence, float lacunarity, int octaves,
                float footprint, NoiseLattice lattice)
{
  vec2 sum = vec2(0.0);
  float f = frequency;
  float a = amplitude;
  for (int i = 0; i < octaves; ++i) {
    float w = octaveWeight(f, footprint);
    float n = cnoise(f * p + lattice.phase, lattice.shift);
    sum += (a * w) * vec2(n, abs(n));
    f *= lacunarity;
    a *= persistence;
  }
  return sum;
}

// Octave i's share of fBm and turbulence, from its noise n = (value, gradient in lattice units).
void addOctave(inout OctaveSums r, vec4 n, float f, float aw)
{
  vec4 term = aw * vec4(n.x, f * n.yzw);
  r.fbm += term;
  r.turbulence += sign(n.x) * term;
}

// fBm and turbulence with their gradients.
OctaveSums octaveSumsGrad(vec3 p, float frequency, float amplitude, float persistence, float lacunarity, int octaves,
                          float footprint, NoiseLattice lattice)
{
  OctaveSums r = OctaveSums(vec4(0.0), vec4(0.0));
  float f = frequency;
  float a = amplitude;
  for (int i = 0; i < octaves; ++i) {
    addOctave(r, cnoiseGrad(f * p + lattice.phase, lattice.shift), f, a * octaveWeight(f, footprint));
    f *= lacunarity;
    a *= persistence;
  }
  return r;
}

// The tiled loop's sums, of texels still packed (noise/tiled.glsl): a texel decodes affinely,
// n = 2 R t - R, so sum_i w_i n_i = 2 R sum_i w_i t_i - R sum_i w_i, decoded once after the loop
// (P_i^-1 of the constant (1, 1, 1) is itself). Measured on the benchmark's corrosion-fast: the
// frame's cost was in this per-octave arithmetic, not in the lookups (4 octaves without the
// texture() calls cost as much as with them).
// Weighted sums of packed texels: fbm = sum (w t.r, w f m P^-1(t.gba)), turbulence = sum (w |n|,
// sign(n) w f m P^-1(t.gba)), bias = sum (w, w f m, sign(n) w f m) for the decode.
struct PackedOctaveSums {
  vec4 fbm;
  vec4 turbulence;
  vec3 bias;
};

void addTiledTexel(inout PackedOctaveSums s, vec4 texel, float f, float weight, int octave)
{
  float n = texel.r * (2.0 * TILED_VALUE_RANGE) - TILED_VALUE_RANGE;
  float slope = weight * f * octaveMirror(octave);
  float turbulenceSlope = sign(n) * slope;
  vec3 g = unpermuteOctaveAxes(texel.gba, octave);
  s.fbm += vec4(weight * texel.r, slope * g);
  s.turbulence += vec4(weight * abs(n), turbulenceSlope * g);
  s.bias += vec3(weight, slope, turbulenceSlope);
}

OctaveSums unpackOctaveSums(PackedOctaveSums s)
{
  vec4 fbm = vec4(2.0 * TILED_VALUE_RANGE * s.fbm.x - TILED_VALUE_RANGE * s.bias.x,
                  2.0 * TILED_GRADIENT_RANGE * s.fbm.yzw - TILED_GRADIENT_RANGE * s.bias.y);
  vec4 turbulence = vec4(s.turbulence.x, 2.0 * TILED_GRADIENT_RANGE * s.turbulence.yzw - TILED_GRADIENT_RANGE * s.bias.z);
  return OctaveSums(fbm, turbulence);
}


#ifdef NOISE_TILED // only the fast noise's programs (render/procedural-defines.ts), which define NOISE_OCTAVES

// One octave of the tiled sums at frequency f, amplitude a; then f and a move to the next octave.
void addTiledOctave(inout PackedOctaveSums s, highp sampler3D volume, vec3 tileP, vec3 tileOffset, int octave,
                    inout float f, inout float a, float lacunarity, float persistence, float footprint)
{
  addTiledTexel(s, tiledTexel(volume, tileP, f, octave, tileOffset), f, a * octaveWeight(f, footprint), octave);
  f *= lacunarity;
  a *= persistence;
}

// The same sums from the tiled noise volume (noise/tiled.glsl: one texture() per octave), values
// and gradients, for NOISE_OCTAVES octaves; a caller that reads only the values gets the
// gradients' work removed as dead code. tileP = p / C (C the volume's cells per side),
// tileOffsets[i] = octave i's offset. Written out octave by octave, not as a loop: SwiftShader's
// compiler did not unroll this loop (the texture() inside), and the octave index then stayed a
// variable, so the axis swizzle ran as integer arithmetic and selects (13 % of the frame).
OctaveSums tiledOctaveSums(highp sampler3D volume, vec3 tileP, vec3 tileOffsets[NOISE_MAX_OCTAVES], float frequency,
                           float amplitude, float persistence, float lacunarity, float footprint)
{
  PackedOctaveSums s = PackedOctaveSums(vec4(0.0), vec4(0.0), vec3(0.0));
  float f = frequency;
  float a = amplitude;
  addTiledOctave(s, volume, tileP, tileOffsets[0], 0, f, a, lacunarity, persistence, footprint);
#if NOISE_OCTAVES > 1
  addTiledOctave(s, volume, tileP, tileOffsets[1], 1, f, a, lacunarity, persistence, footprint);
#endif
#if NOISE_OCTAVES > 2
  addTiledOctave(s, volume, tileP, tileOffsets[2], 2, f, a, lacunarity, persistence, footprint);
#endif
#if NOISE_OCTAVES > 3
  addTiledOctave(s, volume, tileP, tileOffsets[3], 3, f, a, lacunarity, persistence, footprint);
#endif
#if NOISE_OCTAVES > 4
  addTiledOctave(s, volume, tileP, tileOffsets[4], 4, f, a, lacunarity, persistence, footprint);
#endif
#if NOISE_OCTAVES > 5
  addTiledOctave(s, volume, tileP, tileOffsets[5], 5, f, a, lacunarity, persistence, footprint);
#endif
#if NOISE_OCTAVES > 6
  addTiledOctave(s, volume, tileP, tileOffsets[6], 6, f, a, lacunarity, persistence, footprint);
#endif
#if NOISE_OCTAVES > 7
  addTiledOctave(s, volume, tileP, tileOffsets[7], 7, f, a, lacunarity, persistence, footprint);
#endif
  return unpackOctaveSums(s);
}

#endif // NOISE_TILED

float fbm(vec3 p, float frequency, float amplitude, float persistence, float lacunarity, int octaves)
{
  return octaveSums(p, frequency, amplitude, persistence, lacunarity, octaves, 0.0, GLSL_NOISE_LATTICE).x;
}

vec4 fbmGrad(vec3 p, float frequency, float amplitude, float persistence, float lacunarity, int octaves)
{
  return octaveSumsGrad(p, frequency, amplitude, persistence, lacunarity, octaves, 0.0, GLSL_NOISE_LATTICE).fbm;
}

// Marble |sin(k * dot(axis, p) + s * fbm)| from an fBm value ...
float marbleValue(float fbmValue, vec3 p, vec3 axis, float k, float s)
{
  return abs(sin(k * dot(axis, p) + s * fbmValue));
}

// ... and with its gradient, from the fBm's (value, gradient).
vec4 marbleGradient(vec4 fbmGradient, vec3 p, vec3 axis, float k, float s)
{
  float theta = k * dot(axis, p) + s * fbmGradient.x;
  float sinTheta = sin(theta);
  return vec4(abs(sinTheta), sign(sinTheta) * cos(theta) * (k * axis + s * fbmGradient.yzw));
}

#endif // NOISE_FRACTAL_GLSL
