// Normalised model space.

import { describe, expect, it } from 'vitest';
import { loadAsset, triples, RawGltf } from '../helpers/gltf';

describe('normalise', () => {
  it('centres on the bounding-box centre and scales to a unit bounding sphere', async () => {
    const g = new RawGltf();
    const pos = g.positions([100, 200, 300, 104, 200, 300, 100, 206, 300, 100, 200, 312]);
    g.mesh([{ attributes: { POSITION: pos }, indices: g.indices([0, 1, 2, 0, 2, 3, 0, 3, 1]) }]);
    const asset = await loadAsset([g.sceneWith({ mesh: 0 }).file()]);
    expect(asset.bounds.center).toEqual([102, 203, 306]);
    const pts = triples(asset.primitives[0].positions);
    const radius = Math.max(...pts.map((p) => Math.hypot(...p)));
    expect(radius).toBeCloseTo(1, 6);
    const lo = [0, 1, 2].map((k) => Math.min(...pts.map((p) => p[k])));
    const hi = [0, 1, 2].map((k) => Math.max(...pts.map((p) => p[k])));
    [0, 1, 2].forEach((k) => expect(lo[k] + hi[k]).toBeCloseTo(0, 6));
    expect(asset.bounds.radius).toBeCloseTo(Math.hypot(2, 3, 6), 5);
    expect(asset.triangles).toBe(3);
    expect(asset.vertices).toBe(4);
  });
});
