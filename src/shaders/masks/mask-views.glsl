// masks/mask-views.glsl -- the placement masks' teaching views (schema "Pipeline stage"), shown
// as grey levels, 0 black … 1 white, with no tone mapping (the framebuffer holds the value × 255):
//   DEBUG_VIEW_CURVATURE   0.5 + 0.5 · clamp(c / 2k, −1, 1), c = R·H, k = the rounded-edge
//                          curvature: 0.5 flat, white where a rounded edge is fully an edge,
//                          black where a crease is fully a cavity
//   DEBUG_VIEW_MASK_EDGE, _CAVITY, _UP, _HEIGHT   the mask after break-up (what layers pick from)
//   DEBUG_VIEW_MASK_DIRT, _ROUGHNESS, _ALBEDO, _METALLIC, _BUMP, _RELIEF
//                          the final mask of one layer (1 where it applies everywhere)
// PLACEMENT_VIEW is defined when DEBUG_VIEW is one of these (render/procedural-defines.ts then sets
// PLACEMENT_MASKS, so the model's mask data is computed).
// Reference: masks/placement.glsl.

#ifndef MASKS_MASK_VIEWS_GLSL
#define MASKS_MASK_VIEWS_GLSL

#include "masks/placement.glsl"
#include "material/layers.glsl"

#if DEBUG_VIEW == DEBUG_VIEW_CURVATURE || DEBUG_VIEW == DEBUG_VIEW_MASK_EDGE || DEBUG_VIEW == DEBUG_VIEW_MASK_CAVITY || DEBUG_VIEW == DEBUG_VIEW_MASK_UP || DEBUG_VIEW == DEBUG_VIEW_MASK_HEIGHT || DEBUG_VIEW == DEBUG_VIEW_MASK_DIRT || DEBUG_VIEW == DEBUG_VIEW_MASK_ROUGHNESS || DEBUG_VIEW == DEBUG_VIEW_MASK_ALBEDO || DEBUG_VIEW == DEBUG_VIEW_MASK_METALLIC || DEBUG_VIEW == DEBUG_VIEW_MASK_BUMP || DEBUG_VIEW == DEBUG_VIEW_MASK_RELIEF
#define PLACEMENT_VIEW
#endif

float maskViewValue(PlacementMasks placed, LayerMasks masks, float curvature, float k) {
#if DEBUG_VIEW == DEBUG_VIEW_CURVATURE
  return 0.5 + 0.5 * clamp(curvature / (2.0 * k), -1.0, 1.0);
#elif DEBUG_VIEW == DEBUG_VIEW_MASK_EDGE
  return placed.edge;
#elif DEBUG_VIEW == DEBUG_VIEW_MASK_CAVITY
  return placed.cavity;
#elif DEBUG_VIEW == DEBUG_VIEW_MASK_UP
  return placed.up;
#elif DEBUG_VIEW == DEBUG_VIEW_MASK_HEIGHT
  return placed.height;
#elif DEBUG_VIEW == DEBUG_VIEW_MASK_DIRT
  return masks.dirt;
#elif DEBUG_VIEW == DEBUG_VIEW_MASK_ROUGHNESS
  return masks.roughness;
#elif DEBUG_VIEW == DEBUG_VIEW_MASK_ALBEDO
  return masks.albedo;
#elif DEBUG_VIEW == DEBUG_VIEW_MASK_METALLIC
  return masks.metallic;
#elif DEBUG_VIEW == DEBUG_VIEW_MASK_BUMP
  return masks.bump;
#elif DEBUG_VIEW == DEBUG_VIEW_MASK_RELIEF
  return masks.relief;
#else
  return 0.0;
#endif
}

#endif
