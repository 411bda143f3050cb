// The fast noise's tiled volume on the CPU side: its layout and packing (mirror of
// src/shaders/noise/tiled.glsl -- change both together) and which size a model gets.

import type { Box } from '../../gltf/position-box';
import { MAX_OCTAVES, seedLattice } from '../../math/noise';

/** Texels per lattice cell (TILED_TEXELS_PER_CELL): 8 makes the trilinear error invisible (fast-noise.md). */
export const TEXELS_PER_CELL = 8;
/** Packing ranges of the value and of each gradient component (TILED_VALUE_RANGE, TILED_GRADIENT_RANGE). */
export const VALUE_RANGE = 1.15;
export const GRADIENT_RANGE = 3.75;

/** Lattice cells per side of the volume: its period. 8 → 64³ texels (1 MiB), 16 → 128³ (8 MiB). */
export type TileCells = 8 | 16;

/** A model is flat when its thinnest box side is under this fraction of its longest. */
export const FLAT_RATIO = 0.1;

/**
 * The volume a model gets: 16 cells (twice the period, so the finest octave repeats half as often)
 * when its surface is a large flat area, where a repeat shows as a texture-like tiling — a flat
 * model (box thinner than FLAT_RATIO of its length) or the texture-UV noise space (a plane) — and
 * 8 cells otherwise, where curvature hides the repeat (no autocorrelation peak on the sphere).
 */
export function tileCellsFor(box: Box | null, noiseSpace: string): TileCells {
  if (noiseSpace === 'uv') return 16;
  if (!box) return 8;
  const sides = [0, 1, 2].map((k) => box.max[k] - box.min[k]).sort((a, b) => a - b);
  return sides[2] > 0 && sides[0] < FLAT_RATIO * sides[2] ? 16 : 8;
}

/** [r, g, b, a] bytes of a texel holding the noise value and gradient n (packTiledNoise, rounded as RGBA8 stores it). */
export function packTiledNoise(n: readonly number[]): number[] {
  return n.map((v, i) => {
    const unit = Math.min(1, Math.max(-1, v / (i === 0 ? VALUE_RANGE : GRADIENT_RANGE)));
    return Math.round((unit * 0.5 + 0.5) * 255);
  });
}

/** The noise value and gradient a texel's bytes decode to (as the tiled sums decode them, before the octave's orientation). */
export function unpackTiledNoise(bytes: ArrayLike<number>): number[] {
  return Array.from({ length: 4 }, (_, i) => ((2 * bytes[i]) / 255 - 1) * (i === 0 ? VALUE_RANGE : GRADIENT_RANGE));
}

/** Roberts' R3 sequence (the plastic number's powers): well-spread 3D offsets. */
const R3 = [0.8191725133961645, 0.6710436067037893, 0.5497004779019703];

/** Octave i's own offset in lattice cells, in [0, 8): 8 · fract(0.5 + (i + 1) · R3). */
export function octaveOffset(i: number): [number, number, number] {
  return R3.map((a) => 8 * ((0.5 + (i + 1) * a) % 1)) as [number, number, number];
}

/**
 * The u_noiseTileOffsets of a seed and volume: octave i's lookup offset in texture coordinates,
 * fract((octaveOffset(i) + shift + phase) / cells) with the seed's lattice shift and phase
 * (noise.ts seedLattice, as the exact noise moves its lattice), as 8 · 3 floats.
 */
export function tileOffsets(seed: number, cells: TileCells): Float32Array {
  const { shift, phase } = seedLattice(seed);
  const out = new Float32Array(MAX_OCTAVES * 3);
  for (let i = 0; i < MAX_OCTAVES; i++) {
    const o = octaveOffset(i);
    for (let k = 0; k < 3; k++) {
      const u = (o[k] + shift[k] + phase[k]) / cells;
      out[3 * i + k] = u - Math.floor(u);
    }
  }
  return out;
}
