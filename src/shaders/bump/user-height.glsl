// bump/user-height.glsl -- the live height function: the user's `float height(vec3 p)` (the
// virtual chunk user/height.glsl) in place of the bump's fractal f, with the scope it may use.
//
// Scope the user's function sees (set from the Noise parameters before every call):
//   float frequency, amplitude, persistence, lacunarity, marbleFrequency, marbleDistortion
//   int seed;  const int octaves (NOISE_OCTAVES, so a loop over it unrolls)
//   float cnoise(vec3 q)      Perlin noise on the seed's lattice (seed 0: glsl-noise's cnoise)
//   float bandWeight(float f) the band-limit weight of an octave of frequency f at this pixel
//                             (1 without bandLimit)
//   float fbm(vec3 q), turbulence(vec3 q), marble(vec3 q)
//                             the built-in fractals with the current Noise parameters
//   vec3 marbleAxis()         the marble's axis (material/field-sample.glsl)
// Out:
//   userHeightValue(q, np, footprint)  h(q) alone (the thesis bump's neighbours, the relief)
//   userHeightField(p, np, footprint)  (h, grad h): grad by central differences, 6 taps
//                                      (h(p + e x) - h(p - e x)) / 2e per axis, only with
//                                      NOISE_GRADIENT (the analytic bump); else (h, 0, 0, 0)
// Reference: central differences, e.g. Ebert et al., "Texturing and Modeling", ch. 2
//   ("the gradient of a scalar function ... by finite differences"); the fractals as noise/field.glsl.

#ifndef BUMP_USER_HEIGHT_GLSL
#define BUMP_USER_HEIGHT_GLSL

#include "material/field-sample.glsl"

// Step of the central differences in noise space: well below the finest default octave's cell
// (1 / 32) and far above float32's resolution at |p| ~ 1-10.
#define USER_HEIGHT_STEP 1e-3

float frequency;
float amplitude;
float persistence;
float lacunarity;
float marbleFrequency;
float marbleDistortion;
int seed;
const int octaves = NOISE_OCTAVES;
NoiseLattice heightScopeLattice;
float heightScopeFootprint;

float cnoise(vec3 q) {
  return cnoise(q + heightScopeLattice.phase, heightScopeLattice.shift);
}

float bandWeight(float f) {
  return octaveWeight(f, heightScopeFootprint);
}

float fbm(vec3 q) {
  return octaveSums(q, frequency, amplitude, persistence, lacunarity, NOISE_OCTAVES, heightScopeFootprint, heightScopeLattice).x;
}

float turbulence(vec3 q) {
  return octaveSums(q, frequency, amplitude, persistence, lacunarity, NOISE_OCTAVES, heightScopeFootprint, heightScopeLattice).y;
}

float marble(vec3 q) {
  return marbleValue(fbm(q), q, marbleAxis(), marbleFrequency, marbleDistortion);
}

#include "user/height.glsl"

void enterHeightScope(NoiseParams np, float footprint) {
  frequency = np.frequency;
  amplitude = np.amplitude;
  persistence = np.persistence;
  lacunarity = np.lacunarity;
  marbleFrequency = np.marbleFrequency;
  marbleDistortion = np.marbleDistortion;
  seed = np.seed;
  heightScopeLattice = noiseSeedLattice(np.seed);
  heightScopeFootprint = footprint;
}

float userHeightValue(vec3 q, NoiseParams np, float footprint) {
  enterHeightScope(np, footprint);
  return height(q);
}

vec4 userHeightField(vec3 p, NoiseParams np, float footprint) {
  float h = userHeightValue(p, np, footprint);
#ifdef NOISE_GRADIENT
  const vec2 e = vec2(USER_HEIGHT_STEP, 0.0);
  vec3 g = vec3(height(p + e.xyy) - height(p - e.xyy),
                height(p + e.yxy) - height(p - e.yxy),
                height(p + e.yyx) - height(p - e.yyx)) / (2.0 * USER_HEIGHT_STEP);
  return vec4(h, g);
#else
  return vec4(h, 0.0, 0.0, 0.0);
#endif
}

#endif
