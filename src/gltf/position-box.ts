// The axis-aligned box of every position of some primitives (xyz triples): the loader centres
// the model on it, the framing reads its height, the floor stands under it, the height mask
// spans it. Null when there are no positions.

import type { Vec3 } from './asset';

export interface Box {
  min: Vec3;
  max: Vec3;
}

export function positionBox(positions: readonly ArrayLike<number>[]): Box | null {
  const min: Vec3 = [Infinity, Infinity, Infinity];
  const max: Vec3 = [-Infinity, -Infinity, -Infinity];
  for (const a of positions) {
    for (let i = 0; i + 2 < a.length; i += 3) {
      for (let k = 0; k < 3; k++) {
        const v = a[i + k];
        if (v < min[k]) min[k] = v;
        if (v > max[k]) max[k] = v;
      }
    }
  }
  return Number.isFinite(min[0]) ? { min, max } : null;
}
