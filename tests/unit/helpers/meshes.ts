// Small indexed meshes built in code for the UV atlas tests.

export interface TestMesh {
  positions: Float32Array;
  normals: Float32Array;
  indices: Uint32Array;
}

/** A unit cube, 4 vertices per face (24), outward normals. */
export function cube(): TestMesh {
  const positions: number[] = [];
  const normals: number[] = [];
  const indices: number[] = [];
  for (let axis = 0; axis < 3; axis++) {
    for (const sign of [-1, 1]) {
      const base = positions.length / 3;
      const u = (axis + 1) % 3;
      const v = (axis + 2) % 3;
      for (const [a, b] of [[-1, -1], [1, -1], [1, 1], [-1, 1]]) {
        const p = [0, 0, 0];
        p[axis] = sign; p[u] = a * sign; p[v] = b;
        const n = [0, 0, 0];
        n[axis] = sign;
        positions.push(...p);
        normals.push(...n);
      }
      indices.push(base, base + 1, base + 2, base, base + 2, base + 3);
    }
  }
  return { positions: new Float32Array(positions), normals: new Float32Array(normals), indices: new Uint32Array(indices) };
}

/** A UV sphere of radius 1 with 2·segments·rings triangles (its seam column of vertices is duplicated). */
export function sphere(segments: number, rings: number): TestMesh {
  const positions: number[] = [];
  const indices: number[] = [];
  for (let r = 0; r <= rings; r++) {
    for (let s = 0; s <= segments; s++) {
      const theta = (Math.PI * r) / rings;
      const phi = (2 * Math.PI * s) / segments;
      positions.push(Math.sin(theta) * Math.cos(phi), Math.cos(theta), Math.sin(theta) * Math.sin(phi));
    }
  }
  for (let r = 0; r < rings; r++) {
    for (let s = 0; s < segments; s++) {
      const a = r * (segments + 1) + s;
      const b = a + segments + 1;
      indices.push(a, b, a + 1, a + 1, b, b + 1);
    }
  }
  const p = new Float32Array(positions);
  return { positions: p, normals: p.slice(), indices: new Uint32Array(indices) };
}
