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

// Which masks this variant computes (PLACEMENT_EDGE … PLACEMENT_HEIGHT) and which one each layer
// reads come from render/procedural-defines.ts: a layer with a mask has *_MASK_OF (edge, cavity,
// up or height: a field of PlacementMasks) and *_MASK_NOT (1 for an inverse); the others read 1.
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

// The masks this variant uses, before break-up (the others stay 0).
PlacementMasks rawPlacementMasks(PlacementInputs i, PlacementParams p) {
  PlacementMasks m = PlacementMasks(0.0, 0.0, 0.0, 0.0);
#ifdef PLACEMENT_EDGE
  float dConvex = min(i.vertexMasks.x, minComponent(i.convexEdges));
  m.edge = max(1.0 - smoothstep(p.edgeWidth, 2.0 * p.edgeWidth, dConvex), smoothstep(p.curvature, 2.0 * p.curvature, i.vertexMasks.z));
#endif
#ifdef PLACEMENT_CAVITY
  float dConcave = min(i.vertexMasks.y, minComponent(i.concaveEdges));
  m.cavity = max(max(1.0 - smoothstep(p.edgeWidth, 2.0 * p.edgeWidth, dConcave), smoothstep(0.5 * p.curvature, p.curvature, -i.vertexMasks.z)), 1.0 - i.ao);
#endif
#ifdef PLACEMENT_UP
  m.up = smoothstep(0.2, 0.9, dot(i.normal, normalize(p.up + vec3(0.0, 1e-6, 0.0)))) * i.ao;
#endif
#ifdef PLACEMENT_HEIGHT
#if MASK_HEIGHT_FROM == MASK_HEIGHT_FROM_TOP
  float t = 1.0 - i.heightFraction;
#else
  float t = i.heightFraction;
#endif
  m.height = 1.0 - smoothstep(0.0, p.heightRange, t);
#endif
  return m;
}

PlacementMasks placementMasks(PlacementInputs i, PlacementParams p, float n) {
  PlacementMasks m = rawPlacementMasks(i, p);
#ifdef PLACEMENT_EDGE
  m.edge = shapeMask(m.edge, n, p);
#endif
#ifdef PLACEMENT_CAVITY
  m.cavity = shapeMask(m.cavity, n, p);
#endif
#ifdef PLACEMENT_UP
  m.up = shapeMask(m.up, n, p);
#endif
#ifdef PLACEMENT_HEIGHT
  m.height = shapeMask(m.height, n, p);
#endif
  return m;
}

// Each layer's mask: the field its *_MASK_OF names (1 − it for an inverse: *_MASK_NOT is a
// compile-time 0 or 1), or 1 without one.
#ifdef DIRT_MASK_OF
#define DIRT_PLACEMENT(m) (DIRT_MASK_NOT == 1 ? 1.0 - m.DIRT_MASK_OF : m.DIRT_MASK_OF)
#else
#define DIRT_PLACEMENT(m) 1.0
#endif
#ifdef ROUGHNESS_MASK_OF
#define ROUGHNESS_PLACEMENT(m) (ROUGHNESS_MASK_NOT == 1 ? 1.0 - m.ROUGHNESS_MASK_OF : m.ROUGHNESS_MASK_OF)
#else
#define ROUGHNESS_PLACEMENT(m) 1.0
#endif
#ifdef ALBEDO_MASK_OF
#define ALBEDO_PLACEMENT(m) (ALBEDO_MASK_NOT == 1 ? 1.0 - m.ALBEDO_MASK_OF : m.ALBEDO_MASK_OF)
#else
#define ALBEDO_PLACEMENT(m) 1.0
#endif
#ifdef METALLIC_MASK_OF
#define METALLIC_PLACEMENT(m) (METALLIC_MASK_NOT == 1 ? 1.0 - m.METALLIC_MASK_OF : m.METALLIC_MASK_OF)
#else
#define METALLIC_PLACEMENT(m) 1.0
#endif
#ifdef BUMP_MASK_OF
#define BUMP_PLACEMENT(m) (BUMP_MASK_NOT == 1 ? 1.0 - m.BUMP_MASK_OF : m.BUMP_MASK_OF)
#else
#define BUMP_PLACEMENT(m) 1.0
#endif
#ifdef RELIEF_MASK_OF
#define RELIEF_PLACEMENT(m) (RELIEF_MASK_NOT == 1 ? 1.0 - m.RELIEF_MASK_OF : m.RELIEF_MASK_OF)
#else
#define RELIEF_PLACEMENT(m) 1.0
#endif

#endif
