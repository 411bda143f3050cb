#version 300 es
// Mesh fragment stage. The steps, one chunk each: the material inputs (the glTF
// metallic-roughness material or the plain override material, material/gltf-material.glsl);
// with PROCEDURAL, the noise field (material/field-sample.glsl), its layers
// (material/layers.glsl), the bump (bump/procedural-bump.glsl), the relief colour, a nature
// study (studies/nature-study.glsl) or a pipeline-stage view (material/debug-views.glsl); then
// the four point lights through Cook-Torrance or Blinn-Phong, ambient or, with an ENVIRONMENT,
// image-based light (lighting/ibl.glsl), exposure, tone mapping
// and sRGB encoding. The in/uniform declarations live here; the small functions before main()
// only gather them into the chunks' structs.
//
// With BAKE (src/export/bake/), nothing is lit: the surface after every layer goes to four
// targets in texture space instead (bakeTargets below), front-facing whatever the UV winding.
//
// Variant defines: HAS_UV0/1, HAS_TANGENTS, HAS_COLOR_0, HAS_VERTEX_AO (v_ao), HAS_*_MAP with *_UV (0|1), ALPHA_MODE
// (ALPHA_MODE_OPAQUE, _MASK, _BLEND), DOUBLE_SIDED, MATERIAL_OVERRIDE, SHADING, TONEMAP,
// UNLIT_FLAT, ENVIRONMENT, PROCEDURAL with the schema's procedural defines (src/params/procedural.ts,
// studies.ts), NOISE_GRADIENT and USER_HEIGHT (the live height function's source hash). Enum defines are compared with their named constants
// (render/enum-defines.ts), never with digits.

precision highp float;

#include "common/color.glsl"
#include "common/tonemap.glsl"
#include "material/textures.glsl"
#include "material/normal.glsl"
#include "material/gltf-material.glsl"
#include "lighting/point-lights.glsl"
#include "brdf/terms.glsl" // the inspector's and the light views' terms (included here: outside any variant's #if)
#if ENVIRONMENT != ENVIRONMENT_NONE
#include "lighting/ibl.glsl"
#endif
#ifdef PROCEDURAL
#include "material/field-sample.glsl"
#include "material/layers.glsl"
#include "bump/procedural-bump.glsl"
#include "studies/nature-study.glsl"
#include "material/debug-views.glsl"
#include "masks/placement.glsl"
#include "masks/mask-views.glsl"
#if !defined(BAKE) && (DEBUG_VIEW == DEBUG_VIEW_BRDF_D || DEBUG_VIEW == DEBUG_VIEW_BRDF_G || DEBUG_VIEW == DEBUG_VIEW_BRDF_F || DEBUG_VIEW == DEBUG_VIEW_BRDF_KD || DEBUG_VIEW == DEBUG_VIEW_DIFFUSE || DEBUG_VIEW == DEBUG_VIEW_SPECULAR || DEBUG_VIEW == DEBUG_VIEW_LIGHT_CONTRIBUTION)
// A lighting teaching view; its chunk is lazy: src/render/light-view-shaders.ts registers it.
#define LIGHT_VIEW
#include "lighting/light-views.glsl"
#endif
#endif

in vec3 v_worldPosition;
in vec3 v_modelPosition;
in vec3 v_normal;
#ifdef HAS_UV0
in vec2 v_uv0;
#endif
#ifdef HAS_UV1
in vec2 v_uv1;
#endif
#ifdef HAS_TANGENTS
in vec4 v_tangent;
#endif
#ifdef HAS_COLOR_0
in vec4 v_color;
#endif
#ifdef HAS_VERTEX_AO
in float v_ao; // per-vertex ambient occlusion (masks/vertex-ao.glsl)
#endif

#ifdef PLACEMENT_MASKS
in vec3 v_maskVertex;   // (d_convex, d_concave, R·H), masks/placement.glsl
in vec3 v_convexEdges;  // per-corner distances to the triangle's convex feature edges
in vec3 v_concaveEdges;
#endif

uniform vec3 u_cameraPosition;

// glTF material
uniform vec4 u_baseColorFactor;
uniform float u_metallicFactor;
uniform float u_roughnessFactor;
uniform float u_normalScale;
uniform float u_occlusionStrength;
uniform vec3 u_emissive; // emissiveFactor · emissive_strength
uniform float u_alphaCutoff;
#ifdef HAS_BASECOLOR_MAP
uniform sampler2D u_baseColorMap;
uniform mat3 u_baseColorUvTransform;
#endif
#ifdef HAS_METALLIC_ROUGHNESS_MAP
uniform sampler2D u_metallicRoughnessMap;
uniform mat3 u_metallicRoughnessUvTransform;
#endif
#ifdef HAS_NORMAL_MAP
uniform sampler2D u_normalMap;
uniform mat3 u_normalUvTransform;
#endif
#ifdef HAS_OCCLUSION_MAP
uniform sampler2D u_occlusionMap;
uniform mat3 u_occlusionUvTransform;
#endif
#ifdef HAS_EMISSIVE_MAP
uniform sampler2D u_emissiveMap;
uniform mat3 u_emissiveUvTransform;
#endif

// Override material (schema: albedo, metallic, roughness, ao)
uniform vec3 u_albedo;
uniform float u_metallic;
uniform float u_roughness;
uniform float u_ao;

// Lights and rendering (schema)
uniform bool u_lightOn[LIGHT_COUNT];
uniform vec3 u_lightPosition[LIGHT_COUNT];
uniform vec3 u_lightColor[LIGHT_COUNT];
uniform float u_lightIntensity[LIGHT_COUNT];
uniform float u_ambient;
uniform float u_exposure;
#if ENVIRONMENT != ENVIRONMENT_NONE
// Image-based light (render/environment/): the prefiltered cube, its last mip, the split-sum
// LUT, the SH9 irradiance, world → environment rotation, intensity (schema).
uniform samplerCube u_environmentSpecular;
uniform float u_environmentMaxLod;
uniform sampler2D u_brdfLut;
uniform vec3 u_environmentSh[9];
uniform mat3 u_environmentRotation;
uniform float u_environmentIntensity;
#endif

#ifdef PROCEDURAL
// The noise field (schema group Noise) and its layers; see src/params/procedural.ts.
uniform float u_time;
// The model's bounding sphere in its own units: normalised model space → the file's units.
uniform vec3 u_modelOrigin;
uniform float u_modelRadius;
uniform float u_noiseScale;
uniform vec3 u_noiseOffset;
uniform int u_noiseSeed;
uniform vec3 u_noiseFlow;
uniform float u_frequency;
uniform float u_amplitude;
uniform float u_persistence;
uniform float u_lacunarity;
uniform float u_marbleFrequency;
uniform float u_marbleDistortion;
// The fast noise's tiled volume and each octave's offset in it (render/noise-volume/; unused,
// and the volume unbound, when the noise is computed).
uniform highp sampler3D u_noiseVolume;
uniform vec3 u_noiseTileOffsets[NOISE_MAX_OCTAVES];
uniform vec3 u_dirtColor;
uniform float u_dirtAmount, u_dirtContrast, u_dirtBias;
uniform float u_roughnessTarget;
uniform float u_roughnessAmount, u_roughnessContrast, u_roughnessBias;
uniform float u_albedoAmount, u_albedoContrast, u_albedoBias;
uniform float u_metallicTarget;
uniform float u_metallicAmount, u_metallicContrast, u_metallicBias;
uniform float u_bumpThreshold;
uniform float u_bumpStrength;
uniform vec3 u_reliefColor;
uniform float u_reliefAmount, u_reliefSharpness, u_reliefRoughness, u_reliefMetallic;
// Nature studies (schema group "Nature study").
uniform vec3 u_skyColor, u_cloudColor;
uniform float u_cloudCover, u_cloudSoftness;
uniform vec3 u_sunColorA, u_sunColorB;
uniform float u_sunIntensity, u_limbDarkening;
uniform vec3 u_marbleColorA, u_marbleColorB;
uniform float u_marbleSharpness;
uniform vec3 u_waterColor;
uniform int u_debugLight; // 1-based: the light the BRDF views show (schema debugLight)
// Placement masks (schema group Placement) and the model's lowest and highest y.
uniform float u_maskEdgeWidth, u_maskCurvature, u_maskBreakup, u_maskLevel, u_maskContrast, u_maskHeightRange;
uniform vec3 u_maskUp;
uniform vec2 u_modelHeightRange;
#endif

#ifdef BAKE
layout(location = 0) out vec4 bakeBaseColor;  // sRGB albedo, base alpha
layout(location = 1) out vec4 bakeOrm;        // occlusion, roughness, metallic (glTF's R, G, B)
layout(location = 2) out vec4 bakeEmissive;   // linear emission (a float target)
layout(location = 3) out vec4 bakeNormal;     // world-space shading normal; w = 1: texel covered
vec4 fragColor; // the lit paths below still assign it; nothing reads it
#elif defined(INSPECT)
// The pixel inspector's read-back pass (inspect/inspect-pass.glsl): four float targets per page.
layout(location = 0) out vec4 inspectTarget0;
layout(location = 1) out vec4 inspectTarget1;
layout(location = 2) out vec4 inspectTarget2;
layout(location = 3) out vec4 inspectTarget3;
uniform int u_inspectPage;
uniform float u_inspectPeel; // fragments at or nearer than this depth are peeled away (blended layers)
vec4 fragColor; // what the lit pass would write, read back as one of the slots
#else
out vec4 fragColor;
#endif

// The bake draws in texture space, where a mirrored UV chart is a back face on screen.
bool frontFacing() {
#ifdef BAKE
  return true;
#else
  return gl_FrontFacing;
#endif
}

#ifdef BAKE
void bakeTargets(SurfacePoint s, vec3 emission, float alpha) {
  bakeBaseColor = vec4(linearToSrgb(s.albedo), alpha);
  bakeOrm = vec4(s.ao, s.roughness, s.metallic, 1.0);
  bakeEmissive = vec4(emission, 1.0);
  bakeNormal = vec4(s.N, 1.0);
}
#endif
#ifdef INSPECT
// A lazy chunk: src/inspect/inspect-shaders.ts registers it.
#include "inspect/inspect-pass.glsl"
#else
// The inspector's records cost nothing outside its pass.
#define inspectRecordSurface(s)
#define inspectRecordEmissive(factors, texels)
#define inspectRecordField(p, footprint, np, field)
#define inspectRecordHeight(f, height, threshold)
#define inspectRecordLayers(field, l, m)
#define inspectRecordRelief(relief)
#define inspectRecordShaded(s, ambient, color, alpha)
#endif

// ---- The varyings and uniforms, gathered for the chunks ----------------------------------

vec2 texCoord0() {
#ifdef HAS_UV0
  return v_uv0;
#else
  return vec2(0.0);
#endif
}

vec2 texCoord1() {
#ifdef HAS_UV1
  return v_uv1;
#else
  return vec2(0.0);
#endif
}

vec4 vertexColor() {
#ifdef HAS_COLOR_0
  return v_color;
#else
  return vec4(1.0);
#endif
}

float vertexAoVarying() {
#ifdef HAS_VERTEX_AO
  return v_ao;
#else
  return 1.0;
#endif
}

GltfFactors gltfFactors() {
  return GltfFactors(u_baseColorFactor, u_metallicFactor, u_roughnessFactor, u_normalScale, u_occlusionStrength, u_emissive);
}

GltfTexels gltfTexels(vec2 uv0, vec2 uv1) {
  GltfTexels t = whiteTexels();
#ifdef HAS_BASECOLOR_MAP
  // SRGB8_ALPHA8 texture: the sampler returns linear values, filtered in linear space.
  t.baseColor = sampleSlot(u_baseColorMap, u_baseColorUvTransform, BASECOLOR_UV, uv0, uv1);
#endif
#ifdef HAS_METALLIC_ROUGHNESS_MAP
  t.metallicRoughness = sampleSlot(u_metallicRoughnessMap, u_metallicRoughnessUvTransform, METALLIC_ROUGHNESS_UV, uv0, uv1);
#endif
#ifdef HAS_OCCLUSION_MAP
  t.occlusion = sampleSlot(u_occlusionMap, u_occlusionUvTransform, OCCLUSION_UV, uv0, uv1).r;
#endif
#ifdef HAS_EMISSIVE_MAP
  t.emissive = sampleSlot(u_emissiveMap, u_emissiveUvTransform, EMISSIVE_UV, uv0, uv1).rgb; // sRGB texture
#endif
  return t;
}

vec3 shadingNormal(vec2 uv0, vec2 uv1) {
  vec3 N = facingNormal(v_normal, frontFacing());
#ifdef HAS_NORMAL_MAP
#ifdef HAS_TANGENTS
  vec4 tangent = v_tangent;
#else
  vec4 tangent = vec4(0.0); // unused: the frame comes from the derivatives
#endif
  vec2 normalUv = slotUv(u_normalUvTransform, NORMAL_UV, uv0, uv1);
  N = normalMapped(N, tangent, frontFacing(), v_worldPosition, normalUv, texture(u_normalMap, normalUv).rgb, u_normalScale);
#endif
  return N;
}

PlainMaterial overrideMaterial() {
  return PlainMaterial(u_albedo, u_metallic, u_roughness, u_ao);
}

#ifdef PROCEDURAL
MaterialLayers materialLayers() {
  return MaterialLayers(
    u_dirtColor, LayerCurve(u_dirtAmount, u_dirtContrast, u_dirtBias),
    u_roughnessTarget, LayerCurve(u_roughnessAmount, u_roughnessContrast, u_roughnessBias),
    LayerCurve(u_albedoAmount, u_albedoContrast, u_albedoBias),
    u_metallicTarget, LayerCurve(u_metallicAmount, u_metallicContrast, u_metallicBias));
}

ReliefLayer reliefLayer() {
  return ReliefLayer(u_reliefColor, u_reliefAmount, u_reliefSharpness, u_reliefRoughness, u_reliefMetallic);
}

PlacementParams placementParams() {
  return PlacementParams(u_maskEdgeWidth, u_maskCurvature, u_maskBreakup, u_maskLevel, u_maskContrast, u_maskUp, u_maskHeightRange);
}

#ifdef PLACEMENT_MASKS
PlacementInputs placementInputs() {
  float span = max(u_modelHeightRange.y - u_modelHeightRange.x, 1e-6);
  float heightFraction = clamp((v_modelPosition.y - u_modelHeightRange.x) / span, 0.0, 1.0);
  return PlacementInputs(v_maskVertex, v_convexEdges, v_concaveEdges, vertexAoVarying(), normalize(v_normal), heightFraction);
}
#endif

// The smooth curvature R·H of this point (0 without the mask data).
float placementCurvature() {
#ifdef PLACEMENT_MASKS
  return v_maskVertex.z;
#else
  return 0.0;
#endif
}

// The placement masks after break-up by the layers' fBm (all 0 without PLACEMENT_MASKS).
PlacementMasks placement(NoiseField field) {
#ifdef PLACEMENT_MASKS
  return placementMasks(placementInputs(), placementParams(), field.fbm.x);
#else
  return PlacementMasks(0.0, 0.0, 0.0, 0.0);
#endif
}

// Each layer's placement mask: the one its *_MASK_OF names, 1 everywhere without masks.
LayerMasks layerMasks(PlacementMasks m) {
#ifdef PLACEMENT_MASKS
  return LayerMasks(DIRT_PLACEMENT(m), ROUGHNESS_PLACEMENT(m), ALBEDO_PLACEMENT(m),
                    METALLIC_PLACEMENT(m), BUMP_PLACEMENT(m), RELIEF_PLACEMENT(m));
#else
  return everywhere();
#endif
}

NatureStudy natureStudy() {
  return NatureStudy(u_skyColor, u_cloudColor, u_cloudCover, u_cloudSoftness, u_sunColorA, u_sunColorB, u_sunIntensity,
                     u_limbDarkening, u_marbleColorA, u_marbleColorB, u_marbleSharpness, u_waterColor);
}
#endif

void shadeFragment() {
#ifdef UNLIT_FLAT
  fragColor = vec4(0.8, 0.8, 0.8, 1.0);
  return;
#endif

  // ---- Material inputs ---------------------------------------------------------------------
  vec2 uv0 = texCoord0();
  vec2 uv1 = texCoord1();
  GltfFactors factors = gltfFactors();
  GltfTexels texels = gltfTexels(uv0, uv1);
  vec4 baseColor = gltfBaseColor(factors, texels, vertexColor());
#if ALPHA_MODE == ALPHA_MODE_MASK && !defined(BAKE)
  if (baseColor.a < u_alphaCutoff) discard; // the bake keeps the alpha: the viewer cuts it
#endif
  vec3 V = normalize(u_cameraPosition - v_worldPosition);
  SurfacePoint s = materialSurface(v_worldPosition, shadingNormal(uv0, uv1), V, baseColor, factors, texels, overrideMaterial());
  inspectRecordSurface(s);
  inspectRecordEmissive(factors, texels);

#ifdef PROCEDURAL
  // ---- Procedural imperfections: one noise field, every layer (thesis chapter 3) ----------
  vec3 p = noiseSpacePosition(v_modelPosition, u_modelOrigin, u_modelRadius, uv0);
  p = p * u_noiseScale + u_noiseOffset + u_time * u_noiseFlow;
  float footprint = noiseFootprint(p);
  NoiseParams np;
  np.frequency = u_frequency;
  np.amplitude = u_amplitude;
  np.persistence = u_persistence;
  np.lacunarity = u_lacunarity;
  np.marbleAxis = marbleAxis();
  np.marbleFrequency = u_marbleFrequency;
  np.marbleDistortion = u_marbleDistortion;
  np.seed = u_noiseSeed; // a lattice shift inside the hash (noise/field.glsl), not an offset of p
  NoiseField field = sampleNoiseField(p, np, footprint, u_noiseVolume, u_noiseTileOffsets);
  inspectRecordField(p, footprint, np, field);

  PlacementMasks placed = placement(field);
  LayerMasks masks = layerMasks(placed);
  inspectRecordLayers(field, materialLayers(), masks);
  applyMaterialLayers(s, field, materialLayers(), masks);
  float threshold = bumpThreshold(u_bumpThreshold);
#ifdef USER_HEIGHT
  vec4 heightSource = userHeightField(p, np, footprint); // the live height function (bump/user-height.glsl)
#else
  vec4 heightSource = fieldFractal(field, BUMP_FRACTAL);
#endif
  vec4 height = bumpHeight(heightSource, threshold);
  inspectRecordHeight(heightSource, height, threshold);
#ifdef BUMP_LAYER
  s.N = normalize(mix(s.N, bumpedNormal(s.N, v_worldPosition, p, height, np, footprint, threshold, u_bumpStrength, u_noiseVolume, u_noiseTileOffsets), masks.bump));
#endif
  float relief = applyRelief(s, heightSource.x, threshold, reliefLayer(), masks.relief);
  inspectRecordRelief(relief);

  // ---- Nature studies (thesis chapter 1) and pipeline-stage views --------------------------
#if (STUDY == STUDY_CLOUDS || STUDY == STUDY_SUN) && defined(BAKE)
  // An emissive study bakes as light on a black, rough dielectric.
  bakeTargets(SurfacePoint(s.position, s.N, s.V, vec3(0.0), 0.0, 1.0, 1.0), studyEmissionLinear(field, natureStudy()), 1.0);
  return;
#elif STUDY == STUDY_CLOUDS || STUDY == STUDY_SUN
  fragColor = vec4(studyEmission(field, s, natureStudy(), u_exposure), 1.0);
  return;
#endif
  applyStudyMaterial(s, field, natureStudy());
#if defined(BAKE)
  // The bake keeps the final material, whatever view the page shows.
#elif defined(PLACEMENT_VIEW)
  fragColor = vec4(vec3(maskViewValue(placed, masks, placementCurvature(), u_maskCurvature)), 1.0);
  return;
#elif defined(LIGHT_VIEW)
  fragColor = vec4(lightViewColor(s, u_lightOn, u_lightPosition, u_lightColor, u_lightIntensity, u_debugLight - 1, u_exposure), 1.0);
  return;
#elif DEBUG_VIEW == DEBUG_VIEW_OCTAVES
  fragColor = vec4(octavesKeptColor(np, footprint), 1.0);
  return;
#elif DEBUG_VIEW == DEBUG_VIEW_HEIGHT_CONTOUR
  fragColor = vec4(heightContourColor(heightSource.x, threshold, height), 1.0);
  return;
#elif DEBUG_VIEW != DEBUG_VIEW_FINAL
  fragColor = vec4(debugViewColor(field, height, s, relief, vertexAoVarying()), 1.0);
  return;
#endif
#endif

#ifdef BAKE
  bakeTargets(s, gltfEmissive(factors, texels), baseColor.a);
  return;
#endif

  // ---- Lighting and output -----------------------------------------------------------------
#if ENVIRONMENT != ENVIRONMENT_NONE
  vec3 ambient = u_environmentIntensity * s.ao
               * environmentLight(s, u_environmentSpecular, u_environmentMaxLod, u_brdfLut, u_environmentSh, u_environmentRotation);
#else
  vec3 ambient = u_ambient * s.albedo * s.ao;
#endif
  vec3 color = ambient
             + shadePointLights(s, u_lightOn, u_lightPosition, u_lightColor, u_lightIntensity)
             + gltfEmissive(factors, texels);
#ifdef PROCEDURAL
  color += studyReflection(s, natureStudy());
#endif
  float alpha = gltfAlpha(baseColor.a);
  inspectRecordShaded(s, ambient, color, alpha);
  color = toneMap(color, u_exposure);
  fragColor = vec4(linearToSrgb(color) * alpha, alpha); // premultiplied for the canvas
}

void main() {
#ifdef INSPECT
  inspectBegin();
#endif
  shadeFragment();
#ifdef INSPECT
  inspectEnd();
#endif
}
