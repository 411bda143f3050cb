// The vertex AO of every triangle primitive of one model (one VertexAo each), refined a slice
// per frame so the page keeps drawing: the slice is sized in triangles, so a small model
// finishes in a few frames and a 1M-triangle one renders one direction per frame.

import type { GpuModel, GpuPrimitive } from '../gpu-model';
import type { ProgramCache } from '../program-cache';
import { DEFAULT_AO_DIRECTIONS, VertexAo } from './vertex-ao';

/** Triangles drawn by the depth passes per frame: three directions of a 65k-triangle mesh. */
export const AO_TRIANGLES_PER_FRAME = 200_000;
/** At most this many directions per primitive per frame, however small it is. */
const MAX_DIRECTIONS_PER_FRAME = 8;
/** Above this many triangles a primitive gets half the directions (it still finishes). */
export const DENSE_PRIMITIVE_TRIANGLES = 500_000;

/** Directions for a primitive of `triangles` triangles: fewer for very dense meshes. */
export function aoDirectionsFor(triangles: number): number {
  return triangles > DENSE_PRIMITIVE_TRIANGLES ? DEFAULT_AO_DIRECTIONS / 2 : DEFAULT_AO_DIRECTIONS;
}

/** Directions of one primitive to render this frame (≥ 1). */
export function aoDirectionsPerFrame(triangles: number): number {
  return Math.max(1, Math.min(MAX_DIRECTIONS_PER_FRAME, Math.floor(AO_TRIANGLES_PER_FRAME / Math.max(1, triangles))));
}

/** What the mesh program needs of a primitive's AO. */
export interface VertexAoMap {
  texture: WebGLTexture;
  width: number;
}

export class ModelVertexAo {
  private maps = new Map<GpuPrimitive, VertexAo>();
  private readonly started = performance.now();
  /** Milliseconds from construction to the last direction (null while refining). */
  elapsedMs: number | null = null;

  constructor(gl: WebGL2RenderingContext, model: GpuModel, programs: ProgramCache) {
    // Normalised model space: the model fills the unit sphere (gltf/normalise.ts).
    const bounds = { center: [0, 0, 0], radius: 1 };
    model.primitives.forEach((prim) => {
      if (prim.mode !== gl.TRIANGLES || !prim.source.indices.length) return;
      const ao = new VertexAo(gl, prim.source, bounds, { programs, directions: aoDirectionsFor(prim.triangles) });
      this.maps.set(prim, ao);
    });
    if (this.done) this.elapsedMs = 0;
  }

  /** The primitive's AO map, or null (no AO for it: strips, points). */
  mapFor(prim: GpuPrimitive): VertexAoMap | null {
    const ao = this.maps.get(prim);
    return ao ? { texture: ao.texture, width: ao.width } : null;
  }

  get done(): boolean {
    for (const ao of this.maps.values()) if (!ao.done) return false;
    return true;
  }

  /** Directions done over all directions, 0 … 1 (1 with no primitive to refine). */
  get progress(): number {
    let done = 0;
    let total = 0;
    for (const ao of this.maps.values()) {
      done += ao.progress * ao.directions;
      total += ao.directions;
    }
    return total ? done / total : 1;
  }

  /** Renders this frame's slice: the first unfinished primitives, up to the triangle budget. True when all are done. */
  step(): boolean {
    let budget = AO_TRIANGLES_PER_FRAME;
    for (const [prim, ao] of this.maps) {
      if (ao.done) continue;
      const n = aoDirectionsPerFrame(prim.triangles);
      ao.step(n);
      budget -= n * prim.triangles;
      if (budget <= 0) break;
    }
    const done = this.done;
    if (done && this.elapsedMs === null) this.elapsedMs = performance.now() - this.started;
    return done;
  }

  /** AO per vertex of each primitive, in primitive order (tests). */
  readBack(): Float32Array[] {
    return [...this.maps.values()].map((ao) => ao.readBack());
  }

  dispose(): void {
    for (const ao of this.maps.values()) ao.dispose();
    this.maps.clear();
  }
}
