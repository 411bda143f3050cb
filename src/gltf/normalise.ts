// Moves the model into normalised model space: centred on its bounding-box centre and scaled
// so the farthest vertex is at distance 1. Procedural noise is defined in this space, so it
// looks the same on a 2 cm ring and a 200 m building.

import type { Vec3 } from './asset';
import { positionBox } from './position-box';

/**
 * Normalises the position arrays in place; returns the original bounding sphere (model units).
 * `extent`: more positions the sphere must hold (an animation's poses), not moved.
 */
export function normalise(primitives: readonly { positions: Float32Array }[], extent: readonly Float32Array[] = []): { center: Vec3; radius: number } {
  const box = positionBox([...primitives.map((p) => p.positions), ...extent]);
  if (!box) return { center: [0, 0, 0], radius: 1 }; // no vertices at all
  const { min, max } = box;
  const center: Vec3 = [(min[0] + max[0]) / 2, (min[1] + max[1]) / 2, (min[2] + max[2]) / 2];
  // Radius from the actual vertices (not the box corner), so the model touches the unit sphere.
  let r2 = 0;
  for (const a of [...primitives.map((p) => p.positions), ...extent]) {
    for (let i = 0; i < a.length; i += 3) {
      const dx = a[i] - center[0];
      const dy = a[i + 1] - center[1];
      const dz = a[i + 2] - center[2];
      const d = dx * dx + dy * dy + dz * dz;
      if (d > r2) r2 = d;
    }
  }
  const radius = Math.sqrt(r2);
  // A model collapsed to one point cannot be scaled up; just centre it.
  const scale = radius > 0 && Number.isFinite(radius) ? 1 / radius : 1;
  for (const p of primitives) {
    const a = p.positions;
    for (let i = 0; i < a.length; i += 3) {
      a[i] = (a[i] - center[0]) * scale;
      a[i + 1] = (a[i + 1] - center[1]) * scale;
      a[i + 2] = (a[i + 2] - center[2]) * scale;
    }
  }
  return { center, radius: radius > 0 && Number.isFinite(radius) ? radius : 0 };
}
