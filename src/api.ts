// window.patina: the public script API. Tests, the embed bridge and later features use it;
// the README documents it.

import type { App, AppInfo } from './app';
import type { ParamStore } from './params/store';
import type { Params } from './params/schema';
import type { CheckedPartial } from './params/validate';
import type { CameraPose } from './params/camera-pose';
import type { BundledModel, Session } from './session';
import { filesFromFileList, type InputFile } from './gltf/load';
import type { CompareResult, Comparisons, SweepResult } from './compare/comparisons';
import type { Inspection } from './inspect/inspection';
import type { HeightResult } from './params/height-source';
import type { CurrentLabSeries } from './lab/current-series';
import { LabLineState } from './lab/lab-line';

export type { BundledModel } from './session';

/** info(): the app's state, and the model's bounding sphere in its file's units (null without a model). */
export type PatinaInfo = AppInfo & { bounds: { center: [number, number, number]; radius: number } | null };

export interface PatinaApi {
  ready: Promise<void>;
  get(): Params;
  set(partial: Partial<Params>): CheckedPartial;
  models(): BundledModel[];
  load(source: string | File[] | InputFile[]): Promise<void>;
  /** Applies a preset (defaults + its parameters, and its model if it names one). */
  preset(id: string): Promise<void>;
  /** Reads the camera, or moves it first (partial pose, or "home"). */
  camera(pose?: Partial<CameraPose> | 'home'): CameraPose;
  screenshot(options?: { scale?: number }): Promise<Blob>;
  info(): PatinaInfo;
  /** The current look's noise field, layers and bump as one GLSL ES 3.00 chunk (README, "Export"). */
  exportShader(): Promise<string>;
  /** The loaded model as a GLB whose textures carry every enabled layer (README, "Export"); `size` is the texture size in px (512–4096, default 2048). */
  exportGlb(options?: { size?: number; signal?: AbortSignal; onProgress?: (fraction: number, label: string) => void }): Promise<Blob>;
  /** Reads the animation clock (seconds), or sets it first; `set` also pauses (play = false). */
  time(seconds?: number): number;
  /** Where a vertex of a triangle primitive is drawn now (canvas CSS px) and its posed and rest positions; null if there is no such vertex. */
  locateVertex(primitive: number, vertex: number): ReturnType<App['locateVertex']>;
  /** Split view: side B a preset id or `param:value`, A the current settings; null closes. Resolves once both sides are drawn. */
  compare(spec: string | null): Promise<CompareResult | null>;
  /** Sweep sheet of one or two parameters (`id:v1,v2[;id2:w1,w2]`); null closes. Resolves once every tile is drawn. */
  sweep(spec: string | null): Promise<SweepResult | null>;
  /** The pixel inspector: every value the shader computes at canvas CSS pixel (x, y), read back from the GPU, with the CPU mirror's beside it (README, "Pixel inspector"). */
  inspect(x: number, y: number): Promise<Inspection>;
  /** Replaces the bump's fractal by the GLSL function `float height(vec3 p) { … }` (null: the built-in); resolves once drawn. */
  setHeight(source: string | null): Promise<HeightResult>;
  /** The live height function's source on screen, or null for the built-in. */
  height(): string | null;
  /**
   * The noise lab's series (README, "Noise lab") for the current parameters along the lab's line
   * (the scanline under the pointer, a line drawn on the model or on the lab's map, else through
   * the model centre along x), whether the lab is open or not. Available once `ready` has resolved.
   */
  lab(): CurrentLabSeries;
  /**
   * Sets the lab's line: `{ scanline: y, x? }` (a canvas row, CSS px; x: the pointer on it),
   * `{ from: [x, y], to: [x, y] }` (a line drawn on the canvas), `{ a, b }` (normalised model space),
   * or null (the default). Returns lab() for it. Available once `ready` has resolved.
   */
  setLabLine(line: unknown): CurrentLabSeries;
}

export function createApi(app: App, store: ParamStore, session: Session, ready: Promise<void>, comparisons: () => Promise<Comparisons>, labLine = new LabLineState()): PatinaApi {
  // The lab's maths (the CPU noise mirror) stays out of first paint: loaded beside the first model.
  let lab: typeof import('./lab/current-series') | null = null;
  const labLoaded = import('./lab/current-series').then((m) => void (lab = m));
  return {
    ready: Promise.all([ready, labLoaded]).then(() => {}),
    get: () => store.get(),
    set: (partial) => store.setFromInput(partial), // the console can send anything: checked at run time
    models: () => session.models.map((m) => ({ ...m })),
    async load(source) {
      if (typeof source === 'string') return session.load(source);
      const files = source.length && source[0] instanceof File ? await filesFromFileList(source as File[]) : (source as InputFile[]);
      return session.load(files);
    },
    preset: (id) => session.applyPreset(id),
    camera(pose) {
      if (pose !== undefined) session.setCamera(pose);
      return session.camera();
    },
    screenshot: (options) => app.screenshot(options?.scale ?? 1),
    info() {
      const b = app.modelBounds;
      return { ...app.info(), bounds: b ? { center: [b.center[0], b.center[1], b.center[2]], radius: b.radius } : null };
    },
    exportShader: () => session.exportShader(),
    exportGlb: async (options) => (await app.exportGlb({ size: options?.size, signal: options?.signal, onProgress: options?.onProgress })).blob,
    time(seconds) {
      if (seconds !== undefined) {
        store.set({ play: false });
        app.setTime(seconds);
      }
      return app.time;
    },
    locateVertex: (primitive, vertex) => app.locateVertex(primitive, vertex),
    compare: async (spec) => (await comparisons()).compare(spec),
    sweep: async (spec) => (await comparisons()).sweep(spec),
    async inspect(x, y) {
      const { inspectAt } = await import('./inspect/inspect');
      return inspectAt(app, store.get(), x, y);
    },
    setHeight: (source) => session.setHeight(source),
    height: () => session.height,
    lab() {
      if (!lab) throw new Error('patina.lab() is available once patina.ready has resolved');
      return lab.currentLabSeries(app, store, session, labLine);
    },
    setLabLine(line) {
      if (!lab) throw new Error('patina.setLabLine() is available once patina.ready has resolved');
      labLine.set(lab.parseLabLine(line));
      return lab.currentLabSeries(app, store, session, labLine);
    },
  };
}
