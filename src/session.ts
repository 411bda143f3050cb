// What the page is showing, beyond the parameters: which model (and whether it can be linked),
// which preset, where the camera is. The panel, the toolbar, the URL sync, settings files, the
// embed bridge and window.patina all go through here, so they agree.

import type { App } from './app';
import type { ParamStore } from './params/store';
import type { ParamId, Params } from './params/schema';
import { PRESET_BY_ID, presetParams } from './params/presets';
import { queryString, writeUrl, type ShareState } from './params/link';
import type { CameraPose } from './params/camera-pose';
import { EMBED_ONLY_KEYS } from './params/page-keys';
import type { InputFile } from './gltf/load';
import type { HeightResult } from './params/height-source';

export interface BundledModel {
  id: string;
  label: string;
  url: string;
}

export type SessionEvent =
  | { type: 'params'; changed: ReadonlySet<ParamId> }
  | { type: 'model'; ref: string | null; name: string | null }
  | { type: 'model-error'; message: string }
  | { type: 'preset'; id: string | null }
  | { type: 'camera' }
  | { type: 'height' };

export class Session {
  /** Bundled id or URL of the model on screen; null when it came from local files. */
  modelRef: string | null = null;
  presetId: string | null = null;
  private listeners = new Set<(e: SessionEvent) => void>();
  private lastCamera = '';

  constructor(
    readonly app: App,
    readonly store: ParamStore,
    readonly models: readonly BundledModel[],
    readonly defaultModel: string,
  ) {
    store.subscribe((changed) => this.emit({ type: 'params', changed }));
  }

  on(listener: (e: SessionEvent) => void): () => void {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  }

  private emit(e: SessionEvent): void {
    for (const l of [...this.listeners]) l(e);
  }

  resolveModel(ref: string): string {
    return this.models.find((m) => m.id === ref)?.url ?? ref;
  }

  /** Loads a bundled id, URL or local files; the last good model stays on failure. */
  async load(source: string | InputFile[]): Promise<void> {
    const ref = typeof source === 'string' ? source : null;
    try {
      await this.app.load(ref !== null ? this.resolveModel(ref) : (source as InputFile[]));
    } catch (e) {
      this.emit({ type: 'model-error', message: e instanceof Error ? e.message : String(e) });
      throw e;
    }
    this.modelRef = ref;
    this.emit({ type: 'model', ref, name: this.app.modelName });
  }

  /** Applies a preset on top of the defaults, and opens its model if it names another one. */
  async applyPreset(id: string): Promise<void> {
    const preset = PRESET_BY_ID.get(id);
    if (!preset) throw new Error(`unknown preset "${id}"`);
    this.store.set(presetParams(preset));
    this.setPreset(id);
    if (preset.model && preset.model !== this.modelRef) await this.load(preset.model);
  }

  setPreset(id: string | null): void {
    if (this.presetId === id) return;
    this.presetId = id;
    this.emit({ type: 'preset', id });
  }

  /** Restores defaults for the given ids (all when omitted; that also forgets the preset). */
  reset(ids?: readonly ParamId[]): void {
    this.store.reset(ids);
    if (!ids) this.setPreset(null);
  }

  /** The live height function on screen (null: the built-in fractal). */
  get height(): string | null {
    return this.app.heightSource;
  }

  /** Replaces the bump's fractal by a height function (null: the built-in); see App.setHeight. */
  async setHeight(source: string | null): Promise<HeightResult> {
    const result = await this.app.setHeight(source);
    if (result.ok) this.emit({ type: 'height' });
    return result;
  }

  camera(): CameraPose {
    const s = this.app.camera.state;
    return { yaw: s.yaw, pitch: s.pitch, distance: s.distance, target: [...s.target], fovY: s.fovY };
  }

  /** The camera, or null while it is at the model's home view. */
  cameraIfMoved(): CameraPose | null {
    return this.app.camera.equals(this.app.camera.home, 1e-4) ? null : this.camera();
  }

  setCamera(pose: Partial<CameraPose> | 'home'): void {
    if (pose === 'home') this.app.camera.reset();
    else this.app.camera.set(pose);
    this.app.requestRender();
    this.checkCamera();
  }

  /** Called after every frame: notices camera moves (orbit controls, auto-rotate). */
  checkCamera(): void {
    const s = this.app.camera.state;
    const key = `${s.yaw},${s.pitch},${s.distance},${s.fovY},${s.target.join(',')}`;
    if (key === this.lastCamera) return;
    this.lastCamera = key;
    this.emit({ type: 'camera' });
  }

  params(): Params {
    return this.store.get();
  }

  /** What the link carries; `params` instead of the store's (a sweep tile's link). */
  shareState(params: Readonly<Params> = this.store.peek()): ShareState {
    return { params, model: this.modelRef, camera: this.cameraIfMoved(), preset: this.presetId, height: this.app.heightSource };
  }

  /** The query for the current state (or with other `params`), keeping the page's other keys. */
  query(pageUrl: URL, options: { forFullApp?: boolean; params?: Readonly<Params> } = {}): string {
    const base = new URLSearchParams(pageUrl.search);
    if (options.forFullApp) for (const k of EMBED_ONLY_KEYS) base.delete(k);
    return queryString(writeUrl(base, this.shareState(options.params), { defaultModel: this.defaultModel }));
  }

  /** Absolute URL that reproduces the current picture (or the one with other `params`). */
  link(pageUrl: URL, options: { forFullApp?: boolean; params?: Readonly<Params> } = {}): string {
    return `${pageUrl.origin}${pageUrl.pathname}${this.query(pageUrl, options)}`;
  }

  /** Short name of the model for file names: the bundled id, or the file / URL's base name. */
  modelSlug(): string {
    const raw = this.modelRef ?? this.app.modelName ?? 'model';
    const base = raw.split(/[?#]/)[0].split('/').pop() || 'model';
    return slug(base.replace(/\.(glb|gltf)$/i, '')) || 'model';
  }

  /**
   * The current look as one GLSL chunk (the export module loads on first use, outside first
   * paint): noise field, layers and bump with the parameters' values, see src/export/shader-export.ts.
   */
  async exportShader(): Promise<string> {
    const { exportShader } = await import('./export/shader-export');
    return exportShader(this.store.get(), { model: this.modelRef ?? this.app.modelName, preset: this.presetId, bounds: this.app.modelBounds, userHeight: this.app.heightSource });
  }

  fileName(kind: 'png' | 'json' | 'glsl' | 'glb', scale = 1): string {
    const parts = ['patina', this.modelSlug()];
    if (this.presetId) parts.push(slug(this.presetId));
    const suffix = kind === 'png' && scale !== 1 ? `@${scale}x` : '';
    return `${parts.join('-')}${kind === 'json' ? '-settings' : ''}${suffix}.${kind}`; // glsl: patina-<model>-<preset>.glsl
  }
}

export function slug(text: string): string {
  return text.toLowerCase().replace(/[^a-z0-9_-]+/g, '-').replace(/^-+|-+$/g, '').slice(0, 60);
}
