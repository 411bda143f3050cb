import { describe, expect, it } from 'vitest';
import type { Asset } from '../../../src/gltf/asset';
import { homeCamera } from '../../../src/scene/framing';

/** An asset whose only primitive spans y ∈ [−h/2, h/2]. */
function assetOfHeight(h: number): Asset {
  const positions = new Float32Array([-1, -h / 2, 0, 1, h / 2, 0, 0, 0, 1]);
  return {
    name: 'a', lines: [], rig: null, materials: [], images: [], bounds: { center: [0, 0, 0], radius: 1 }, triangles: 1, vertices: 3, warnings: [],
    primitives: [{ name: 'p', positions, normals: new Float32Array(9), tangents: null, uv0: null, uv1: null, colors: null, indices: new Uint32Array([0, 1, 2]), material: -1 }],
  };
}

describe('homeCamera', () => {
  it('a flat sheet and a low dish are seen from above; anything taller head on', () => {
    expect(homeCamera(assetOfHeight(0)).pitch).toBe(35);
    expect(homeCamera(assetOfHeight(0.58)).pitch).toBe(30); // the bowl
    expect(homeCamera(assetOfHeight(0.94)).pitch).toBe(0); // the teapot
    expect(homeCamera(assetOfHeight(2)).pitch).toBe(0);
  });
});
