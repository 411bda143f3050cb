import { describe, expect, it } from 'vitest';
import { positionBox } from '../../../src/gltf/position-box';

describe('positionBox', () => {
  it('spans every position of every primitive; null without any', () => {
    expect(positionBox([new Float32Array([1, 2, 3, -1, 5, 0]), new Float32Array([0, -4, 7])])).toEqual({ min: [-1, -4, 0], max: [1, 5, 7] });
    expect(positionBox([])).toBeNull();
    expect(positionBox([new Float32Array(0)])).toBeNull();
  });
});
