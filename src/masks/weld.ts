/**
 * Welds coincident positions on a hash grid, ignoring normals and UVs (glTF splits a vertex wherever its normal or UV
 * changes, which would otherwise cut the surface into disconnected faces with no edges between them).
 * Positions are quantised to `quantum` (1e-6·R by default); two positions weld when they round to the same cell.
 * Exporters write a split vertex's copies with bit-identical positions, so cell edges do not matter in practice; two points
 * a hair apart on either side of a cell boundary stay unwelded (and leave a boundary edge there).
 */
export interface Weld {
  /** welded vertex of every input vertex */
  weldOf: Uint32Array;
  count: number;
  /** 3 doubles per welded vertex (the first input vertex that landed in the cell) */
  positions: Float64Array;
}

export function weldPositions(positions: Float32Array, quantum: number): Weld {
  const n = positions.length / 3;
  let size = 1;
  while (size < n * 2) size <<= 1;
  const mask = size - 1;
  const table = new Int32Array(size).fill(-1);
  const keys = new Float64Array(n * 3);
  const firstInput = new Uint32Array(n);
  const weldOf = new Uint32Array(n);
  const inv = 1 / quantum;
  let count = 0;
  for (let i = 0; i < n; i++) {
    const qx = Math.round(positions[i * 3] * inv);
    const qy = Math.round(positions[i * 3 + 1] * inv);
    const qz = Math.round(positions[i * 3 + 2] * inv);
    // `| 0` wraps large cells modulo 2^32, which is fine for a hash
    let h = Math.imul(qx | 0, 73856093) ^ Math.imul(qy | 0, 19349663) ^ Math.imul(qz | 0, 83492791);
    // murmur3's finaliser: without it, the grid-aligned cells of a regular mesh cluster and linear probing crawls
    h ^= h >>> 16;
    h = Math.imul(h, 0x85ebca6b);
    h ^= h >>> 13;
    h = Math.imul(h, 0xc2b2ae35);
    h = (h ^ (h >>> 16)) & mask;
    for (;;) {
      const slot = table[h];
      if (slot < 0) {
        table[h] = count;
        keys[count * 3] = qx;
        keys[count * 3 + 1] = qy;
        keys[count * 3 + 2] = qz;
        firstInput[count] = i;
        weldOf[i] = count++;
        break;
      }
      if (keys[slot * 3] === qx && keys[slot * 3 + 1] === qy && keys[slot * 3 + 2] === qz) {
        weldOf[i] = slot;
        break;
      }
      h = (h + 1) & mask;
    }
  }
  const welded = new Float64Array(count * 3);
  for (let v = 0; v < count; v++) {
    const i = firstInput[v];
    welded[v * 3] = positions[i * 3];
    welded[v * 3 + 1] = positions[i * 3 + 1];
    welded[v * 3 + 2] = positions[i * 3 + 2];
  }
  return { weldOf, count, positions: welded };
}
