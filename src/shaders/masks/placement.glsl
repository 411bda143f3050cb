// masks/placement.glsl -- where wear goes: four placement masks from the model's geometry, broken
// up by the layers' own noise (issue 10; the thesis' failure 2).
//
// In (per fragment, interpolated from per-vertex data computed once per model):
//   vertexMasks  (d_convex, d_concave, c): distance along the surface to the nearest convex and
//                concave feature edge (units of R, src/masks/mesh-analysis.ts) and the smooth
//                mean curvature c = R·H (positive convex)
//   convexEdges, concaveEdges: per-corner exact distances to the triangle's own feature edges
//                (FAR where an edge is not one), Bærentzen et al. 2006 "Single-pass wireframe
//                rendering": a corner carries its altitude h_i on edge i, so the interpolation is
//                the distance to edge i; this is what makes a 12-triangle box exact
//   ao           per-vertex ambient occlusion (1 open … 0 occluded, src/render/masks/)
//   normal       geometric world normal (not bumped); heightFraction 0 at the model's bottom, 1 top
// Out: PlacementMasks, each 0..1
//   edge   = max(1 − smoothstep(w, 2w, d_convex), smoothstep(k, 2k, c))
//   cavity = max(1 − smoothstep(w, 2w, d_concave), smoothstep(k/2, k, −c), 1 − ao)
//   up     = smoothstep(0.2, 0.9, N·up) · ao                     (dust: covered tops get none)
//   height = 1 − smoothstep(0, range, t),  t = heightFraction from the bottom (or 1 − it, top)
//   with w = edge width and k = the rounded-edge curvature (schema group Placement). Then
//   shapeMask(m, n) = clamp((m − 0.5 + n·breakup + level − 0.5)·contrast + 0.5, 0, 1), n the
//   fBm of the layers' field, as Substance Painter's edge wear adds grunge before its level and
//   contrast (masks-ibl.md, section A); breakup 0, level 0.5, contrast 1 is the identity.
// Reference: Blender auto-smooth's 30° feature angle; curvature from the dihedral angles of the
//   non-feature edges (Meyer et al. 2003, discrete mean curvature); AO from depth maps
//   (Substance "AO from Mesh": rays with a maximum occluder distance).

#ifndef MASKS_PLACEMENT_GLSL
#define MASKS_PLACEMENT_GLSL

// A layer that is off, or applies everywhere, has no *_MASK define (render/procedural-defines.ts).
#ifndef DIRT_MASK
#define DIRT_MASK MASK_EVERYWHERE
#endif
#ifndef ROUGHNESS_MASK
#define ROUGHNESS_MASK MASK_EVERYWHERE
#endif
#ifndef ALBEDO_MASK
#define ALBEDO_MASK MASK_EVERYWHERE
#endif
#ifndef METALLIC_MASK
#define METALLIC_MASK MASK_EVERYWHERE
#endif
#ifndef BUMP_MASK
#define BUMP_MASK MASK_EVERYWHERE
#endif
#ifndef RELIEF_MASK
#define RELIEF_MASK MASK_EVERYWHERE
#endif
#ifndef MASK_HEIGHT_FROM
#define MASK_HEIGHT_FROM MASK_HEIGHT_FROM_BOTTOM
#endif

struct PlacementInputs {
  vec3 vertexMasks;
  vec3 convexEdges;
  vec3 concaveEdges;
  float ao;
  vec3 normal;
  float heightFraction;
};

struct PlacementParams {
  float edgeWidth;
  float curvature;
  float breakup;
  float level;
  float contrast;
  vec3 up;
  float heightRange;
};

struct PlacementMasks {
  float edge;
  float cavity;
  float up;
  float height;
};

float minComponent(vec3 v) {
  return min(v.x, min(v.y, v.z));
}

float shapeMask(float m, float n, PlacementParams p) {
  return clamp((m - 0.5 + n * p.breakup + p.level - 0.5) * p.contrast + 0.5, 0.0, 1.0);
}

// The four masks before break-up (the curvature, AO and mask-* debug views show these shaped with n = 0).
PlacementMasks rawPlacementMasks(PlacementInputs i, PlacementParams p) {
  float w = p.edgeWidth;
  float k = p.curvature;
  float dConvex = min(i.vertexMasks.x, minComponent(i.convexEdges));
  float dConcave = min(i.vertexMasks.y, minComponent(i.concaveEdges));
  float c = i.vertexMasks.z;
  PlacementMasks m;
  m.edge = max(1.0 - smoothstep(w, 2.0 * w, dConvex), smoothstep(k, 2.0 * k, c));
  m.cavity = max(max(1.0 - smoothstep(w, 2.0 * w, dConcave), smoothstep(0.5 * k, k, -c)), 1.0 - i.ao);
  m.up = smoothstep(0.2, 0.9, dot(i.normal, normalize(p.up + vec3(0.0, 1e-6, 0.0)))) * i.ao;
#if MASK_HEIGHT_FROM == MASK_HEIGHT_FROM_TOP
  float t = 1.0 - i.heightFraction;
#else
  float t = i.heightFraction;
#endif
  m.height = 1.0 - smoothstep(0.0, p.heightRange, t);
  return m;
}

PlacementMasks placementMasks(PlacementInputs i, PlacementParams p, float n) {
  PlacementMasks m = rawPlacementMasks(i, p);
  return PlacementMasks(shapeMask(m.edge, n, p), shapeMask(m.cavity, n, p), shapeMask(m.up, n, p), shapeMask(m.height, n, p));
}

// The mask a layer's *_MASK define selects (MASK_EVERYWHERE: 1).
float selectMask(PlacementMasks m, int mode) {
  if (mode == MASK_EDGE) return m.edge;
  if (mode == MASK_CAVITY) return m.cavity;
  if (mode == MASK_UP) return m.up;
  if (mode == MASK_HEIGHT) return m.height;
  if (mode == MASK_NOT_EDGE) return 1.0 - m.edge;
  if (mode == MASK_NOT_CAVITY) return 1.0 - m.cavity;
  if (mode == MASK_NOT_UP) return 1.0 - m.up;
  if (mode == MASK_NOT_HEIGHT) return 1.0 - m.height;
  return 1.0;
}

#endif
