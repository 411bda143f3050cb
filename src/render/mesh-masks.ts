// The placement masks' per-model data, computed when a mask is first asked for: the mesh
// analysis runs in a worker (src/masks/mask-client.ts) while the page keeps drawing, its result is
// cached per asset (a context restore or reloading the same asset applies it at once) and laid
// into the model's geometry (GpuModel.applyMasks). One analysis at a time: a new model aborts the
// previous one's.

import type { Asset } from '../gltf/asset';
import { analyseInWorker } from '../masks/mask-client';
import type { MaskGeometry, MaskOptions } from '../masks/mesh-analysis';
import type { MaskedArrays } from '../masks/remap';
import type { GpuModel } from './gpu-model';

/**
 * Options of the analysis: distances are kept up to 3 × wearWidth, so 0.05 R covers the widest
 * edge width the schema allows (the shader's edge band ends at twice the width).
 */
export const MASK_ANALYSIS: MaskOptions = { wearWidth: 0.05 };

export interface MeshMaskStatus {
  /** none: not asked for this model; analysing; ready (applied); error (see message). */
  state: 'none' | 'analysing' | 'ready' | 'error';
  /** 0..1 while analysing. */
  progress: number;
  /** Milliseconds the analysis took, from the request to the data on the GPU (null until then). */
  analysisMs: number | null;
  error: string | null;
}

export interface MeshMaskHooks {
  /** Whether `model` is still the one on screen (a late result for a replaced model is kept, not applied). */
  isCurrent(model: GpuModel): boolean;
  /** The model's geometry now carries the mask data (`arrays` per primitive, null where unchanged). */
  onApplied(model: GpuModel, arrays: (MaskedArrays | null)[]): void;
  /** Progress or state changed (redraw the status, schedule a frame). */
  onChange(): void;
}

export class MeshMasks {
  private results = new WeakMap<Asset, MaskGeometry[]>();
  private applied = new WeakSet<GpuModel>();
  private running: { asset: Asset; abort: AbortController } | null = null;
  private status: MeshMaskStatus = { state: 'none', progress: 0, analysisMs: null, error: null };

  constructor(private hooks: MeshMaskHooks) {}

  get current(): Readonly<MeshMaskStatus> {
    return this.status;
  }

  /** True while the analysis runs (the app's info().pending). */
  get busy(): boolean {
    return this.running !== null;
  }

  /** Makes sure `model` carries its mask data: at once from the cache, or after an analysis. */
  ensure(model: GpuModel): void {
    if (this.applied.has(model)) return;
    const cached = this.results.get(model.asset);
    if (cached) {
      this.apply(model, cached);
      return;
    }
    if (this.running?.asset === model.asset || this.status.state === 'error') return;
    this.start(model);
  }

  /** A new model is on screen: forget the old one's state (its cached result stays). */
  reset(): void {
    this.running?.abort.abort();
    this.running = null;
    this.status = { state: 'none', progress: 0, analysisMs: null, error: null };
  }

  private start(model: GpuModel): void {
    this.running?.abort.abort();
    const abort = new AbortController();
    const asset = model.asset;
    this.running = { asset, abort };
    this.status = { state: 'analysing', progress: 0, analysisMs: null, error: null };
    const t0 = performance.now();
    const triangles = asset.primitives.map((p) => ({
      positions: p.positions,
      indices: p.strip ? new Uint32Array(0) : p.indices, // strips are Patina's own water grid: no masks
      radius: 1, // normalised model space: the unit bounding sphere
    }));
    const onProgress = (fraction: number): void => {
      if (this.running?.abort !== abort) return;
      this.status = { ...this.status, progress: fraction };
      this.hooks.onChange();
    };
    analyseInWorker(triangles, MASK_ANALYSIS, onProgress, abort.signal).then(
      (results) => {
        this.results.set(asset, results);
        if (this.running?.abort !== abort) return;
        this.running = null;
        if (this.hooks.isCurrent(model)) this.apply(model, results, performance.now() - t0);
        this.hooks.onChange();
      },
      (e: unknown) => {
        if (this.running?.abort !== abort) return; // aborted for a newer model
        this.running = null;
        this.status = { state: 'error', progress: 0, analysisMs: null, error: e instanceof Error ? e.message : String(e) };
        this.hooks.onChange();
      },
    );
  }

  private apply(model: GpuModel, results: MaskGeometry[], ms: number | null = this.status.analysisMs): void {
    const arrays = model.applyMasks(results);
    this.applied.add(model);
    this.status = { state: 'ready', progress: 1, analysisMs: ms, error: null };
    this.hooks.onApplied(model, arrays);
  }
}
