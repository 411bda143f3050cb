// The vertex AO of every triangle primitive of one model (one VertexAo each), refined a slice
// per frame so the page keeps drawing: the slice is sized in triangles, so a small model
// finishes in a few frames and a 1M-triangle one renders one direction per frame.
// The whole model occludes: every direction's depth map is drawn once, from all its primitives'
// vertex arrays (shared AoDepthMap), and every primitive gathers from it.

import type { Params } from '../../params/schema';
import type { GpuModel, GpuPrimitive } from '../gpu-model';
import { masksWanted } from '../../params/placement';
import type { ProgramCache } from '../program-cache';
import { AoDepthMap, DEFAULT_AO_DIRECTIONS, DEFAULT_AO_MAP_SIZE, VertexAo, type AoOccluder } from './vertex-ao';

/** Triangles drawn by the depth passes per frame: three directions of a 65k-triangle model. */
export const AO_TRIANGLES_PER_FRAME = 200_000;
/** At most this many directions per frame, however small the model is. */
const MAX_DIRECTIONS_PER_FRAME = 8;
/** Above this many triangles a model gets half the directions (it still finishes). */
export const DENSE_PRIMITIVE_TRIANGLES = 500_000;

/** Directions for a model of `triangles` triangles: fewer for very dense meshes. */
export function aoDirectionsFor(triangles: number): number {
  return triangles > DENSE_PRIMITIVE_TRIANGLES ? DEFAULT_AO_DIRECTIONS / 2 : DEFAULT_AO_DIRECTIONS;
}

/** Directions to render per frame for a model of `triangles` triangles (≥ 1). */
export function aoDirectionsPerFrame(triangles: number): number {
  return Math.max(1, Math.min(MAX_DIRECTIONS_PER_FRAME, Math.floor(AO_TRIANGLES_PER_FRAME / Math.max(1, triangles))));
}

/**
 * Whether this frame's shading reads the vertex AO: only then do the mesh variants get
 * HAS_VERTEX_AO (a texel fetch per vertex and a varying: +2–6 % per frame measured on a 65k sphere),
 * so a frame that does not use it costs nothing. Masks that use AO add their test here.
 */
export function shadingReadsVertexAo(params: Readonly<Params>): boolean {
  return params.debugView === 'ao' || masksWanted(params);
}

/** What the mesh program needs of a primitive's AO. */
export interface VertexAoMap {
  texture: WebGLTexture;
  width: number;
}

export class ModelVertexAo {
  private maps = new Map<GpuPrimitive, VertexAo>();
  private depthMap: AoDepthMap | null = null;
  private readonly perFrame: number;
  private readonly started = performance.now();
  /** Milliseconds from construction to the last direction (null while refining). */
  elapsedMs: number | null = null;

  constructor(gl: WebGL2RenderingContext, model: GpuModel, programs: ProgramCache) {
    // Normalised model space: the model fills the unit sphere (gltf/normalise.ts).
    const bounds = { center: [0, 0, 0], radius: 1 };
    const occluders: AoOccluder[] = model.primitives.map((p) => ({ vao: p.geometry.vao, count: p.geometry.count, mode: p.mode }));
    const triangles = model.primitives.reduce((n, p) => n + p.triangles, 0);
    const directions = aoDirectionsFor(triangles);
    this.perFrame = aoDirectionsPerFrame(triangles);
    const receivers = model.primitives.filter((p) => p.mode === gl.TRIANGLES && p.source.indices.length > 0);
    if (receivers.length) this.depthMap = new AoDepthMap(gl, DEFAULT_AO_MAP_SIZE);
    try {
      for (const prim of receivers) {
        this.maps.set(prim, new VertexAo(gl, prim.source, bounds, { programs, directions, occluders, depthMap: this.depthMap! }));
      }
    } catch (e) {
      this.dispose();
      throw e;
    }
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

  /**
   * Renders this frame's slice (aoDirectionsPerFrame directions), every primitive in step, so
   * each direction's depth map is drawn once, and waits for the GPU to finish it. True when all are done.
   */
  step(): boolean {
    for (let k = 0; k < this.perFrame && !this.done; k++) for (const ao of this.maps.values()) ao.step(1);
    // The slice is finished on the GPU before the next one (and elapsedMs counts GPU time).
    let last: VertexAo | undefined;
    for (const ao of this.maps.values()) last = ao;
    last?.waitForGpu();
    const done = this.done;
    if (done && this.elapsedMs === null) {
      this.elapsedMs = performance.now() - this.started;
      this.depthMap?.dispose();
      this.depthMap = null;
    }
    return done;
  }

  /** AO per vertex of each primitive, in primitive order (tests). */
  readBack(): Float32Array[] {
    return [...this.maps.values()].map((ao) => ao.readBack());
  }

  dispose(): void {
    for (const ao of this.maps.values()) ao.dispose();
    this.maps.clear();
    this.depthMap?.dispose();
    this.depthMap = null;
  }
}
