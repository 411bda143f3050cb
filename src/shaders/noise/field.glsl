// noise/field.glsl -- the app's noise field: fBm, turbulence and marble of one octave loop
// together, each with its analytic gradient, on the lattice picked by the seed.
//
// Purpose
//   Patina's layers (dirt, worn roughness, albedo, metallic, bump, relief colour) all read one
//   noise field, so a single loop of cnoiseGrad serves them: octave i contributes
//     fBm        += a_i * w_i * n_i             grad += a_i * w_i * f_i * grad n_i
//     turbulence += a_i * w_i * |n_i|           grad += a_i * w_i * f_i * sign(n_i) * grad n_i
//   with n_i = cnoise(f_i p + phase, k), f_i = frequency * lacunarity^i, a_i = amplitude *
//   persistence^i, w_i = octaveWeight(f_i, footprint) (band-limiting; footprint 0 gives
//   w_i = 1) and (k, phase) = noiseSeedLattice(seed). Marble follows from fBm: m = |sin(T)|,
//   T = marbleFrequency * axis.p + marbleDistortion * fBm. The loops are octaveSums /
//   octaveSumsGrad of noise/fractal.glsl (mirror: src/math/noise.ts, fbmGradBL & co. with
//   FractalOptions.seed).
//
// Seed: noiseSeedLattice(seed) moves the lattice of every octave, never p. With s = max(seed, 0)
//   and q = s / 289 (integer division):
//     shift = (97 s, 151 s + 89 q, 233 s + 131 q) mod 289        whole cells, inside the hash
//     phase = (1024 + (1597 s, 2207 s, 3571 s) mod 2048) / 4096  in [1/4, 3/4); 0 for seed 0
//   The shift decorrelates: the noise has period 289, so adding whole cells to the integer cell
//   before mod289 is cnoise(P + shift) exactly (integers are exact in float32) while fract(P)
//   keeps every bit. 97, 151, 233 are prime to 289 = 17^2, so neighbouring seeds land far apart;
//   the shift is injective for seeds below 289^2. The phase moves the lattice points themselves:
//   there every octave's noise is 0 (with lacunarity 2 the coarse lattice points are lattice
//   points of all octaves), so without it turbulence would keep the same pinpoints of 0 for
//   every seed. It costs one float32 rounding of f_i p + phase, a number below |f_i p| + 1: at
//   most one bit of the cell fraction.
//   Why not the old offset of p, p + seed * (17.31, -29.17, 41.73): at seed 999 it grew |p| to
//   ~4e4, where float32 keeps 2^-8 of a unit, i.e. 4 steps per cell at frequency 64 and less
//   than one in the finest octaves: fine octaves and the analytic gradient broke up. A
//   per-octave wrap of f_i p + offset would need the wrap itself done exactly, which the
//   lattice shift gets for free. Seed 0 is glsl-noise's cnoise, bit for bit.
//
// Signatures
//   NoiseLattice noiseSeedLattice(int seed)
//   NoiseField noiseField(vec3 p, NoiseParams np, float footprint)      value + gradient
//   NoiseField noiseFieldValue(vec3 p, NoiseParams np, float footprint) value only (.x),
//                                                                       gradients left 0
//   NoiseField tiledNoiseField(sampler3D volume, vec3 tileOffsets[8], vec3 p, NoiseParams np,
//                              float footprint)
//   NoiseField tiledNoiseFieldValue(... same ...)
//                                               the same from the tiled volume (fast noise)
//   vec4 fieldFractal(NoiseField f, int kind)   kind 0 turbulence, 1 fBm, 2 marble
//
// Reference: K. Perlin, "An image synthesizer", SIGGRAPH 1985 (turbulence, marble);
//   F. K. Musgrave in Ebert et al., "Texturing and Modeling" (fBm); thesis chapter 1.

#ifndef NOISE_FIELD_GLSL
#define NOISE_FIELD_GLSL

#include "noise/fractal.glsl"

// NOISE_OCTAVES (1..8) is a compile-time constant so the octave loop unrolls.
#ifndef NOISE_OCTAVES
#define NOISE_OCTAVES 4
#endif

struct NoiseParams {
  float frequency;
  float amplitude;
  float persistence;
  float lacunarity;
  vec3 marbleAxis;
  float marbleFrequency;
  float marbleDistortion;
  int seed;
};

struct NoiseField {
  vec4 fbm;        // (value, d/dx, d/dy, d/dz)
  vec4 turbulence;
  vec4 marble;
};

// The lattice of a seed: whole cells `shift` (decorrelate) and a sub-cell `phase` (moves the
// lattice points, where every octave's noise is 0); both 0 for seed 0.
NoiseLattice noiseSeedLattice(int seed) {
  int s = max(seed, 0);
  vec3 shift = vec3((ivec3(97, 151, 233) * s + ivec3(0, 89, 131) * (s / 289)) % 289);
  vec3 phase = vec3(ivec3(1024) + (ivec3(1597, 2207, 3571) * s) % 2048) / 4096.0;
  return NoiseLattice(shift, s == 0 ? vec3(0.0) : phase);
}

NoiseField noiseField(vec3 p, NoiseParams np, float footprint) {
  OctaveSums sums = octaveSumsGrad(p, np.frequency, np.amplitude, np.persistence, np.lacunarity, NOISE_OCTAVES,
                                   footprint, noiseSeedLattice(np.seed));
  vec4 m = marbleGradient(sums.fbm, p, np.marbleAxis, np.marbleFrequency, np.marbleDistortion);
  return NoiseField(sums.fbm, sums.turbulence, m);
}

NoiseField noiseFieldValue(vec3 p, NoiseParams np, float footprint) {
  vec2 sums = octaveSums(p, np.frequency, np.amplitude, np.persistence, np.lacunarity, NOISE_OCTAVES,
                         footprint, noiseSeedLattice(np.seed));
  float m = marbleValue(sums.x, p, np.marbleAxis, np.marbleFrequency, np.marbleDistortion);
  return NoiseField(vec4(sums.x, 0.0, 0.0, 0.0), vec4(sums.y, 0.0, 0.0, 0.0), vec4(m, 0.0, 0.0, 0.0));
}

#ifdef NOISE_TILED
// The same field from the tiled noise volume (noise/tiled.glsl: noiseQuality = fast): a new
// pattern with the statistics of the exact one, one texture() per octave; tileOffsets carry the
// seed (render/noise-volume/tiled-noise.ts). The value-only form drops the gradients' work.
NoiseField tiledNoiseField(highp sampler3D volume, vec3 tileOffsets[NOISE_MAX_OCTAVES], vec3 p, NoiseParams np, float footprint) {
  vec3 tileP = p * (TILED_TEXELS_PER_CELL / float(textureSize(volume, 0).x));
  OctaveSums sums = tiledOctaveSums(volume, tileP, tileOffsets, np.frequency, np.amplitude, np.persistence, np.lacunarity,
                                    footprint);
  vec4 m = marbleGradient(sums.fbm, p, np.marbleAxis, np.marbleFrequency, np.marbleDistortion);
  return NoiseField(sums.fbm, sums.turbulence, m);
}

NoiseField tiledNoiseFieldValue(highp sampler3D volume, vec3 tileOffsets[NOISE_MAX_OCTAVES], vec3 p, NoiseParams np, float footprint) {
  NoiseField f = tiledNoiseField(volume, tileOffsets, p, np, footprint);
  return NoiseField(vec4(f.fbm.x, 0.0, 0.0, 0.0), vec4(f.turbulence.x, 0.0, 0.0, 0.0), vec4(f.marble.x, 0.0, 0.0, 0.0));
}
#endif // NOISE_TILED

vec4 fieldFractal(NoiseField f, int kind) {
  return kind == FRACTAL_TURBULENCE ? f.turbulence : (kind == FRACTAL_FBM ? f.fbm : f.marble);
}

#endif
