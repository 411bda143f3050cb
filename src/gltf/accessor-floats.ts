// An accessor's values as floats, for every reader of the document (meshes, skins, animations).

import type { Accessor } from '@gltf-transform/core';
import { toFloat32 } from './geometry';

/** Normalized integers scaled to 0..1 or −1..1; an accessor without data reads as zeros, as glTF says. */
export function accessorFloats(accessor: Accessor): Float32Array {
  const array = accessor.getArray();
  if (!array) return new Float32Array(accessor.getCount() * accessor.getElementSize());
  return toFloat32(array, accessor.getComponentType(), accessor.getNormalized());
}
