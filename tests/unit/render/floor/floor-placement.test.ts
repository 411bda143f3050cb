import { describe, expect, it } from 'vitest';
import { floorPlacement } from '../../../../src/render/floor/floor-placement';
import { positionBox } from '../../../../src/gltf/position-box';

describe('floorPlacement', () => {
  it('puts the floor just under the lowest vertex, centred on the footprint, with room for the blur', () => {
    // a box x ∈ [−0.2, 0.6], y ∈ [−0.5, 0.3], z ∈ [−0.1, 0.1], split over two primitives
    const a = new Float32Array([-0.2, -0.5, -0.1, 0.6, 0.3, 0.1]);
    const b = new Float32Array([0, 0, 0]);
    const f = floorPlacement(positionBox([a, b]));
    expect(f.y).toBeLessThan(-0.5);
    expect(f.y).toBeGreaterThan(-0.51);
    expect(f.centerX).toBeCloseTo(0.2, 6);
    expect(f.centerZ).toBeCloseTo(0, 6);
    expect(f.halfSize).toBeGreaterThan(0.4); // wider than the footprint's half width
    expect(f.shadowHeight).toBeCloseTo(0.4, 6); // half the height
  });

  it('a flat plate still casts a contact shadow; no vertices gives a usable default', () => {
    expect(floorPlacement(positionBox([new Float32Array([-1, 0, -1, 1, 0, 1])])).shadowHeight).toBeGreaterThan(0.1);
    const none = floorPlacement(positionBox([]));
    expect(Number.isFinite(none.y) && none.halfSize > 0).toBe(true);
  });
});
