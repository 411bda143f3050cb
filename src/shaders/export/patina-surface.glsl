// export/patina-surface.glsl -- the exported shader's entry: Patina's noise field, layers and
// bump as functions another renderer's fragment shader calls (src/export/shader-export.ts turns
// this file, its includes and the look's values into one plain GLSL chunk).
//
//   void patinaSurface(vec3 p, inout vec3 albedo, inout float roughness, inout float metallic,
//                      inout vec3 normal)
//   void patinaSurface(vec3 p, float time, ...same...)      with the noise flow at `time` (s)
//   float patinaHeight(vec3 p) / patinaHeight(vec3 p, float time)
//                                        the bump height h = min(threshold, f(p)) (BUMP_FRACTAL,
//                                        BUMP_THRESHOLD, BUMP_INVERT), whether the bump is on or not;
//                                        with USER_HEIGHT, f is the live height function
//                                        (bump/user-height.glsl with the user's user/height.glsl)
//   With NOISE_SPACE_UV the surface functions take `vec3 position` after p (the surface point in
//   the frame of `normal`): the uv gradient is not in surface units, so the bump goes through the
//   screen derivatives of p and of the position (bump/perturb.glsl, as the app does).
//
// In: p = the point before Patina's scale, offset and flow, as mesh.frag.glsl's
//   noiseSpacePosition gives it: the normalised model position (object space: (position − centre)
//   / radius of the model's bounding sphere), the file's own position (world), or vec3(uv, 0).
//   normal: unit, in the frame of p (object / world space: the normalised frame's axes).
//   albedo linear RGB, roughness perceptual, metallic 0..1: the host material's, changed in place.
// The look's values are the PATINA_* constants the exporter declares before this chunk (one per
// schema uniform the code reads: u_dirtAmount → PATINA_DIRT_AMOUNT). What mesh.frag.glsl reads
// from the mesh is not here: the placement masks are everywhere(), the noise is the exact one
// (no tiled volume), the bump is the analytic one (the thesis' neighbours need the world
// position's screen derivatives), and the nature studies are not exported.
// Reference: the steps of entry/mesh.frag.glsl main() (thesis chapter 3); the formulas are cited
//   in the chunks included below.

#include "material/field-sample.glsl"
#include "material/layers.glsl"
#include "bump/procedural-bump.glsl"

NoiseParams patinaNoiseParams() {
  return NoiseParams(PATINA_FREQUENCY, PATINA_AMPLITUDE, PATINA_PERSISTENCE, PATINA_LACUNARITY, marbleAxis(), PATINA_MARBLE_FREQUENCY,
                     PATINA_MARBLE_DISTORTION, PATINA_NOISE_SEED);
}

// Patina's noise point: scale, offset and the flow at `time`.
vec3 patinaNoisePoint(vec3 p, float time) {
  return p * PATINA_NOISE_SCALE + PATINA_NOISE_OFFSET + time * PATINA_NOISE_FLOW;
}

// The field at the noise point q: with the gradients when the analytic bump needs them.
NoiseField patinaField(vec3 q, NoiseParams np, float footprint) {
#ifdef NOISE_GRADIENT
  return noiseField(q, np, footprint);
#else
  return noiseFieldValue(q, np, footprint);
#endif
}

// The layers that are on, with their values; the others stay zero (their consts are not exported).
MaterialLayers patinaLayers() {
  MaterialLayers l = MaterialLayers(vec3(0.0), LayerCurve(0.0, 0.0, 0.0), 0.0, LayerCurve(0.0, 0.0, 0.0), LayerCurve(0.0, 0.0, 0.0),
                                    0.0, LayerCurve(0.0, 0.0, 0.0));
#ifdef DIRT_LAYER
  l.dirt = LayerCurve(PATINA_DIRT_AMOUNT, PATINA_DIRT_CONTRAST, PATINA_DIRT_BIAS);
  l.dirtColor = PATINA_DIRT_COLOR; // thesis Figures 13-14
#endif
#ifdef ROUGHNESS_LAYER
  l.roughness = LayerCurve(PATINA_ROUGHNESS_AMOUNT, PATINA_ROUGHNESS_CONTRAST, PATINA_ROUGHNESS_BIAS);
  l.roughnessTarget = PATINA_ROUGHNESS_TARGET; // Figure 15a
#endif
#ifdef ALBEDO_LAYER
  l.albedo = LayerCurve(PATINA_ALBEDO_AMOUNT, PATINA_ALBEDO_CONTRAST, PATINA_ALBEDO_BIAS); // Figure 15b
#endif
#ifdef METALLIC_LAYER
  l.metallic = LayerCurve(PATINA_METALLIC_AMOUNT, PATINA_METALLIC_CONTRAST, PATINA_METALLIC_BIAS);
  l.metallicTarget = PATINA_METALLIC_TARGET;
#endif
  return l;
}

float patinaHeight(vec3 p, float time) {
  vec3 q = patinaNoisePoint(p, time);
#ifdef USER_HEIGHT
  return bumpHeight(vec4(userHeightValue(q, patinaNoiseParams(), noiseFootprint(q)), 0.0, 0.0, 0.0), bumpThreshold(PATINA_BUMP_THRESHOLD)).x;
#else
  NoiseField field = noiseFieldValue(q, patinaNoiseParams(), noiseFootprint(q));
  return bumpHeight(fieldFractal(field, BUMP_FRACTAL), bumpThreshold(PATINA_BUMP_THRESHOLD)).x;
#endif
}

float patinaHeight(vec3 p) {
  return patinaHeight(p, 0.0);
}

#if NOISE_SPACE == NOISE_SPACE_UV
#define PATINA_POSITION_PARAMETER vec3 position,
#define PATINA_POSITION_ARGUMENT position,
#else
#define PATINA_POSITION_PARAMETER
#define PATINA_POSITION_ARGUMENT
#endif

// mesh.frag.glsl main()'s procedural steps on the host's material: the layers, the bump of
// h = min(threshold, f), the relief colour in the bumped valleys.
void patinaSurface(vec3 p, float time, PATINA_POSITION_PARAMETER inout vec3 albedo, inout float roughness, inout float metallic,
                   inout vec3 normal) {
  vec3 q = patinaNoisePoint(p, time);
  NoiseParams np = patinaNoiseParams();
  NoiseField field = patinaField(q, np, noiseFootprint(q));
  SurfacePoint s = SurfacePoint(vec3(0.0), normal, vec3(0.0), albedo, metallic, roughness, 1.0);
  LayerMasks masks = everywhere(); // the placement masks need the mesh analysis: none here
  applyMaterialLayers(s, field, patinaLayers(), masks);
  float threshold = bumpThreshold(PATINA_BUMP_THRESHOLD);
#ifdef USER_HEIGHT
  vec4 heightSource = userHeightField(q, np, noiseFootprint(q)); // the live height function, as mesh.frag.glsl
#else
  vec4 heightSource = fieldFractal(field, BUMP_FRACTAL);
#endif
  vec4 height = bumpHeight(heightSource, threshold);
#if defined(BUMP_LAYER) && NOISE_SPACE == NOISE_SPACE_UV
  s.N = normalize(mix(s.N, bumpNormalSurfaceGradient(s.N, position, dot(height.yzw, dFdx(q)), dot(height.yzw, dFdy(q)), PATINA_BUMP_STRENGTH), masks.bump));
#elif defined(BUMP_LAYER)
  s.N = normalize(mix(s.N, bumpNormalAnalytic(s.N, height.yzw, PATINA_BUMP_STRENGTH), masks.bump));
#endif
#ifdef RELIEF_LAYER
  applyRelief(s, heightSource.x, threshold, ReliefLayer(PATINA_RELIEF_COLOR, PATINA_RELIEF_AMOUNT, PATINA_RELIEF_SHARPNESS,
                                                        PATINA_RELIEF_ROUGHNESS, PATINA_RELIEF_METALLIC), masks.relief);
#endif
  albedo = s.albedo;
  roughness = s.roughness;
  metallic = s.metallic;
  normal = s.N;
}

void patinaSurface(vec3 p, PATINA_POSITION_PARAMETER inout vec3 albedo, inout float roughness, inout float metallic, inout vec3 normal) {
  patinaSurface(p, 0.0, PATINA_POSITION_ARGUMENT albedo, roughness, metallic, normal);
}
