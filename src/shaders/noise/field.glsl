// noise/field.glsl -- one octave loop that yields fBm, turbulence and marble of the same
// noise field together, each with its analytic gradient.
//
// Purpose
//   Patina's layers (dirt, worn roughness, albedo, metallic, bump, relief colour) all read one
//   noise field, so a single loop of cnoiseGrad serves them: octave i contributes
//     fBm        += a_i * w_i * n_i             grad += a_i * w_i * f_i * grad n_i
//     turbulence += a_i * w_i * |n_i|           grad += a_i * w_i * f_i * sign(n_i) * grad n_i
//   with n_i = cnoise(f_i p), f_i = frequency * lacunarity^i, a_i = amplitude * persistence^i,
//   and w_i = octaveWeight(f_i, footprint) (band-limiting; footprint 0 gives w_i = 1). Marble
//   follows from fBm: m = |sin(T)|, T = k * axis.p + s * fBm, grad m = sign(sin T) cos T
//   (k axis + s grad fBm). Equal to fbmGradBL / turbulenceGradBL / marbleGradBL of
//   noise/fractal.glsl with the same arguments (mirror: src/math/noise.ts noiseField).
//
// Signatures
//   NoiseField noiseField(vec3 p, NoiseParams np, float footprint)      value + gradient
//   NoiseField noiseFieldValue(vec3 p, NoiseParams np, float footprint) value only (.x),
//                                                                       gradients left 0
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
};

struct NoiseField {
  vec4 fbm;        // (value, d/dx, d/dy, d/dz)
  vec4 turbulence;
  vec4 marble;
};

void finishMarble(inout NoiseField r, vec3 p, NoiseParams np) {
  float T = np.marbleFrequency * dot(np.marbleAxis, p) + np.marbleDistortion * r.fbm.x;
  float s = sin(T);
  vec3 dT = np.marbleFrequency * np.marbleAxis + np.marbleDistortion * r.fbm.yzw;
  r.marble = vec4(abs(s), sign(s) * cos(T) * dT);
}

NoiseField noiseField(vec3 p, NoiseParams np, float footprint) {
  NoiseField r;
  r.fbm = vec4(0.0);
  r.turbulence = vec4(0.0);
  float f = np.frequency;
  float a = np.amplitude;
  for (int i = 0; i < NOISE_OCTAVES; i++) {
    float w = footprint > 0.0 ? octaveWeight(f, footprint) : 1.0;
    if (w > 0.0) {
      vec4 n = cnoiseGrad(f * p);
      vec4 term = (a * w) * vec4(n.x, f * n.yzw);
      r.fbm += term;
      r.turbulence += sign(n.x) * term;
    }
    f *= np.lacunarity;
    a *= np.persistence;
  }
  finishMarble(r, p, np);
  return r;
}

NoiseField noiseFieldValue(vec3 p, NoiseParams np, float footprint) {
  NoiseField r;
  r.fbm = vec4(0.0);
  r.turbulence = vec4(0.0);
  float f = np.frequency;
  float a = np.amplitude;
  for (int i = 0; i < NOISE_OCTAVES; i++) {
    float w = footprint > 0.0 ? octaveWeight(f, footprint) : 1.0;
    if (w > 0.0) {
      float n = cnoise(f * p);
      r.fbm.x += a * w * n;
      r.turbulence.x += a * w * abs(n);
    }
    f *= np.lacunarity;
    a *= np.persistence;
  }
  float T = np.marbleFrequency * dot(np.marbleAxis, p) + np.marbleDistortion * r.fbm.x;
  r.marble = vec4(abs(sin(T)), 0.0, 0.0, 0.0);
  return r;
}

vec4 fieldFractal(NoiseField f, int kind) {
  return kind == FRACTAL_TURBULENCE ? f.turbulence : (kind == FRACTAL_FBM ? f.fbm : f.marble);
}

#endif
