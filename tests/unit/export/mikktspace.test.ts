import { beforeAll, describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { mikkTSpaceFromBytes, type GenerateTangents } from '../../../src/export/mikktspace';

let generate: GenerateTangents;
beforeAll(async () => {
  const wasm = createRequire(import.meta.url).resolve('mikktspace/dist/module/mikktspace_module_bg.wasm');
  generate = await mikkTSpaceFromBytes(readFileSync(wasm));
});

/** Two triangles of a quad in the xy plane facing +z, with glTF UVs (v grows downwards in the image). */
function quad(mirrorU = false) {
  const p = [0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 0, 0, 1, 1, 0, 0, 1, 0];
  const uv = [0, 1, 1, 1, 1, 0, 0, 1, 1, 0, 0, 0].map((v, i) => (mirrorU && i % 2 === 0 ? 1 - v : v));
  const n = Array.from({ length: 6 }, () => [0, 0, 1]).flat();
  return { positions: new Float32Array(p), normals: new Float32Array(n), uvs: new Float32Array(uv) };
}

describe('MikkTSpace (the mikktspace package, our binding)', () => {
  it('gives tangent +x and glTF handedness +1 on a quad whose u runs along +x and v down the image (+y up)', () => {
    const q = quad();
    const t = generate(q.positions, q.normals, q.uvs);
    expect(t.length).toBe(24);
    for (let i = 0; i < 6; i++) {
      expect(t[i * 4]).toBeCloseTo(1, 5);
      expect(t[i * 4 + 1]).toBeCloseTo(0, 5);
      expect(t[i * 4 + 2]).toBeCloseTo(0, 5);
      // glTF: bitangent = cross(N, T) · w = +y, the direction in which v decreases (the image's up).
      expect(t[i * 4 + 3]).toBe(1);
    }
  });

  it('flips the tangent and keeps the bitangent for a mirrored u', () => {
    const q = quad(true);
    const t = generate(q.positions, q.normals, q.uvs);
    for (let i = 0; i < 6; i++) {
      expect(t[i * 4]).toBeCloseTo(-1, 5);
      expect(t[i * 4 + 3]).toBe(-1); // cross(N, -x) · -1 = +y again
    }
  });

  it('refuses indexed-looking input', () => {
    expect(() => generate(new Float32Array(6), new Float32Array(6), new Float32Array(4))).toThrow(/unindexed/);
  });
});
