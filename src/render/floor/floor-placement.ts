// Where the floor goes for a model: under its lowest vertex, a square centred on its footprint
// and wide enough that the blurred contact shadow fades out before the square's edge; and how
// tall the slab is whose depth becomes the shadow (parts higher above the floor cast less).
// Model space: the loader has normalised the model into its unit bounding sphere.

import type { Box } from '../../gltf/position-box';

export interface FloorPlacement {
  /** Height of the floor plane (just under the lowest vertex, so the two never z-fight). */
  y: number;
  /** Centre of the floor square in x and z. */
  centerX: number;
  centerZ: number;
  /** Half the side of the square, which is also the contact-shadow map's extent. */
  halfSize: number;
  /** Height above the floor at which a part no longer casts any contact shadow. */
  shadowHeight: number;
}

/** Gap between the lowest vertex and the floor, in units of the bounding radius. */
const FLOOR_GAP = 1e-3;
/** Margin around the footprint, so the blur (and its soft edge) stays inside the map. */
const MARGIN = 0.35;

/** The placement for the box of every position (model space; GpuModel.box); null: no positions. */
export function floorPlacement(box: Box | null): FloorPlacement {
  if (!box) return { y: -1, centerX: 0, centerZ: 0, halfSize: 1, shadowHeight: 1 };
  const { min, max } = box;
  const footprint = Math.max(max[0] - min[0], max[2] - min[2]) / 2;
  const height = max[1] - min[1];
  return {
    y: min[1] - FLOOR_GAP,
    centerX: (min[0] + max[0]) / 2,
    centerZ: (min[2] + max[2]) / 2,
    halfSize: footprint + MARGIN,
    // Half the model's height, at least a fifth of the radius: a flat plate still casts a contact shadow.
    shadowHeight: Math.max(0.2, height / 2),
  };
}
