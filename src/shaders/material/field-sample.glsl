// material/field-sample.glsl -- where and how a fragment samples the one noise field that every
// procedural layer reads (thesis chapter 3).
//
//   noiseSpacePosition(model, origin, radius, uv0)
//                                          the point before scale, offset and flow:
//                                          NOISE_SPACE_OBJECT (the normalised model frame),
//                                          NOISE_SPACE_WORLD (the file's own units: model · radius
//                                          + origin, the bounding sphere the loader normalised
//                                          away) or NOISE_SPACE_UV (uv0, 0)
//   noiseFootprint(p)                      one pixel's size in the space of p with BAND_LIMIT
//                                          (max of the two screen derivatives), else 0 (off)
//   marbleAxis()                           the unit axis MARBLE_AXIS selects
//   sampleNoiseField(p, np, footprint, volume, tileOffsets)
//                                          the field with its analytic gradients where
//                                          NOISE_GRADIENT asks for them, else values only;
//                                          computed (noiseQuality exact) or read from the
//                                          tiled noise volume (NOISE_TILED, noise/tiled.glsl)
//   sampleNoiseFieldValue(p, np, footprint, volume, tileOffsets)
//                                          values only (the thesis bump's neighbours)
// Reference: noise/field.glsl; band-limiting after Norton, Rockwood and Skolmoski, "Clamping",
//   SIGGRAPH 1982 (see noise/fractal.glsl).

#ifndef MATERIAL_FIELD_SAMPLE_GLSL
#define MATERIAL_FIELD_SAMPLE_GLSL

#include "noise/field.glsl"

vec3 noiseSpacePosition(vec3 modelPosition, vec3 modelOrigin, float modelRadius, vec2 uv0) {
#if NOISE_SPACE == NOISE_SPACE_UV
  return vec3(uv0, 0.0);
#elif NOISE_SPACE == NOISE_SPACE_WORLD
  return modelPosition * modelRadius + modelOrigin;
#else
  return modelPosition;
#endif
}

float noiseFootprint(vec3 p) {
#ifdef BAND_LIMIT
  return max(length(dFdx(p)), length(dFdy(p)));
#else
  return 0.0;
#endif
}

vec3 marbleAxis() {
#if MARBLE_AXIS == MARBLE_AXIS_Y
  return vec3(0.0, 1.0, 0.0);
#elif MARBLE_AXIS == MARBLE_AXIS_Z
  return vec3(0.0, 0.0, 1.0);
#else
  return vec3(1.0, 0.0, 0.0);
#endif
}

// The tiled volume and its per-octave offsets (render/noise-volume/), in the parameter lists of the
// functions that pass them on; unused (and the volume unbound) when the noise is computed.
#define TILED_NOISE_PARAMS highp sampler3D volume, vec3 tileOffsets[NOISE_MAX_OCTAVES]

// The field at p: exact (computed) or, with NOISE_TILED (noiseQuality fast or tiled-exact),
// from the tiled `volume`.
NoiseField sampleNoiseField(vec3 p, NoiseParams np, float footprint, TILED_NOISE_PARAMS) {
#if defined(NOISE_TILED) && defined(NOISE_GRADIENT)
  return tiledNoiseField(volume, tileOffsets, p, np, footprint);
#elif defined(NOISE_TILED)
  return tiledNoiseFieldValue(volume, tileOffsets, p, np, footprint);
#elif defined(NOISE_GRADIENT)
  return noiseField(p, np, footprint);
#else
  return noiseFieldValue(p, np, footprint);
#endif
}

// Values only, at another point (the thesis bump's neighbours).
NoiseField sampleNoiseFieldValue(vec3 p, NoiseParams np, float footprint, TILED_NOISE_PARAMS) {
#ifdef NOISE_TILED
  return tiledNoiseFieldValue(volume, tileOffsets, p, np, footprint);
#else
  return noiseFieldValue(p, np, footprint);
#endif
}

#endif
