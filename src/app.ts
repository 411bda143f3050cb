// The app core: owns the canvas and its GL context, the frame loop (render on demand), resize,
// context loss and restore, the current model, and off-screen screenshots. No UI here: the UI
// and the embed API drive it through the store and the methods below.

import { createContext, rendererName } from './gl/context';
import { Renderer, type Frame } from './render/renderer';
import { WATER_CAMERA_HOME, WaterScene } from './render/water-scene';
import { Environment } from './render/environment/environment';
import { Floor } from './render/floor/floor';
import { NoiseVolume, type NoiseVolumeInfo } from './render/noise-volume/noise-volume';
import type { Defines } from './render/program-cache';
import { GpuModel, decodeImages } from './render/gpu-model';
import { OrbitCamera } from './scene/camera';
import { OrbitControls } from './scene/orbit';
import { homeCamera } from './scene/framing';
import { isAnimated } from './params/animation';
import { ParamStore } from './params/store';
import { num, type Params } from './params/schema';
import { ModelError, type Asset } from './gltf/asset';
import { loadModel, type ModelFiles, type ModelSource } from './gltf/load';
import { readPixelsToPng, renderToImageData } from './render/screenshot';
import type { InspectPixels } from './inspect/read-back';
import { mat4 } from 'gl-matrix';
import { ModelMaskData } from './render/model-mask-data';
import type { MeshMaskStatus } from './render/mesh-masks';
import type { ExportedMaterial, ExportResult } from './export/glb-export';
import { userHeightDefines, userHeightErrors } from './render/user-height';
import { LIGHT_VIEW_DEBUG_VIEWS } from './render/lazy-shader-files';
import { checkHeightSource, type HeightResult } from './params/height-source';

export type AppState = 'loading' | 'ready' | 'error';

function loadDeformModule(file: string): Promise<typeof import('./render/deform/deform-kit')> {
  return import('./render/deform/deform-kit').catch((e: unknown) => {
    throw new ModelError(file, `could not be shown: the animation runtime failed to download (${e instanceof Error ? e.message : String(e)})`, 'FETCH');
  });
}

/** Bundled models (models/…) are known valid; everything else gets the validator's report. */
function isUserModel(source: ModelSource): boolean {
  return typeof source !== 'string' || !/^(\.\/)?models\/[\w-]+\.glb$/.test(source);
}

export interface AppInfo {
  renderer: string;
  triangles: number;
  drawCalls: number;
  width: number;
  height: number;
  lastError: string | null;
  warnings: string[];
  model: string | null;
  framesDrawn: number;
  programs: number;
  contextLost: boolean;
  /** Milliseconds the environment light's last build took (null: none built). */
  environmentBuildMs: number | null;
  /** Milliseconds the floor's last contact-shadow bake took (null: none baked). */
  floorBakeMs: number | null;
  /** The model's glTF animation: its clips, the one playing and where in it; null when nothing in the model moves. */
  animation: AnimationInfo | null;
  /** Point and line sets drawn beside the triangles. */
  lineSets: number;
  /** The last worn-GLB export (exportGlb): its bytes, texture size, milliseconds and what each material got; null before one. */
  lastExport: ExportSummary | null;
  /** The fast noise's tiled volume (cells per side, texels per side, bytes, bake ms); null until noiseQuality=fast first draws. */
  noiseVolume: NoiseVolumeInfo | null;
  /** The model's per-vertex ambient occlusion, fraction of its directions done (0 without a model). */
  aoProgress: number;
  /** Milliseconds from the model (or the restored context) being ready to its AO being done; null until done. */
  aoMs: number | null;
  /** The placement masks' mesh analysis: state, progress, analysisMs, error. */
  masks: Readonly<MeshMaskStatus>;
  /** Work still under way: a frame scheduled, a model loading, the validator checking one, the mask analysis running or the AO refining. Tests wait for false. */
  pending: boolean;
}

export interface ExportSummary {
  bytes: number;
  size: number;
  ms: number;
  materials: ExportedMaterial[];
  warnings: string[];
}

export interface AnimationInfo {
  clips: { name: string; duration: number }[];
  /** Index of the clip shown, or null for the rest pose. */
  clip: number | null;
  /** Seconds into that clip (wrapped when it loops). */
  clipTime: number;
  /** Whether frames are being drawn for it now. */
  playing: boolean;
  /** Primitives that move (skinned, morphing or on an animated node), skins, and morph targets of the most-morphed primitive. */
  movingPrimitives: number;
  skins: number;
  morphTargets: number;
}

/** The split view (src/compare): side A, the store's parameters, left of `at`; side B right of it. */
export interface SplitFrame {
  /** Side B's parameters. */
  params: Readonly<Params>;
  /** The divider, a fraction of the canvas width from its left edge. */
  at: number;
}

export interface AppOptions {
  antialias: boolean;
  maxPixelRatio: number;
  zoom: boolean;
  /** Fixed drawing-buffer size (benchmark, tests); otherwise the canvas' CSS size × DPR. */
  fixedSize?: { width: number; height: number };
  onState?: (state: AppState, detail?: string) => void;
  onProgress?: (fraction: number, label: string) => void;
  /** The placement masks' per-model work: a fraction and a label while it runs, null when it is done. */
  onMaskProgress?: (fraction: number | null, label: string) => void;
  onWarnings?: (warnings: string[]) => void;
  /** Transparent canvas (embed `bg=transparent`): the GL context gets an alpha channel and frames clear to transparent. */
  alpha?: boolean;
  /** Defines added to every mesh variant (the benchmark's presets). */
  extraDefines?: Defines;
  /** A shader variant failed to compile (message names file:line), or null once every variant compiles again. */
  onShaderError?: (message: string | null) => void;
  /** Called after every drawn frame with its CPU time in ms (fps monitor, camera → URL). */
  onFrame?: (cpuMs: number) => void;
  /** Whether to run the Khronos validator on this source after it is shown (not for bundled models). */
  validate?: (source: ModelSource) => boolean;
}

export class App {
  readonly camera = new OrbitCamera();
  readonly gl: WebGL2RenderingContext;
  private renderer: Renderer;
  private controls: OrbitControls;
  private gpuModel: GpuModel | null = null;
  /** The placement masks' per-model data (mesh analysis, vertex AO), computed when first drawn. */
  private maskData: ModelMaskData;
  private images: (ImageBitmap | null)[] = [];
  private asset: Asset | null = null;
  /** The loaded model's files as read (the GLB export reads them again). */
  private files: ModelFiles | null = null;
  /** The export under way, if any (one at a time). */
  private exporting: Promise<unknown> | null = null;
  /** The last worn-GLB export's report (info().lastExport). */
  private lastExport: ExportSummary | null = null;
  private scheduled = 0;
  /** Whether the next animation frame draws the scene (requestRender), or only refines the AO. */
  private drawWanted = false;
  private visible = true;
  private onScreen = true;
  private lost = false;
  private lastTime = 0;
  private loadQueue: Promise<unknown> = Promise.resolve();
  /** Loads and validator runs still under way (info().pending). */
  private busy = 0;
  private disposers: (() => void)[] = [];
  private stats = { drawCalls: 0, triangles: 0 };
  private shaderError: string | null = null;
  /** The water study's scene (grid, height pass), created when the study is first shown. */
  private water: WaterScene | null = null;
  /** The environment light, created when an environment is first asked for; rebuilt from the parameters after context loss. */
  private environment: Environment | null = null;
  /** A second environment for renders with other parameters (split view's side B, sweep tiles), so the two do not rebuild each other's. */
  private otherEnvironment: Environment | null = null;
  /** The split view, while one is shown: every frame and screenshot draws both sides. */
  private split: SplitFrame | null = null;
  /** Called after every frame drawn to the canvas (the split view's heat map). */
  private drawnListeners = new Set<() => void>();
  /** The floor and the model's contact shadow, created when the floor is first shown; baked again after context loss. */
  private floor: Floor | null = null;
  /** The fast noise's volume, created when noiseQuality=fast first draws; baked again after context loss. */
  private noiseVolume: NoiseVolume | null = null;
  /** The live height function's source in place of the bump's fractal (null: the built-in); only a source that compiled. */
  private userHeight: string | null = null;
  /** The lighting teaching views' GLSL (a lazy chunk), loading or loaded; see ensureShaders. */
  private lightViewShaders: Promise<void> | null = null;
  private lightViewsReady = false;
  /** The animation runtime's lazy chunk, once a model with a rig needed it. */
  private deformModule: typeof import('./render/deform/deform-kit') | null = null;
  /** Seconds on the animation clock; advances only while something animates and play is on. */
  time = 0;
  framesDrawn = 0;
  lastError: string | null = null;
  /** Resolves after the next frame has been drawn (tests, screenshots, load()). */
  private frameWaiters: (() => void)[] = [];
  /** CSS pixels of the canvas covered by the UI on each side (setViewInsets). */
  private viewInsets = { left: 0, right: 0, top: 0, bottom: 0 };
  private insetSources = new Map<string, { left: number; right: number; top: number; bottom: number }>();

  constructor(
    readonly canvas: HTMLCanvasElement,
    readonly store: ParamStore,
    private options: AppOptions,
  ) {
    this.gl = createContext(canvas, { antialias: options.antialias, alpha: options.alpha ?? false });
    this.renderer = new Renderer(this.gl, { extraDefines: options.extraDefines });
    this.maskData = new ModelMaskData(this.gl, {
      programs: () => this.renderer.programs,
      onChange: () => {
        this.reportMaskProgress();
        this.requestRender();
      },
      warn: (message) => {
        this.asset?.warnings.push(message);
        this.options.onWarnings?.(this.warnings);
      },
    });
    this.controls = new OrbitControls(canvas, this.camera, { zoom: options.zoom, onChange: () => this.requestRender() });
    this.disposers.push(
      store.subscribe((changed) => {
        // The water study is a flat sheet: frame it from above; leaving it restores the model's framing.
        if (changed.has('study')) this.camera.setHome(this.cameraHome());
        // Play on a clip that does not loop and has finished starts it again from its beginning.
        if (changed.has('play') && store.peek().play) this.restartFinishedClip(store.peek());
        this.requestRender();
      }),
    );
    this.watchVisibility();
    this.watchSize();
    this.watchContext();
  }

  get modelName(): string | null {
    return this.asset?.name ?? null;
  }

  /** The model's bounding sphere in its file's units (what normalised model space divides away); null without a model. */
  get modelBounds(): Asset['bounds'] | null { return this.asset?.bounds ?? null; }

  get warnings(): string[] {
    return this.asset?.warnings ?? [];
  }

  /**
   * Loads a model; resolves once it is on screen. On failure the previous model stays, the
   * error is reported through onState('error') and the promise rejects with the same error.
   * Loads run one after another in call order.
   */
  load(source: ModelSource): Promise<void> {
    const run = async (): Promise<void> => {
      this.options.onState?.('loading');
      try {
        const { asset, files } = await loadModel(source, { onProgress: this.options.onProgress });
        const images = await decodeImages(asset);
        if (this.lost) throw new Error('the WebGL context is lost; the model will be shown when it is restored');
        if (asset.rig) this.deformModule ??= await loadDeformModule(asset.name);
        if (this.lost) throw new Error('the WebGL context is lost; the model will be shown when it is restored');
        const next = this.gpuModelFor(asset, images);
        const params = this.store.peek();
        this.renderer.warmUp(next, params, this.environmentFor(params), null, this.noiseVolumeFor(params), this.userHeight);
        this.maskData.setModel(next, next.asset === this.gpuModel?.asset);
        this.gpuModel?.dispose();
        this.gpuModel = next;
        this.asset = asset;
        this.files = files;
        this.images = images;
        this.lastError = null;
        this.camera.setHome(this.cameraHome());
        // A clip index from the last model that this one does not have: play this one's first.
        const clips = next.motion?.clips.length ?? 0;
        if (clips && num(params, 'animationClip') >= clips) this.store.set({ animationClip: 0 });
        await this.nextFrame();
        this.options.onWarnings?.(asset.warnings);
        this.options.onState?.('ready');
        if ((this.options.validate ?? isUserModel)(source)) void this.reportValidator(files, asset);
      } catch (e) {
        const message = e instanceof Error ? e.message : String(e);
        this.lastError = message;
        this.options.onState?.('error', message);
        this.requestRender();
        throw e;
      }
    };
    this.busy++;
    const p = this.loadQueue.then(run, run);
    this.loadQueue = p.catch(() => undefined);
    void this.loadQueue.then(() => this.busy--);
    return p;
  }

  /**
   * The Khronos validator's findings, shown as warnings once it has run (lazily loaded, in the
   * background: the model is already on screen).
   */
  private async reportValidator(files: ModelFiles, asset: Asset): Promise<void> {
    this.busy++;
    try {
      const { validatorWarnings } = await import('./gltf/validator-report');
      const found = await validatorWarnings(files);
      if (!found.length || this.asset !== asset) return;
      asset.warnings.push(...found);
      this.options.onWarnings?.(asset.warnings);
    } catch (e) {
      if (this.asset !== asset) return;
      asset.warnings.push(`the glTF validator could not check this file (${e instanceof Error ? e.message : String(e)})`);
      this.options.onWarnings?.(asset.warnings);
    } finally {
      this.busy--;
    }
  }

  requestRender(): void {
    this.drawWanted = true;
    this.schedule();
  }

  /** Asks for an animation frame: a draw (requestRender) or an AO slice. */
  private schedule(): void {
    if (this.scheduled || this.lost) return;
    if (!this.visible || !this.onScreen) return; // resumed by the visibility watchers
    this.scheduled = requestAnimationFrame((t) => this.frame(t));
  }

  /**
   * Waits until the placement masks' data the parameters draw is there (analysis applied, AO
   * done), so a screenshot shows the finished picture; gives up after a minute (a hidden page
   * gets no animation frames to refine in).
   */
  private async settleMaskData(): Promise<void> {
    this.maskData.need(this.store.peek());
    const until = performance.now() + 60_000;
    while (this.maskData.busy && !this.lost && performance.now() < until) {
      this.schedule(); // the AO refines in animation frames
      await new Promise((resolve) => setTimeout(resolve, 20));
      this.maskData.need(this.store.peek()); // the AO starts once the analysis is applied
    }
  }

  /** Tells the page how far the mask analysis or the AO is (null once neither runs). */
  private reportMaskProgress(): void {
    const report = this.options.onMaskProgress;
    if (!report) return;
    const { masks, aoProgress } = this.maskData.info();
    const ao = this.maskData.vertexAo;
    if (masks.state === 'analysing') report(masks.progress, 'Analysing the geometry for the placement masks');
    else if (ao && !ao.done) report(aoProgress, 'Ambient occlusion for the placement masks');
    else report(null, '');
  }

  /** Resolves after the next drawn frame (forces one). */
  nextFrame(): Promise<void> {
    return new Promise((resolve) => {
      this.frameWaiters.push(resolve);
      if (!this.visible || !this.onScreen) this.drawNow();
      else this.requestRender();
    });
  }

  private frame(time: number): void {
    this.scheduled = 0;
    // The AO refines in its own ticks; the scene is redrawn only when asked for, and once the
    // AO is done (so a refining page costs the AO slices, not a full frame each).
    const ao = this.maskData.vertexAo;
    const wasRefining = ao !== null && !ao.done;
    const refining = this.maskData.refine();
    if (wasRefining) this.reportMaskProgress();
    if (!this.drawWanted && !(wasRefining && !refining)) {
      if (refining) this.schedule();
      return;
    }
    this.drawWanted = false;
    const dt = this.lastTime ? Math.min(0.1, (time - this.lastTime) / 1000) : 0;
    this.lastTime = time;
    const params = this.store.peek();
    const spin = num(params, 'autorotate');
    const animated = isAnimated(params) || this.clipPlays(params);
    if (spin !== 0 && dt > 0) this.camera.rotate(spin * dt, 0);
    if (animated) this.time += dt * num(params, 'timeSpeed');
    this.drawNow();
    if (spin !== 0 || animated) this.requestRender();
    else {
      this.lastTime = 0;
      // Still refining, or the frame just drawn asked for an AO (ModelMaskData.need).
      if (this.maskData.vertexAo && !this.maskData.vertexAo.done) this.schedule();
    }
  }

  /**
   * Loads the lazy GLSL that `params` draws with (the lighting teaching views: debugView brdf-d …
   * light-contribution), so a frame never compiles without it. Null when nothing is left to load.
   */
  ensureShaders(params: Readonly<Params>): Promise<void> | null {
    if (this.lightViewsReady || !LIGHT_VIEW_DEBUG_VIEWS.has(String(params.debugView))) return null;
    if (!this.lightViewShaders) {
      this.busy++;
      this.lightViewShaders = import('./render/light-view-shaders').then(
        () => undefined,
        (e: unknown) => console.error('the lighting views could not be loaded', e), // the frame then reports the #error
      ).finally(() => {
        this.lightViewsReady = true;
        this.busy--;
        this.requestRender();
      });
    }
    return this.lightViewShaders;
  }

  /** Whether a frame of the store's (and the split's) parameters would wait for lazy GLSL (ensureShaders). */
  private awaitsShaders(): boolean {
    if (this.lightViewsReady) return false;
    const sides = this.split ? [this.store.peek(), this.split.params] : [this.store.peek()];
    for (const side of sides) void this.ensureShaders(side);
    return this.lightViewShaders !== null && !this.lightViewsReady;
  }

  /** Draws one frame synchronously into the canvas (or none yet while its lazy GLSL loads: it redraws then). */
  drawNow(): void {
    if (this.lost || this.awaitsShaders()) return;
    const t0 = performance.now();
    this.resize();
    const stats = this.drawScene(this.canvas.width, this.canvas.height);
    this.stats = stats;
    this.reportShaderError(stats.shaderError);
    this.framesDrawn++;
    this.options.onFrame?.(performance.now() - t0);
    const waiters = this.frameWaiters;
    this.frameWaiters = [];
    for (const w of waiters) w();
    for (const l of this.drawnListeners) l();
  }

  /** The whole frame, or under a split view side A left of the divider and side B right of it (same camera, one viewport). */
  private drawScene(width: number, height: number): ReturnType<Renderer['render']> {
    const split = this.split;
    if (!split) return this.renderer.render(this.frameDescription(width, height));
    const x = Math.round(Math.min(1, Math.max(0, split.at)) * width);
    const a = this.renderer.render({ ...this.frameDescription(width, height), scissor: [0, 0, x, height] });
    const b = this.renderer.render({ ...this.frameDescription(width, height, split.params, 'other'), scissor: [x, 0, width - x, height] });
    return { drawCalls: a.drawCalls + b.drawCalls, triangles: a.triangles + b.triangles, shaderError: a.shaderError ?? b.shaderError };
  }

  /** Shows a split view (side B's parameters and the divider), or the single view again (null). Redraws. */
  setSplit(split: SplitFrame | null): void {
    this.split = split ? { params: split.params, at: split.at } : null;
    this.requestRender();
  }

  /** Calls `listener` after every frame drawn to the canvas; returns the unsubscribe. */
  onDrawn(listener: () => void): () => void {
    this.drawnListeners.add(listener);
    return () => this.drawnListeners.delete(listener);
  }

  /**
   * One render with `params` instead of the store's, off-screen at `width` × `height` with the
   * current model, camera and clock, read back (top row first). `insets: false` frames the model in
   * the whole image instead of the part the panel leaves free (sweep tiles).
   */
  renderImage(params: Readonly<Params>, width: number, height: number, options: { insets?: boolean } = {}): ImageData {
    if (this.lost) throw new Error('the WebGL context is lost');
    return renderToImageData(this.gl, width, height, (w, h) => {
      this.renderer.render(this.frameDescription(w, h, params, 'other', options.insets ?? true));
    });
  }

  /** CSS pixels of the canvas the UI covers on each side (setViewInsets). */
  get insets(): Readonly<{ left: number; right: number; top: number; bottom: number }> {
    return { ...this.viewInsets };
  }

  /**
   * CSS pixels of the canvas the UI covers on each side (the panel on a desktop, the noise lab on
   * the left): the model is framed in the rest. Each `source` sets its own; the covered size of a
   * side is the largest any source gives. Omitted sides are 0. Redraws when it changes.
   */
  setViewInsets(insets: { left?: number; right?: number; top?: number; bottom?: number }, source = 'panel'): void {
    const px = (v: number | undefined): number => (typeof v === 'number' && Number.isFinite(v) && v > 0 ? v : 0);
    this.insetSources.set(source, { left: px(insets.left), right: px(insets.right), top: px(insets.top), bottom: px(insets.bottom) });
    const next = { left: 0, right: 0, top: 0, bottom: 0 };
    for (const one of this.insetSources.values()) for (const side of ['left', 'right', 'top', 'bottom'] as const) next[side] = Math.max(next[side], one[side]);
    const now = this.viewInsets;
    if (next.left === now.left && next.right === now.right && next.top === now.top && next.bottom === now.bottom) return;
    this.viewInsets = next;
    this.requestRender();
  }

  /** The live height function on screen (null: the built-in fractal). */
  get heightSource(): string | null {
    return this.userHeight;
  }

  /**
   * Replaces the bump's fractal by the live height function `source` (null: back to the
   * built-in). A source that fails its checks or does not compile changes nothing (the last good
   * picture stays) and comes back as errors at its own lines; resolves once the result is drawn.
   */
  async setHeight(source: string | null): Promise<HeightResult> {
    if (source !== null) {
      const errors = checkHeightSource(source);
      if (errors.length) return { ok: false, errors };
      await import('./render/user-height-shaders'); // the scope it compiles in: a lazy chunk
      const params = this.store.peek();
      const failed = this.lost ? null : this.renderer.checkUserHeight(source, this.gpuModel, params, this.environmentFor(params), this.noiseVolumeFor(params));
      if (failed) {
        this.evictOldHeights();
        return { ok: false, errors: userHeightErrors(failed) };
      }
    }
    this.userHeight = source;
    this.evictOldHeights();
    await this.nextFrame();
    return { ok: true, errors: [] };
  }

  /** Deletes the programs of height sources that are not live (tried and failed, or replaced): the cache stays bounded while one edits. */
  private evictOldHeights(): void {
    if (!this.lost) this.renderer.programs.evictUserHeights(userHeightDefines(this.userHeight).USER_HEIGHT ?? null);
  }

  /** Freezes the clock at `seconds` (the ?t= of shared links and tests) and redraws. */
  setTime(seconds: number): void {
    this.time = seconds;
    this.requestRender();
  }

  private animationInfo(): AnimationInfo | null {
    const model = this.gpuModel;
    if (!model?.motion) return null;
    const params = this.store.peek();
    const clip = this.clipFor(params);
    const moving = model.primitives.filter((p) => p.deform);
    return {
      clips: this.clips(),
      clip: clip ? clip.index : null,
      clipTime: clip ? this.clipTime(params, clip.duration) : 0,
      playing: this.clipPlays(params),
      movingPrimitives: moving.length,
      skins: model.motion.rig.skins.length,
      morphTargets: Math.max(0, ...moving.map((p) => p.deform!.desc.targets.length)),
    };
  }

  /**
   * Where vertex `vertex` of triangle primitive `primitive` is now: canvas CSS pixels, its posed
   * position and its rest position (normalised model space, where the noise reads it). Null
   * for a primitive or vertex that does not exist.
   */
  locateVertex(primitive: number, vertex: number): { x: number; y: number; position: [number, number, number]; rest: [number, number, number] } | null {
    const prim = this.gpuModel?.primitives[primitive];
    const src = prim?.source;
    if (!prim || !src || !Number.isInteger(vertex) || vertex < 0 || vertex >= src.positions.length / 3) return null;
    const rest: [number, number, number] = [src.positions[vertex * 3], src.positions[vertex * 3 + 1], src.positions[vertex * 3 + 2]];
    let position = rest;
    const motion = this.gpuModel!.motion;
    const d = prim.deform?.desc;
    if (d && motion) {
      this.poseModel(this.store.peek());
      position = motion.deformedPosition(d, vertex);
    }
    const view = mat4.create();
    const projection = mat4.create();
    this.camera.view(view);
    this.camera.projection(this.canvas.width / Math.max(1, this.canvas.height), projection);
    const m = mat4.multiply(mat4.create(), projection, view);
    const [px, py, pz] = position;
    // Clip coordinates x, y, w of the point (gl-matrix's vec4 would add its whole module to first paint).
    const clip = [m[0] * px + m[4] * py + m[8] * pz + m[12], m[1] * px + m[5] * py + m[9] * pz + m[13], 0, m[3] * px + m[7] * py + m[11] * pz + m[15]];
    const w = this.canvas.clientWidth || this.canvas.width;
    const h = this.canvas.clientHeight || this.canvas.height;
    return { x: (clip[0] / clip[3] * 0.5 + 0.5) * w, y: (0.5 - (clip[1] / clip[3]) * 0.5) * h, position, rest };
  }

  /** Poses an animated model at the clock's time (its clip, wrapped or held at the end). */
  private poseModel(params: Readonly<Params>): void {
    const motion = this.gpuModel?.motion;
    if (!motion) return;
    const clip = this.clipFor(params);
    motion.setTime(clip ? clip.index : -1, clip ? this.clipTime(params, clip.duration) : 0);
  }

  /** Uploads an asset; an animated one gets the animation runtime (loaded with it, see load()). */
  private gpuModelFor(asset: Asset, images: (ImageBitmap | null)[]): GpuModel {
    const kit = asset.rig && this.deformModule ? this.deformModule.createDeformKit(this.gl, asset.rig) : null;
    return new GpuModel(this.gl, asset, images, kit);
  }

  /** The model's animation clips (empty when it has none). */
  clips(): { name: string; duration: number }[] {
    return (this.gpuModel?.motion?.clips ?? []).map((c) => ({ name: c.name, duration: c.duration }));
  }

  /** The model's animation clip under these parameters, or null (none in the file, or −1: the rest pose). */
  clipFor(params: Readonly<Params>): { index: number; name: string; duration: number } | null {
    const clips = this.gpuModel?.motion?.clips ?? [];
    const index = num(params, 'animationClip');
    const clip = clips[index];
    return clip ? { index, name: clip.name, duration: clip.duration } : null;
  }

  /** Seconds into the clip at the clock's time: wrapped into (0, duration] when it loops, held at its end when not. */
  clipTime(params: Readonly<Params>, duration: number): number {
    if (duration <= 0) return 0;
    if (params.animationLoop) {
      const t = ((this.time % duration) + duration) % duration;
      // A whole number of loops shows the last frame, not the first: t = duration is the clip's end.
      return t === 0 && this.time > 0 ? duration : t;
    }
    return Math.min(Math.max(this.time, 0), duration);
  }

  /** A clip that does not loop and has played to its end goes back to its start (Play again). */
  restartFinishedClip(params: Readonly<Params>): void {
    const clip = params.animationLoop ? null : this.clipFor(params);
    if (clip && this.time >= clip.duration) this.setTime(0);
  }

  /** Whether the model's animation needs frames: playing, and looping or not yet at its end. */
  clipPlays(params: Readonly<Params>): boolean {
    if (!params.play || num(params, 'timeSpeed') === 0 || params.study === 'water') return false;
    const clip = this.clipFor(params);
    return !!clip && clip.duration > 0 && (params.animationLoop || this.time < clip.duration);
  }

  /** The frame to draw now: the renderer keeps no scene state of its own. */
  private frameDescription(width: number, height: number, params: Readonly<Params> = this.store.peek(), slot: 'main' | 'other' = 'main', insets = true): Frame {
    // Insets as fractions of the canvas' CSS size: a screenshot at any scale frames alike.
    const { left, right, top, bottom } = insets ? this.viewInsets : { left: 0, right: 0, top: 0, bottom: 0 };
    const cssW = this.canvas.clientWidth || 1;
    const cssH = this.canvas.clientHeight || 1;
    this.camera.setInsets({ left: left / cssW, right: right / cssW, top: top / cssH, bottom: bottom / cssH });
    let scene = null;
    if (params.study === 'water') scene = this.water ??= new WaterScene(this.gl, this.renderer.programs);
    const environment = this.environmentFor(params, slot);
    const floor = params.floor ? (this.floor ??= new Floor(this.gl, this.renderer.programs)) : null;
    this.maskData.need(params);
    const noiseVolume = this.noiseVolumeFor(params);
    this.poseModel(params);
    return { model: this.gpuModel, vertexAo: this.maskData.vertexAo, noiseVolume, camera: this.camera, params, time: this.time, scene, environment, floor, userHeight: this.userHeight, transparent: this.options.alpha ?? false, width, height };
  }

  private noiseVolumeFor(params: Readonly<Params>): NoiseVolume | null {
    if (params.noiseQuality === 'exact') return null;
    return (this.noiseVolume ??= new NoiseVolume(this.gl, this.renderer.programs));
  }

  private environmentFor(params: Readonly<Params>, slot: 'main' | 'other' = 'main'): Environment | null {
    if (params.environment === 'none') return null;
    // The other renders share the main environment when they ask for the same one (no second build).
    if (slot === 'other' && params.environment !== this.store.peek().environment) {
      return (this.otherEnvironment ??= new Environment(this.gl, this.renderer.programs));
    }
    return (this.environment ??= new Environment(this.gl, this.renderer.programs));
  }

  /** The camera home: the water study frames its sheet, anything else frames the model. */
  private cameraHome(): Parameters<OrbitCamera['setHome']>[0] {
    if (this.store.peek().study === 'water') return WATER_CAMERA_HOME;
    return this.asset ? homeCamera(this.asset) : {};
  }

  private reportShaderError(message: string | null): void {
    if (message === this.shaderError) return;
    this.shaderError = message;
    this.options.onShaderError?.(message);
  }

  /** PNG of the current view rendered off-screen at `scale` × the canvas size. */
  async screenshot(scale = 1): Promise<Blob> {
    await this.settleMaskData();
    await this.ensureShaders(this.store.peek());
    if (this.split) await this.ensureShaders(this.split.params);
    const w = Math.round(this.canvas.width * scale);
    const h = Math.round(this.canvas.height * scale);
    return readPixelsToPng(this.gl, w, h, (width, height) => {
      this.drawScene(width, height);
    });
  }

  /**
   * The loaded model as a GLB whose textures carry every enabled layer (src/export/glb-export.ts,
   * a lazy chunk): the masks' data is finished first, then each material is baked at `size` px.
   * One export at a time; the page keeps drawing between its steps.
   */
  async exportGlb(options: { size?: number; signal?: AbortSignal; onProgress?: (fraction: number, label: string) => void } = {}): Promise<ExportResult> {
    if (this.exporting) throw new Error('an export is already under way');
    if (!this.gpuModel || !this.asset || !this.files) throw new Error('no model is loaded');
    if (this.lost) throw new Error('the WebGL context is lost');
    const run = async (): Promise<ExportResult> => {
      await this.settleMaskData();
      const module = await import('./export/glb-export').catch((e: unknown) => {
        throw new Error(`the exporter failed to download (${e instanceof Error ? e.message : String(e)})`);
      });
      const model = this.gpuModel;
      if (!model || !this.asset || !this.files) throw new Error('no model is loaded');
      const params = this.store.peek();
      const result = await module.exportGlb(
        { gl: this.gl, renderer: this.renderer, model, asset: this.asset, files: this.files, params, time: this.time, vertexAo: this.maskData.vertexAo, noiseVolume: this.noiseVolumeFor(params), userHeight: this.userHeight },
        options,
      );
      this.lastExport = { bytes: result.blob.size, size: result.size, ms: Math.round(result.ms), materials: result.materials, warnings: result.warnings };
      return result;
    };
    this.busy++;
    const p = run();
    this.exporting = p;
    try {
      return await p;
    } finally {
      this.exporting = null;
      this.busy--;
      this.requestRender(); // the bake used the GL state
    }
  }

  /**
   * The pixel inspector's float read-back around canvas CSS pixel (x, y): the frame drawn again
   * with INSPECT into a 3×3 block (src/inspect/read-back.ts, a lazy chunk); null while the
   * context is lost or there is nothing drawn. `top` is the device pixel's row from the top.
   */
  async inspectPixels(x: number, y: number): Promise<{ read: InspectPixels; top: number } | null> {
    await this.settleMaskData();
    if (this.lost || !this.gpuModel) return null;
    const { readInspectPixels } = await import('./inspect/read-back');
    const { width, height } = this.canvas;
    const px = Math.floor((x * width) / (this.canvas.clientWidth || width));
    const top = Math.floor((y * height) / (this.canvas.clientHeight || height));
    const blended = this.gpuModel.primitives.some((prim) => prim.material.desc.alphaMode === 'BLEND');
    const read = readInspectPixels(this.gl, this.renderer, this.frameDescription(width, height), px, height - 1 - top, blended);
    return { read, top };
  }

  /**
   * Calls `read` with the GL context, the renderer and the description of the frame on screen
   * (device pixels), for synchronous read-back passes (the noise lab samples its line on the model
   * with src/inspect/region-read.ts); null while the context is lost or no model is drawn.
   */
  withCurrentFrame<T>(read: (gl: WebGL2RenderingContext, renderer: Renderer, frame: Frame) => T): T | null {
    if (this.lost || !this.gpuModel) return null;
    return read(this.gl, this.renderer, this.frameDescription(this.canvas.width, this.canvas.height));
  }

  info(): AppInfo {
    return {
      renderer: this.lost ? 'context lost' : rendererName(this.gl),
      triangles: this.stats.triangles,
      drawCalls: this.stats.drawCalls,
      width: this.canvas.width,
      height: this.canvas.height,
      lastError: this.lastError ?? this.shaderError,
      warnings: [...this.warnings],
      model: this.modelName,
      framesDrawn: this.framesDrawn,
      programs: this.renderer.programs.size,
      contextLost: this.lost,
      environmentBuildMs: this.environment?.buildMs ?? null,
      floorBakeMs: this.floor?.bakeMs ?? null,
      noiseVolume: this.noiseVolume?.info ?? null,
      animation: this.animationInfo(),
      lineSets: this.gpuModel?.lines.length ?? 0,
      lastExport: this.lastExport,
      ...this.maskData.info(),
      pending: this.scheduled !== 0 || this.busy > 0 || this.maskData.busy,
    };
  }

  private resize(): void {
    const fixed = this.options.fixedSize;
    let w: number;
    let h: number;
    if (fixed) {
      w = fixed.width;
      h = fixed.height;
    } else {
      const dpr = Math.min(window.devicePixelRatio || 1, this.options.maxPixelRatio);
      w = Math.max(1, Math.round(this.canvas.clientWidth * dpr));
      h = Math.max(1, Math.round(this.canvas.clientHeight * dpr));
    }
    if (this.canvas.width !== w) this.canvas.width = w;
    if (this.canvas.height !== h) this.canvas.height = h;
  }

  private watchSize(): void {
    if (typeof ResizeObserver === 'undefined') return;
    const ro = new ResizeObserver(() => this.requestRender());
    ro.observe(this.canvas);
    this.disposers.push(() => ro.disconnect());
  }

  /** Pause while the tab is hidden or the canvas is scrolled out of view (idle embeds). */
  private watchVisibility(): void {
    const onVisibility = (): void => {
      this.visible = document.visibilityState !== 'hidden';
      if (this.visible) this.requestRender();
    };
    document.addEventListener('visibilitychange', onVisibility);
    this.disposers.push(() => document.removeEventListener('visibilitychange', onVisibility));
    if (typeof IntersectionObserver !== 'undefined') {
      const io = new IntersectionObserver((entries) => {
        this.onScreen = entries[entries.length - 1].isIntersecting;
        if (this.onScreen) this.requestRender();
      });
      io.observe(this.canvas);
      this.disposers.push(() => io.disconnect());
    }
  }

  private watchContext(): void {
    const onLost = (e: Event): void => {
      e.preventDefault(); // allows the browser to restore the context
      this.lost = true;
      if (this.scheduled) cancelAnimationFrame(this.scheduled);
      this.scheduled = 0;
      this.gpuModel = null; // its GL handles died with the context
      this.maskData.contextLost();
      this.water = null;
      this.environment = null;
      this.otherEnvironment = null;
      this.floor = null;
      this.noiseVolume = null;
    };
    const onRestored = (): void => {
      this.lost = false;
      // Every GL object died with the context; the next frame's description rebuilds the rest.
      this.renderer = new Renderer(this.gl, { extraDefines: this.options.extraDefines });
      if (this.asset) {
        this.gpuModel = this.gpuModelFor(this.asset, this.images);
        this.maskData.setModel(this.gpuModel, true); // the analysis is cached; the AO is recomputed
      }
      this.requestRender();
    };
    this.canvas.addEventListener('webglcontextlost', onLost);
    this.canvas.addEventListener('webglcontextrestored', onRestored);
    this.disposers.push(() => {
      this.canvas.removeEventListener('webglcontextlost', onLost);
      this.canvas.removeEventListener('webglcontextrestored', onRestored);
    });
  }

  dispose(): void {
    if (this.scheduled) cancelAnimationFrame(this.scheduled);
    for (const d of this.disposers) d();
    this.controls.dispose();
    this.maskData.dispose();
    this.gpuModel?.dispose();
    this.water?.dispose();
    this.environment?.dispose();
    this.otherEnvironment?.dispose();
    this.floor?.dispose();
    this.noiseVolume?.dispose();
    this.renderer.dispose();
  }
}
