// The per-model data the placement masks read, for the model on screen, computed only once
// something asks for it: the mesh analysis (MeshMasks, in a worker) and the per-vertex ambient
// occlusion (ModelVertexAo, refined a slice per animation frame). AO waits for the analysis when
// a mask needs both, so it is computed once on the final geometry. A new model or a restored
// context starts over (the analysis result stays cached per asset).

import { masksWanted } from '../params/placement';
import type { Params } from '../params/schema';
import type { GpuModel } from './gpu-model';
import { ModelVertexAo, shadingReadsVertexAo } from './masks/model-ao';
import { MeshMasks, type MeshMaskStatus } from './mesh-masks';
import type { ProgramCache } from './program-cache';

export interface MaskDataHooks {
  /** The programs of the current renderer (a restored context has a new one). */
  programs(): ProgramCache;
  /** Something arrived or progressed: draw again. */
  onChange(): void;
  /** A non-fatal problem to show with the model's warnings. */
  warn(message: string): void;
}

export interface MaskDataInfo {
  masks: Readonly<MeshMaskStatus>;
  /** Fraction of the AO's directions done (0 when none is computed). */
  aoProgress: number;
  /** Milliseconds from the AO's start to its last direction; null until done. */
  aoMs: number | null;
}

export class ModelMaskData {
  private model: GpuModel | null = null;
  private ao: ModelVertexAo | null = null;
  private readonly analysis: MeshMasks;

  constructor(
    private gl: WebGL2RenderingContext,
    private hooks: MaskDataHooks,
  ) {
    this.analysis = new MeshMasks({
      isCurrent: (m) => m === this.model,
      onApplied: (m) => {
        // The geometry changed under the AO: compute it again on the new vertices.
        if (m === this.model && this.ao) this.startAo();
        hooks.onChange();
      },
      onChange: () => hooks.onChange(),
    });
  }

  /** The model on screen changed (a load, or a restored context's new GpuModel); null: none. */
  setModel(model: GpuModel | null, sameAsset = false): void {
    this.ao?.dispose();
    this.ao = null;
    if (!sameAsset) this.analysis.reset();
    this.model = model;
  }

  /** Starts what `params` draw and the model lacks. Cheap when everything is there. */
  need(params: Readonly<Params>): void {
    const model = this.model;
    if (!model) return;
    const masks = masksWanted(params);
    if (masks) this.analysis.ensure(model);
    const analysed = !masks || this.analysis.current.state === 'ready' || this.analysis.current.state === 'error';
    if (!this.ao && shadingReadsVertexAo(params) && analysed) this.startAo();
  }

  /** The AO maps of the model on screen (the frame's vertexAo). */
  get vertexAo(): ModelVertexAo | null {
    return this.ao;
  }

  /** True while the analysis runs or the AO is refining (info().pending). */
  get busy(): boolean {
    return this.analysis.busy || (this.ao !== null && !this.ao.done);
  }

  /** Renders one slice of the AO; true while more remains (another animation frame is needed). */
  refine(): boolean {
    const ao = this.ao;
    if (!ao || ao.done) return false;
    try {
      return !ao.step();
    } catch (e) {
      this.hooks.warn(`ambient occlusion failed (${e instanceof Error ? e.message : String(e)})`);
      ao.dispose();
      this.ao = null;
      return false;
    }
  }

  info(): MaskDataInfo {
    return { masks: this.analysis.current, aoProgress: this.ao?.progress ?? 0, aoMs: this.ao?.elapsedMs ?? null };
  }

  /** The context is lost: every GL object is gone; nothing to free. */
  contextLost(): void {
    this.ao = null;
    this.model = null;
  }

  private startAo(): void {
    if (!this.model) return;
    this.ao?.dispose();
    try {
      this.ao = new ModelVertexAo(this.gl, this.model, this.hooks.programs());
    } catch (e) {
      this.ao = null;
      this.hooks.warn(`ambient occlusion is not available here (${e instanceof Error ? e.message : String(e)})`);
    }
  }

  dispose(): void {
    this.ao?.dispose();
    this.ao = null;
    this.analysis.reset();
  }
}
