import { describe, expect, it } from 'vitest';
import type { PrimitiveDesc } from '../../../src/gltf/asset';
import { analyseMesh } from '../../../src/masks/mesh-analysis';
import { remapPrimitive } from '../../../src/masks/remap';

/** A unit cube as 24 split vertices (4 per face), with a UV per vertex, like the Khronos Box. */
function box(): PrimitiveDesc {
  const positions: number[] = [], normals: number[] = [], uv0: number[] = [], indices: number[] = [];
  const faces: [number[], number[], number[]][] = [
    [[1, 0, 0], [0, 1, 0], [0, 0, 1]], [[-1, 0, 0], [0, 0, 1], [0, 1, 0]],
    [[0, 1, 0], [0, 0, 1], [1, 0, 0]], [[0, -1, 0], [1, 0, 0], [0, 0, 1]],
    [[0, 0, 1], [1, 0, 0], [0, 1, 0]], [[0, 0, -1], [0, 1, 0], [1, 0, 0]],
  ];
  for (const [n, u, v] of faces) {
    const base = positions.length / 3;
    for (const [a, b] of [[-1, -1], [1, -1], [1, 1], [-1, 1]]) {
      for (let k = 0; k < 3; k++) positions.push((n[k] + a * u[k] + b * v[k]) * 0.5);
      normals.push(...n);
      uv0.push((a + 1) / 2, (b + 1) / 2);
    }
    indices.push(base, base + 1, base + 2, base, base + 2, base + 3);
  }
  return {
    name: 'box', positions: new Float32Array(positions), normals: new Float32Array(normals), tangents: null,
    uv0: new Float32Array(uv0), uv1: null, colors: null, indices: new Uint32Array(indices), material: -1,
  };
}

describe('remapPrimitive', () => {
  it('every attribute follows its vertex into the mask geometry, and the triangles keep their corners', () => {
    const p = box();
    const m = analyseMesh({ positions: p.positions, indices: p.indices, radius: Math.sqrt(3) / 2 });
    const r = remapPrimitive(p, m);
    const n = m.source.length;
    expect(r.positions.length).toBe(n * 3);
    expect(r.uv0!.length).toBe(n * 2);
    expect(r.vertexMasks.length).toBe(n * 3);
    expect(r.uv1).toBeNull();
    // each output triangle draws the same positions, normals and UVs as the input triangle it came from
    for (let t = 0; t < p.indices.length / 3; t++)
      for (let c = 0; c < 3; c++) {
        const a = p.indices[t * 3 + c], b = r.indices[t * 3 + c];
        for (let k = 0; k < 3; k++) {
          expect(r.positions[b * 3 + k]).toBe(p.positions[a * 3 + k]);
          expect(r.normals[b * 3 + k]).toBe(p.normals[a * 3 + k]);
        }
        for (let k = 0; k < 2; k++) expect(r.uv0![b * 2 + k]).toBe(p.uv0![a * 2 + k]);
      }
  });
});
