// noise/tiled.glsl -- the fast noise (noiseQuality = fast): one octave's value and gradient read
// from a tiled volume of periodic classic noise with one texture() instead of computed.
//
// The volume (render/noise-volume/noise-volume.ts bakes it with entry/noise-volume.frag.glsl)
//   RGBA8, (8 C)^3 texels for C = 8 or 16 lattice cells per side (64^3, 1 MiB; 128^3, 8 MiB),
//   TILED_TEXELS_PER_CELL = 8 texels per cell. Texel (i, j, k) holds pnoiseGrad(P, vec3(C)) at
//   its centre P = ((i, j, k) + 0.5) / 8 (noise/perlin.glsl: classic noise, period C), packed by
//   packTiledNoise: r = value / TILED_VALUE_RANGE, gba = gradient / TILED_GRADIENT_RANGE, each
//   mapped from [-1, 1] to [0, 1]. Sampled with REPEAT and LINEAR and no mipmaps, so a lookup
//   is the trilinear interpolation of the eight texels around it: at 8 texels per cell the
//   interpolation error is about 0.6 grey levels of the fBm view and 0.44 degrees of the bumped
//   normal (../shared/research/fast-noise.md, variant (b)).
//
// Octave i reads the volume at its own orientation, so that octaves never line up and the
//   tiling of one octave is not the tiling of the next. In texture coordinates (1 = C cells):
//     u_i = m_i * P_i(f_i * p / C) + o_i
//   P_i permutes the axes (xyz, yzx, zxy by i mod 3) and m_i = -1 mirrors them when i / 3 is odd:
//   a swizzle that costs nothing, where a rotation would cost a matrix per octave (research:
//   share 0.47 against 0.65 of the exact noise's cost on SwiftShader). o_i, the octave's offset
//   (a Roberts R3 sequence) plus the seed's lattice shift and phase, comes in as a uniform
//   computed once on the CPU (tiled-noise.ts tileOffsets), so the seed picks another window
//   of the same volume and the offset costs one add per component.
// The octave loop (noise/fractal.glsl tiledOctaveSums) sums the texels still packed and decodes
//   the sums once: a texel decodes affinely, n = 2 R t - R.
// Reference (TILED_REFERENCE, from noiseQuality = tiled-exact): the same octaves with
//   pnoiseGrad computed at the lookup point instead of read, i.e. without the trilinear interpolation and the 8-bit
//   rounding: the fast mode's own exact counterpart, against which its error is measured.
// Tiling: each octave repeats every C / f_i (the finest of the default 4 octaves every 0.25
//   normalised units at C = 8), which shows only as a texture-like repeat on large flat faces;
//   the app picks C = 16 for flat models and the UV noise space (tiled-noise.ts tileCellsFor).
//
// Signatures (octave: a compile-time constant, the octaves being written out)
//   vec4 encodeTiledNoise(vec4 n), packTiledNoise(vec4 n)
//                           (value, gradient) -> texel; unclamped (the reference), clamped (the bake)
//   vec3 permuteOctaveAxes(vec3 q, int octave), unpermuteOctaveAxes(vec3 g, int octave)
//                           P_i and its inverse (for a gradient)
//   float octaveMirror(int octave)                    m_i
//   vec4 tiledTexel(sampler3D volume, vec3 tileP, float f, int octave, vec3 tileOffset)
//                           the still-packed texel of the octave of frequency f at tileP = p / C
//
// References: S. Gustavson, "Simplex noise demystified" (2005) and "Efficient computational
//   noise in GLSL" (JGT 2012) for the noise and texture-lookup noise; K. Perlin, "Improving
//   noise", SIGGRAPH 2002; M. Roberts, "The unreasonable effectiveness of quasirandom
//   sequences" (2018) for the R3 offsets; measurements: ../shared/research/fast-noise.md.
//
// GLSL ES 3.00. The volume is passed in as a highp sampler3D (chunks declare no uniforms).
// Needs noise/perlin.glsl (pnoiseGrad, for the bake and the reference; included).
// Mirror: src/render/noise-volume/tiled-noise.ts (ranges, offsets) -- change both together.

#ifndef NOISE_TILED_GLSL
#define NOISE_TILED_GLSL

#include "noise/perlin.glsl"

#define TILED_TEXELS_PER_CELL 8.0
// Packing ranges: at every texel centre |value| reaches 1.03 (8 cells) and 1.08 (16 cells), a
// gradient component 3.16 and 3.69 (tests/unit/render/noise-volume/tiled-noise.test.ts), so an
// 8-bit step is 0.009 of value and 0.03 of gradient.
#define TILED_VALUE_RANGE 1.15
#define TILED_GRADIENT_RANGE 3.75

vec4 encodeTiledNoise(vec4 n)
{
  return n / vec4(TILED_VALUE_RANGE, vec3(TILED_GRADIENT_RANGE)) * 0.5 + 0.5;
}

vec4 packTiledNoise(vec4 n)
{
  return clamp(encodeTiledNoise(n), 0.0, 1.0);
}

vec3 permuteOctaveAxes(vec3 q, int octave)
{
  int axes = octave % 3;
  return axes == 0 ? q : (axes == 1 ? q.yzx : q.zxy);
}

vec3 unpermuteOctaveAxes(vec3 g, int octave)
{
  int axes = octave % 3;
  return axes == 0 ? g : (axes == 1 ? g.zxy : g.yzx);
}

float octaveMirror(int octave)
{
  return (octave / 3) % 2 == 1 ? -1.0 : 1.0;
}

vec4 tiledTexel(highp sampler3D volume, vec3 tileP, float f, int octave, vec3 tileOffset)
{
  vec3 u = (octaveMirror(octave) * f) * permuteOctaveAxes(tileP, octave) + tileOffset;
#ifdef TILED_REFERENCE
  float cells = float(textureSize(volume, 0).x) / TILED_TEXELS_PER_CELL;
  return encodeTiledNoise(pnoiseGrad(u * cells, vec3(cells)));
#else
  return texture(volume, u);
#endif
}

#endif // NOISE_TILED_GLSL
