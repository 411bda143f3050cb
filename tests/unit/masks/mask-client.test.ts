import { describe, expect, it } from 'vitest';
import { analyseInWorker } from '../../../src/masks/mask-client';
import { analyseMesh } from '../../../src/masks/mesh-analysis';
import { icosphere, khronosBox, withRadius } from './meshes';

describe('analyseInWorker without Worker (Node): the in-line fallback', () => {
  it('has no Worker here, so this exercises the fallback', () => {
    expect(typeof Worker).toBe('undefined');
  });

  it('returns one result per primitive, the same as analyseMesh, and leaves the caller its arrays', async () => {
    const box = withRadius(khronosBox(), Math.sqrt(0.75));
    const sphere = withRadius(icosphere(1, 3), 1);
    const positionsBefore = box.positions.slice();
    const results = await analyseInWorker([box, sphere], { wearWidth: 0.05 });
    expect(results).toHaveLength(2);
    const direct = analyseMesh(box, { wearWidth: 0.05 });
    expect(Array.from(results[0].vertexMasks)).toEqual(Array.from(direct.vertexMasks));
    expect(Array.from(results[0].convexEdges)).toEqual(Array.from(direct.convexEdges));
    expect(results[1].stats.triangles).toBe(sphere.indices.length / 3);
    expect(box.positions.byteLength).toBe(positionsBefore.byteLength);
    expect(Array.from(box.positions)).toEqual(Array.from(positionsBefore));
  });

  it('reports progress rising to 1 over all primitives, with labels', async () => {
    const seen: Array<[number, string]> = [];
    await analyseInWorker([withRadius(khronosBox(), 1), withRadius(icosphere(1, 3), 1)], {}, (f, label) => seen.push([f, label]));
    expect(seen.length).toBeGreaterThan(2);
    for (let i = 1; i < seen.length; i++) expect(seen[i][0]).toBeGreaterThanOrEqual(seen[i - 1][0]);
    expect(seen[seen.length - 1][0]).toBeCloseTo(1, 9);
    expect(seen[0][1]).toMatch(/primitive 1\/2/);
    expect(seen[seen.length - 1][1]).toMatch(/primitive 2\/2/);
  });

  it('rejects with the abort reason when aborted before or during the run', async () => {
    const before = new AbortController();
    before.abort(new Error('gone'));
    await expect(analyseInWorker([withRadius(khronosBox(), 1)], {}, undefined, before.signal)).rejects.toThrow('gone');
    const during = new AbortController();
    const run = analyseInWorker([withRadius(icosphere(1, 3), 1)], {}, () => during.abort(new Error('model replaced')), during.signal);
    await expect(run).rejects.toThrow('model replaced');
  });

  it('rejects with the analysis error message', async () => {
    await expect(analyseInWorker([{ positions: new Float32Array(9), indices: new Uint32Array([0, 1, 7]), radius: 1 }], {})).rejects.toThrow(/out of range/);
  });
});
