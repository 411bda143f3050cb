// The split view (a lazy chunk): the same camera, two settings. Side A (the store's parameters) is
// drawn left of the divider, side B (a preset, or A with one change; params/compare-spec.ts) right
// of it, both by the app's renderer into the one canvas (App.setSplit: one viewport, a scissor per
// side). The divider is a slider: drag it, or focus it and use the arrow keys. The |A − B| toggle
// lays a heat map of the two full renders' difference over the view.

import './compare.css';
import type { App } from '../app';
import type { ParamStore } from '../params/store';
import { compareParams, type CompareSpec } from '../params/compare-spec';
import { differenceHeat, HEAT_GAIN } from './heat';

/** Arrow keys move the divider by this many percent; with Shift, by BIG_STEP. */
const STEP = 1;
const BIG_STEP = 10;

export interface SplitViewState {
  /** Labels of the two sides. */
  a: string;
  b: string;
  /** The divider, a fraction of the canvas width from its left edge. */
  divider: number;
  heat: boolean;
}

export class SplitView {
  private root: HTMLElement;
  private divider: HTMLElement;
  private labelB: HTMLElement;
  private heatButton: HTMLButtonElement;
  private heatCanvas: HTMLCanvasElement;
  private at: number;
  private heat = false;
  private offs: (() => void)[] = [];
  private heatQueued = 0;

  constructor(
    private app: App,
    private store: ParamStore,
    stage: HTMLElement,
    private spec: CompareSpec,
    options: { onClose: () => void },
  ) {
    this.at = this.defaultDivider();
    this.root = document.createElement('div');
    this.root.className = 'split-view';
    this.root.setAttribute('role', 'group');
    this.root.setAttribute('aria-label', 'Split view: two settings, the same camera');
    this.root.innerHTML = `
      <canvas class="split-heat" role="img" hidden></canvas>
      <span class="split-label split-label-a">A · current settings</span>
      <span class="split-label split-label-b"></span>
      <div class="split-divider" role="slider" tabindex="0" aria-orientation="horizontal"
        aria-label="Split position (A left, B right)" aria-valuemin="0" aria-valuemax="100"><span class="split-grip" aria-hidden="true"></span></div>
      <div class="split-tools">
        <button type="button" class="split-heat-toggle" aria-pressed="false" title="Show where and how much the two sides differ">|A − B|</button>
        <button type="button" class="split-close">Close split view</button>
      </div>`;
    this.divider = this.root.querySelector('.split-divider')!;
    this.labelB = this.root.querySelector('.split-label-b')!;
    this.heatButton = this.root.querySelector('.split-heat-toggle')!;
    this.heatCanvas = this.root.querySelector('.split-heat')!;
    this.heatCanvas.setAttribute('aria-label', `Heat map of |A − B|, ×${HEAT_GAIN}: dark where the sides agree, bright where they differ`);
    this.root.querySelector<HTMLButtonElement>('.split-close')!.addEventListener('click', options.onClose);
    this.heatButton.addEventListener('click', () => this.setHeat(!this.heat));
    this.watchDivider();
    stage.appendChild(this.root);
    this.offs.push(
      store.subscribe(() => this.apply()),
      app.onDrawn(() => this.queueHeat()),
    );
    this.setSpec(spec);
  }

  /** Middle of the part of the canvas the panel leaves free (the model is framed there). */
  private defaultDivider(): number {
    const w = this.app.canvas.clientWidth || 1;
    const { left, right } = this.app.insets;
    return Math.min(1, Math.max(0, (left + (w - left - right) / 2) / w));
  }

  setSpec(spec: CompareSpec): void {
    this.spec = spec;
    this.labelB.textContent = `B · ${spec.label}`;
    this.apply();
  }

  get state(): SplitViewState {
    return { a: 'current settings', b: this.spec.label, divider: this.at, heat: this.heat };
  }

  /** Moves the divider (fraction of the canvas width, clamped to 0–1). */
  setDivider(at: number): void {
    this.at = Math.min(1, Math.max(0, at));
    this.apply();
  }

  setHeat(on: boolean): void {
    this.heat = on;
    this.heatButton.setAttribute('aria-pressed', String(on));
    this.heatCanvas.hidden = !on;
    this.root.classList.toggle('heat', on);
    if (on) this.drawHeat();
  }

  /** Hands both sides to the app and places the divider and labels. */
  private apply(): void {
    const pct = Math.round(this.at * 1000) / 10;
    this.root.style.setProperty('--split', `${pct}%`);
    this.divider.setAttribute('aria-valuenow', String(pct));
    this.divider.setAttribute('aria-valuetext', `${pct} % from the left`);
    this.app.setSplit({ params: compareParams(this.spec, this.store.peek()), at: this.at });
  }

  private watchDivider(): void {
    const d = this.divider;
    const moveTo = (clientX: number): void => {
      const r = this.app.canvas.getBoundingClientRect();
      this.setDivider((clientX - r.left) / Math.max(1, r.width));
    };
    d.addEventListener('pointerdown', (e) => {
      d.setPointerCapture(e.pointerId);
      d.classList.add('dragging');
      e.preventDefault();
    });
    d.addEventListener('pointermove', (e) => {
      if (d.hasPointerCapture(e.pointerId)) moveTo(e.clientX);
    });
    const end = (e: PointerEvent): void => {
      if (d.hasPointerCapture(e.pointerId)) d.releasePointerCapture(e.pointerId);
      d.classList.remove('dragging');
    };
    d.addEventListener('pointerup', end);
    d.addEventListener('pointercancel', end);
    d.addEventListener('keydown', (e) => {
      const step = (e.shiftKey ? BIG_STEP : STEP) / 100;
      let next: number | null = null;
      if (e.key === 'ArrowLeft' || e.key === 'ArrowDown') next = this.at - step;
      else if (e.key === 'ArrowRight' || e.key === 'ArrowUp') next = this.at + step;
      else if (e.key === 'PageDown') next = this.at - BIG_STEP / 100;
      else if (e.key === 'PageUp') next = this.at + BIG_STEP / 100;
      else if (e.key === 'Home') next = 0;
      else if (e.key === 'End') next = 1;
      if (next === null) return;
      e.preventDefault();
      e.stopPropagation(); // not the camera's arrow keys
      this.setDivider(Math.round(next * 1000) / 1000);
    });
  }

  /** Recomputes the heat map after a drawn frame, at most once per animation frame. */
  private queueHeat(): void {
    if (!this.heat || this.heatQueued) return;
    this.heatQueued = requestAnimationFrame(() => {
      this.heatQueued = 0;
      this.drawHeat();
    });
  }

  /** |A − B| of the two full renders at the canvas size, mapped to a heat ramp. */
  private drawHeat(): void {
    const canvas = this.app.canvas;
    const w = canvas.width;
    const h = canvas.height;
    try {
      const a = this.app.renderImage(this.store.peek(), w, h);
      const b = this.app.renderImage(compareParams(this.spec, this.store.peek()), w, h);
      this.heatCanvas.width = w;
      this.heatCanvas.height = h;
      this.heatCanvas.getContext('2d')!.putImageData(differenceHeat(a, b), 0, 0);
    } catch {
      this.setHeat(false); // context lost: the split view itself still shows both sides
    }
  }

  dispose(): void {
    for (const off of this.offs) off();
    if (this.heatQueued) cancelAnimationFrame(this.heatQueued);
    this.root.remove();
    this.app.setSplit(null);
  }
}
