// Where the camera starts for a model. Models are normalised to a unit sphere, so the default
// distance always fits; only flat models (a grid, a quad lying in XZ) and low dishes (a bowl,
// whose inside is what matters) need to be seen from above.

import type { Asset } from '../gltf/asset';
import { positionBox } from '../gltf/position-box';
import { DEFAULT_CAMERA, type CameraState } from './camera';

/** Extent along Y of the normalised positions (0 for a sheet lying in XZ). */
export function heightExtent(asset: Asset): number {
  const box = positionBox([...asset.primitives, ...asset.lines].map((p) => p.positions));
  return box ? box.max[1] - box.min[1] : 0;
}

/** Below this height (in units of the bounding radius; a sphere has 2) a model is a low dish: the bowl has 0.58, the teapot 0.94. */
export const LOW_MODEL_EXTENT = 0.7;

export function homeCamera(asset: Asset): CameraState {
  const extent = heightExtent(asset);
  const pitch = extent < 0.05 ? 35 : extent < LOW_MODEL_EXTENT ? 30 : DEFAULT_CAMERA.pitch;
  return { ...DEFAULT_CAMERA, target: [0, 0, 0], pitch };
}
