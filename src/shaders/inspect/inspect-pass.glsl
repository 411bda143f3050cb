// inspect/inspect-pass.glsl -- the pixel inspector's read-back pass (src/inspect/): the same mesh
// variant with INSPECT defined records what it computes at a pixel into INSPECT_SLOTS vec4
// slots, and writes four of them (page u_inspectPage) to four RGBA32F targets; the app draws
// INSPECT_PAGES pages into a 3×3 target around the pixel and reads them back as floats.
//
//   inspectBegin()                          clears the slots (before shadeFragment()); discards the
//                                           fragment at or nearer than u_inspectPeel (the depth of
//                                           the blended layer read before: the next one is peeled)
//   inspectRecordSurface(s)                 the material before the layers, V, the world position
//   inspectRecordEmissive(factors, texels)  the glTF emissive term's factor and texel
//   inspectRecordField(p, footprint, np, field)  the noise-space position, its pixel footprint, the field
//   inspectRecordHeight(f, height, threshold)    the bump's fractal, the clamped height (value, gradient)
//   inspectRecordLayers(field, l, masks)    each layer's placement mask and weight
//   inspectRecordRelief(relief)             the relief colour's weight
//   inspectRecordShaded(s, ambient, color, alpha)  the surface after layers, bump and relief; the
//                                           ambient / environment term; the colour before exposure
//   inspectEnd()                            adds each octave (frequency, amplitude, band-limit
//                                           weight, noise value) and each light's Cook-Torrance
//                                           terms (brdf/terms.glsl), then writes the page
// Without INSPECT the recorders are empty macros of the same names (entry/mesh.frag.glsl, which
// includes this chunk only with INSPECT), so the lit variants are unchanged. Not in the first-paint
// library: src/inspect/inspect-shaders.ts registers it.
// The slot numbers are mirrored by src/inspect/layout.ts (tests/unit/inspect/layout.test.ts
// checks they agree).

#ifndef INSPECT_INSPECT_PASS_GLSL
#define INSPECT_INSPECT_PASS_GLSL

#ifdef INSPECT

#include "brdf/terms.glsl"
#include "brdf/blinn-phong.glsl"
#include "common/color.glsl"
#include "common/tonemap.glsl"
#include "lighting/point-lights.glsl"
#include "material/surface-point.glsl"

#define INSPECT_SLOT_FRAG 0        // the colour the lit pass writes (premultiplied sRGB, alpha)
#define INSPECT_SLOT_COVER 1       // (1 covered, 1 procedural, 1 exact noise (0: the tiled volume), 1 deformed mesh)
#define INSPECT_SLOT_WORLD 2       // world position, 0
#define INSPECT_SLOT_VIEW 3        // V (to the eye), 0
#define INSPECT_SLOT_NOISE_P 4     // noise-space p, footprint
#define INSPECT_SLOT_FIELD 5       // fBm, turbulence, marble, f (the bump's fractal)
#define INSPECT_SLOT_HEIGHT 6      // h, threshold, clamped (0/1), 0
#define INSPECT_SLOT_GRADIENT 7    // grad h (noise space), 0
#define INSPECT_SLOT_GEOMETRIC 8   // the interpolated vertex normal, facing the eye side
#define INSPECT_SLOT_SHADING 9     // the normal before the bump (normal map applied)
#define INSPECT_SLOT_BUMPED 10     // the normal after the bump
#define INSPECT_SLOT_BASE 11       // albedo, roughness before the layers
#define INSPECT_SLOT_BASE2 12      // metallic, ao before the layers, 0, 0
#define INSPECT_SLOT_ALBEDO 13     // albedo, roughness after layers and relief
#define INSPECT_SLOT_MATERIAL 14   // metallic, ao after, the relief colour's weight, 0
#define INSPECT_SLOT_MASKS 15      // placement masks of dirt, roughness, albedo, metallic
#define INSPECT_SLOT_MASKS2 16     // of bump, relief, 0, 0
#define INSPECT_SLOT_AMBIENT 17    // the ambient or environment term, 0
#define INSPECT_SLOT_LINEAR 18     // colour before exposure, alpha
#define INSPECT_SLOT_TONEMAPPED 19 // toneMap(colour, exposure), 0
#define INSPECT_SLOT_OCTAVES 20    // 8 slots: (frequency, amplitude, weight, value) per octave
#define INSPECT_SLOT_LIGHTS 28     // 4 slots per light: (NdotL, D, G, on), (F, NdotV), (kd, NdotH), (contribution, VdotH)
#define INSPECT_SLOT_LAYERS 44     // each layer's weight (mask included): dirt, roughness, albedo, metallic
#define INSPECT_SLOT_DEPTH 45      // gl_FragCoord.z, 1 if the material blends (alphaMode BLEND), 0, 0
#define INSPECT_SLOT_EMISSIVE 46   // emissiveFactor · emissive_strength, 0
#define INSPECT_SLOT_EMISSIVE_TEXEL 47 // the emissive texture's sample (1 without one), 0
#define INSPECT_SLOTS 48
#define INSPECT_PAGES 12           // four slots per page

vec4 inspectSlots[INSPECT_SLOTS];
SurfacePoint inspectSurface;
vec3 inspectP;
float inspectFootprint;
float inspectFrequency, inspectAmplitude, inspectPersistence, inspectLacunarity;
int inspectSeed;

void inspectBegin() {
  if (gl_FragCoord.z <= u_inspectPeel) discard;
  for (int i = 0; i < INSPECT_SLOTS; i++) inspectSlots[i] = vec4(0.0);
  fragColor = vec4(0.0);
  inspectSlots[INSPECT_SLOT_GEOMETRIC] = vec4(facingNormal(v_normal, frontFacing()), 0.0);
}

void inspectRecordSurface(SurfacePoint s) {
  inspectSlots[INSPECT_SLOT_WORLD] = vec4(s.position, 0.0);
  inspectSlots[INSPECT_SLOT_VIEW] = vec4(s.V, 0.0);
  inspectSlots[INSPECT_SLOT_SHADING] = vec4(s.N, 0.0);
  inspectSlots[INSPECT_SLOT_BASE] = vec4(s.albedo, s.roughness);
  inspectSlots[INSPECT_SLOT_BASE2] = vec4(s.metallic, s.ao, 0.0, 0.0);
  inspectSurface = s;
}

void inspectRecordEmissive(GltfFactors f, GltfTexels t) {
  inspectSlots[INSPECT_SLOT_EMISSIVE] = vec4(f.emissive, 0.0);
  inspectSlots[INSPECT_SLOT_EMISSIVE_TEXEL] = vec4(t.emissive, 0.0);
}

#ifdef PROCEDURAL
void inspectRecordField(vec3 p, float footprint, NoiseParams np, NoiseField field) {
  inspectP = p;
  inspectFootprint = footprint;
  inspectFrequency = np.frequency;
  inspectAmplitude = np.amplitude;
  inspectPersistence = np.persistence;
  inspectLacunarity = np.lacunarity;
  inspectSeed = np.seed;
  inspectSlots[INSPECT_SLOT_NOISE_P] = vec4(p, footprint);
  inspectSlots[INSPECT_SLOT_FIELD].xyz = vec3(field.fbm.x, field.turbulence.x, field.marble.x);
}

void inspectRecordHeight(vec4 f, vec4 height, float threshold) {
  inspectSlots[INSPECT_SLOT_FIELD].w = f.x;
  inspectSlots[INSPECT_SLOT_HEIGHT] = vec4(height.x, threshold, f.x < threshold ? 0.0 : 1.0, 0.0);
  inspectSlots[INSPECT_SLOT_GRADIENT] = vec4(height.yzw, 0.0);
}

// The weights applyMaterialLayers (material/layers.glsl) mixes with; 0 for a layer that is off.
void inspectRecordLayers(NoiseField field, MaterialLayers l, LayerMasks m) {
  inspectSlots[INSPECT_SLOT_MASKS] = vec4(m.dirt, m.roughness, m.albedo, m.metallic);
  inspectSlots[INSPECT_SLOT_MASKS2] = vec4(m.bump, m.relief, 0.0, 0.0);
  vec4 w = vec4(0.0);
#ifdef DIRT_LAYER
  w.x = m.dirt * layerWeight(fieldFractal(field, DIRT_FRACTAL).x, l.dirt);
#endif
#ifdef ROUGHNESS_LAYER
  w.y = m.roughness * layerWeight(fieldFractal(field, ROUGHNESS_FRACTAL).x, l.roughness);
#endif
#ifdef ALBEDO_LAYER
  w.z = m.albedo * l.albedo.amount;
#endif
#ifdef METALLIC_LAYER
  w.w = m.metallic * layerWeight(fieldFractal(field, METALLIC_FRACTAL).x, l.metallic);
#endif
  inspectSlots[INSPECT_SLOT_LAYERS] = w;
}
void inspectRecordRelief(float relief) {
  inspectSlots[INSPECT_SLOT_MATERIAL].z = relief;
}
#endif

void inspectRecordShaded(SurfacePoint s, vec3 ambient, vec3 color, float alpha) {
  inspectSurface = s;
  inspectSlots[INSPECT_SLOT_BUMPED] = vec4(s.N, 0.0);
  inspectSlots[INSPECT_SLOT_ALBEDO] = vec4(s.albedo, s.roughness);
  inspectSlots[INSPECT_SLOT_MATERIAL].xyw = vec3(s.metallic, s.ao, 0.0);
  inspectSlots[INSPECT_SLOT_AMBIENT] = vec4(ambient, 0.0);
  inspectSlots[INSPECT_SLOT_LINEAR] = vec4(color, alpha);
  inspectSlots[INSPECT_SLOT_TONEMAPPED] = vec4(toneMap(color, u_exposure), 0.0);
}

// Each octave of the noise loop, one by one: computed (noise/fractal.glsl octaveSums) or, with
// NOISE_TILED (noiseQuality fast), the octave's texel of the tiled volume decoded as the sums'
// loop decodes it (noise/fractal.glsl addTiledTexel, noise/tiled.glsl tiledTexel): n = 2 R t - R.
void inspectOctaves() {
#ifdef PROCEDURAL
  NoiseLattice lattice = noiseSeedLattice(inspectSeed);
  float f = inspectFrequency;
  float a = inspectAmplitude;
#ifdef NOISE_TILED
  vec3 tileP = inspectP * (TILED_TEXELS_PER_CELL / float(textureSize(u_noiseVolume, 0).x));
#endif
  for (int i = 0; i < NOISE_OCTAVES; ++i) {
#ifdef NOISE_TILED
    float n = tiledTexel(u_noiseVolume, tileP, f, i, u_noiseTileOffsets[i]).r * (2.0 * TILED_VALUE_RANGE) - TILED_VALUE_RANGE;
#else
    float n = cnoise(f * inspectP + lattice.phase, lattice.shift);
#endif
    inspectSlots[INSPECT_SLOT_OCTAVES + i] = vec4(f, a, octaveWeight(f, inspectFootprint), n);
    f *= inspectLacunarity;
    a *= inspectPersistence;
  }
#endif
}

// Each light's terms at the shaded surface (lighting/point-lights.glsl, brdf/terms.glsl).
void inspectLights() {
  SurfacePoint s = inspectSurface;
  for (int i = 0; i < LIGHT_COUNT; i++) {
    vec3 L;
    vec3 radiance = pointLightRadiance(u_lightPosition[i], u_lightColor[i], u_lightIntensity[i], s.position, L);
    BrdfTerms t = cookTorranceTerms(s.N, s.V, L, s.albedo, s.metallic, s.roughness);
#if SHADING == SHADING_PHONG
    vec3 contribution = blinnPhong(s.N, s.V, L, s.albedo, shininessFromRoughness(s.roughness), 1.0) * INV_PI * radiance;
#else
    vec3 contribution = (t.diffuse + t.specular) * radiance;
#endif
    float on = u_lightOn[i] ? 1.0 : 0.0;
    int base = INSPECT_SLOT_LIGHTS + 4 * i;
    inspectSlots[base] = vec4(t.NdotL, t.D, t.G, on);
    inspectSlots[base + 1] = vec4(t.F, t.NdotV);
    inspectSlots[base + 2] = vec4(t.kd, t.NdotH);
    inspectSlots[base + 3] = vec4(on * contribution, t.VdotH);
  }
}

void inspectEnd() {
  inspectSlots[INSPECT_SLOT_FRAG] = fragColor;
#ifdef PROCEDURAL
  float procedural = 1.0;
#else
  float procedural = 0.0;
#endif
#ifdef NOISE_TILED
  float exact = 0.0;
#else
  float exact = 1.0;
#endif
#ifdef HAS_DEFORM
  float deformed = 1.0;
#else
  float deformed = 0.0;
#endif
  inspectSlots[INSPECT_SLOT_COVER] = vec4(1.0, procedural, exact, deformed);
#if ALPHA_MODE == ALPHA_MODE_BLEND
  inspectSlots[INSPECT_SLOT_DEPTH] = vec4(gl_FragCoord.z, 1.0, 0.0, 0.0);
#else
  inspectSlots[INSPECT_SLOT_DEPTH] = vec4(gl_FragCoord.z, 0.0, 0.0, 0.0);
#endif
  inspectOctaves();
  inspectLights();
  int base = 4 * u_inspectPage;
  inspectTarget0 = inspectSlots[base];
  inspectTarget1 = inspectSlots[base + 1];
  inspectTarget2 = inspectSlots[base + 2];
  inspectTarget3 = inspectSlots[base + 3];
}

#endif // INSPECT

#endif
