// Runs the real xatlas WebAssembly (xatlasjs' Node build, the same Api class as its browser worker).
import { describe, expect, it } from 'vitest';
import createXAtlasModule from 'xatlasjs/dist/node/xatlas.js';
import { Api } from 'xatlasjs/dist/node/api.mjs';
import { ATLAS_STAGES, atlasProgress, runAtlas, type AtlasResult, type XatlasApi } from '../../../../src/export/uv-atlas/atlas-core';
import type { AtlasInputMesh } from '../../../../src/export/uv-atlas/chunks';
import { uvOverlap } from '../../../../src/export/uv-overlap';
import { cube, sphere } from '../../helpers/meshes';

function xatlas(onProgress?: (category: number, percent: number) => void): Promise<XatlasApi> {
  const XatlasApi = Api(createXAtlasModule);
  return new Promise((resolve) => {
    const api: XatlasApi = new XatlasApi(() => resolve(api), undefined, onProgress);
  });
}

/** Every claim the export relies on, for one atlas of `input`. */
function expectSoundAtlas(input: AtlasInputMesh[], atlas: AtlasResult, resolution: number): void {
  expect(atlas.width).toBeLessThanOrEqual(resolution);
  expect(atlas.height).toBeLessThanOrEqual(resolution);
  expect(atlas.meshes).toHaveLength(input.length);
  const allUvs: number[] = [];
  const allIndices: number[] = [];
  atlas.meshes.forEach((out, m) => {
    const src = input[m];
    expect(out.indices.length).toBe(src.indices.length);
    expect(out.uvs.length).toBe(out.xref.length * 2);
    expect(out.uvs.filter((x) => !(x >= 0 && x <= 1)).length).toBe(0);
    // Triangle k of the output is triangle k of the input, corner by corner: the same original
    // vertex (so the same position and every other attribute).
    let moved = 0;
    for (let k = 0; k < src.indices.length; k++) if (out.xref[out.indices[k]] !== src.indices[k]) moved++;
    expect(moved).toBe(0);
    const base = allUvs.length / 2;
    allUvs.push(...out.uvs);
    for (const i of out.indices) allIndices.push(base + i);
  });
  // No two charts (of any mesh) share texels.
  const overlap = uvOverlap(new Float32Array(allUvs), new Uint32Array(allIndices), { gridSize: 1024 });
  expect(overlap.overlapFraction).toBeLessThan(0.001);
}

describe('runAtlas (xatlas in WebAssembly)', () => {
  it('unwraps a cube into one atlas of non-overlapping charts', async () => {
    const input = [cube()];
    const atlas = await runAtlas(await xatlas(), input, { resolution: 256, padding: 4 });
    expectSoundAtlas(input, atlas, 256);
    expect(atlas.meshes[0].xref.length).toBeGreaterThanOrEqual(24);
  });

  it('packs several meshes, and a mesh cut into pieces, into one shared atlas', async () => {
    const input = [cube(), sphere(40, 20), cube()];
    const atlas = await runAtlas(await xatlas(), input, { resolution: 512, padding: 2, maxPieceTriangles: 500 });
    expectSoundAtlas(input, atlas, 512);
  });

  it('unwraps a 20k-triangle sphere within the resolution, reporting monotonic progress', async () => {
    const input = [sphere(100, 100)];
    const seen: [number, string][] = [];
    const api = await xatlas(atlasProgress((f, label) => seen.push([f, label])));
    const atlas = await runAtlas(api, input, { resolution: 1024, padding: 4 });
    expectSoundAtlas(input, atlas, 1024);
    expect(seen.length).toBeGreaterThan(3);
    for (let i = 1; i < seen.length; i++) expect(seen[i][0]).toBeGreaterThanOrEqual(seen[i - 1][0]);
    expect(seen.at(-1)![0]).toBeGreaterThan(0.9);
    expect(new Set(seen.map(([, l]) => l))).toContain(ATLAS_STAGES[1].label);
  }, 120_000);

  it('stops with an AbortError when aborted between steps', async () => {
    let calls = 0;
    const run = runAtlas(await xatlas(), [cube(), cube()], { resolution: 128, padding: 2 }, () => ++calls > 1);
    await expect(run).rejects.toMatchObject({ name: 'AbortError' });
  });

  it('rejects a mesh without triangles and a silly resolution', async () => {
    const api = await xatlas();
    await expect(runAtlas(api, [{ positions: new Float32Array(9), indices: new Uint32Array(0) }], { resolution: 256, padding: 2 })).rejects.toThrow(/no triangles/);
    await expect(runAtlas(api, [cube()], { resolution: 0, padding: 2 })).rejects.toThrow(RangeError);
  });
});

describe('atlasProgress', () => {
  it('maps xatlas categories onto one rising fraction', () => {
    const seen: number[] = [];
    const p = atlasProgress((f) => seen.push(f));
    p(0, 100);
    p(1, 50);
    p(1, 20); // never goes back
    p(3, 100);
    p(4, 100); // not a category: ignored
    expect(seen[0]).toBeCloseTo(ATLAS_STAGES[0].weight);
    expect(seen[1]).toBeCloseTo(ATLAS_STAGES[0].weight + ATLAS_STAGES[1].weight / 2);
    expect(seen[2]).toBe(seen[1]);
    expect(seen[3]).toBeCloseTo(1);
    expect(seen).toHaveLength(4);
  });
});
