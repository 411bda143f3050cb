// lighting/light-views.glsl -- the lighting teaching views (schema "Pipeline stage"): one term of
// the Cook-Torrance sum over the point lights, shown instead of the lit image.
//
//   lightViewColor(s, on, position, colour, intensity, light, exposure) for DEBUG_VIEW:
//     DEBUG_VIEW_BRDF_D   D(NdotH) / D(1) of light `light` (0-based): 1 white at the highlight's
//                         centre, where the half vector meets N
//     DEBUG_VIEW_BRDF_G   G_Smith(NdotV, NdotL) of that light, 0 black … 1 white
//     DEBUG_VIEW_BRDF_F   F_Schlick(VdotH, F0) of that light, as stored (RGB 0 … 1)
//     DEBUG_VIEW_BRDF_KD  k_d = (1 - F)(1 - metallic) of that light, as stored (0 for a metal)
//     DEBUG_VIEW_DIFFUSE  Σ_lights k_d c/π NdotL · radiance, tone-mapped and sRGB-encoded like the final image
//     DEBUG_VIEW_SPECULAR Σ_lights D G F / (4 NdotV NdotL) NdotL · radiance, the same way
//     DEBUG_VIEW_LIGHT_CONTRIBUTION  that light's diffuse + specular, the same way
//   A light that is off shows black. The terms are Cook-Torrance's under any `shading`.
//   Included only when LIGHT_VIEW is defined (entry/mesh.frag.glsl); not in the first-paint
//   library: src/render/light-view-shaders.ts registers it.
// Reference: brdf/terms.glsl; the debug channels of KhronosGroup/glTF-Sample-Viewer.

#ifndef LIGHTING_LIGHT_VIEWS_GLSL
#define LIGHTING_LIGHT_VIEWS_GLSL

#include "brdf/terms.glsl"
#include "common/color.glsl"
#include "common/tonemap.glsl"
#include "lighting/point-lights.glsl"

vec3 lightViewColor(SurfacePoint s, bool lightOn[LIGHT_COUNT], vec3 lightPosition[LIGHT_COUNT],
                    vec3 lightColor[LIGHT_COUNT], float lightIntensity[LIGHT_COUNT], int light, float exposure) {
  vec3 diffuse = vec3(0.0);
  vec3 specular = vec3(0.0);
  vec3 term = vec3(0.0);
  for (int i = 0; i < LIGHT_COUNT; i++) {
    if (!lightOn[i]) continue;
    vec3 L;
    vec3 radiance = pointLightRadiance(lightPosition[i], lightColor[i], lightIntensity[i], s.position, L);
    BrdfTerms t = cookTorranceTerms(s.N, s.V, L, s.albedo, s.metallic, s.roughness);
    diffuse += t.diffuse * radiance;
    specular += t.specular * radiance;
    if (i != light) continue;
#if DEBUG_VIEW == DEBUG_VIEW_BRDF_D
    term = vec3(t.D / D_GGXPeak(s.roughness));
#elif DEBUG_VIEW == DEBUG_VIEW_BRDF_G
    term = vec3(t.G);
#elif DEBUG_VIEW == DEBUG_VIEW_BRDF_F
    term = t.F;
#elif DEBUG_VIEW == DEBUG_VIEW_BRDF_KD
    term = t.kd;
#elif DEBUG_VIEW == DEBUG_VIEW_LIGHT_CONTRIBUTION
    term = linearToSrgb(toneMap((t.diffuse + t.specular) * radiance, exposure));
#endif
  }
#if DEBUG_VIEW == DEBUG_VIEW_DIFFUSE
  return linearToSrgb(toneMap(diffuse, exposure));
#elif DEBUG_VIEW == DEBUG_VIEW_SPECULAR
  return linearToSrgb(toneMap(specular, exposure));
#else
  return term;
#endif
}

#endif
