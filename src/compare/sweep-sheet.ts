// The sweep sheet (a lazy chunk): one or two parameters as a labelled grid of live renders of the
// current model and camera (params/compare-spec.ts reads the spec). Tiles are rendered by the
// app's renderer off-screen (App.renderImage), a few per animation frame (one on a slow GPU) so
// the page stays responsive, with a progress bar; once every tile is drawn nothing more is. Each
// tile is a link to the app with its values; the sheet saves as one PNG. A change of the
// parameters, the model, the camera or the page size renders the sheet again.

import './compare.css';
import type { App } from '../app';
import type { ParamStore } from '../params/store';
import type { Params } from '../params/schema';
import { sweepCells, sweepGrid, sweepTitle, type SweepCell, type SweepSpec } from '../params/compare-spec';
import { sweepWarnings } from '../params/inert';

/** Gap between tiles and the label line under each, CSS pixels (compare.css). */
const GAP = 4;
const LABEL = 16;
const PAD = 8;
/** Tiles drawn per animation frame: as many as fit in this many ms (one at least), so the page keeps its frame rate. */
const FRAME_BUDGET_MS = 8;

export interface SweepTile {
  /** The tile's picture in canvas CSS pixels (from the canvas' top left). */
  x: number;
  y: number;
  width: number;
  height: number;
  values: SweepCell['values'];
}

export interface SweepResult {
  tiles: SweepTile[];
  /** A swept parameter that changes nothing on this sheet (its switch is off), named with the switch; also shown on the sheet. */
  warnings: string[];
}

export interface SweepSheetOptions {
  /** The app's link with these values on top of the current ones. */
  linkFor: (values: SweepCell['values']) => string;
  /** File name stem of the saved PNG. */
  fileStem: () => string;
  onClose: () => void;
  /** Calls back when the model or the camera changes (the tiles show them); returns the unsubscribe. */
  onSceneChange: (listener: () => void) => () => void;
}

/** The largest tile scale (of the canvas' size) at which `columns` × `rows` tiles fit. */
export function tileScale(columns: number, rows: number, view: { width: number; height: number }, free: { width: number; height: number }): number {
  const sx = (free.width - (columns - 1) * GAP) / columns / view.width;
  const sy = (free.height - (rows - 1) * GAP - rows * LABEL) / rows / view.height;
  return Math.max(0.05, Math.min(1, sx, sy));
}

export class SweepSheet {
  private root: HTMLElement;
  private grid: HTMLElement;
  private bar: HTMLElement;
  private progress: HTMLElement;
  private progressText: HTMLElement;
  private cells: SweepCell[] = [];
  private warnings: string[] = [];
  private canvases: HTMLCanvasElement[] = [];
  private next = 0;
  private raf = 0;
  private restartQueued = 0;
  private waiters: (() => void)[] = [];
  private offs: (() => void)[] = [];
  /** Tiles' size in drawing-buffer pixels. */
  private tilePx = { width: 1, height: 1 };
  /** Milliseconds the last complete run took (first tile to last). */
  lastRunMs: number | null = null;
  private runStart = 0;

  constructor(
    private app: App,
    private store: ParamStore,
    stage: HTMLElement,
    private spec: SweepSpec,
    private options: SweepSheetOptions,
  ) {
    this.root = document.createElement('section');
    this.root.className = 'sweep-sheet';
    this.root.setAttribute('aria-label', 'Sweep sheet');
    this.root.innerHTML = `
      <div class="sweep-head">
        <h2 class="sweep-title"></h2>
        <div class="sweep-progress" role="progressbar" aria-label="Tiles drawn" aria-valuemin="0" aria-valuemax="100" aria-valuenow="0"><div class="sweep-progress-bar"></div></div>
        <span class="sweep-progress-text" aria-hidden="true"></span>
        <button type="button" class="sweep-save" title="Save the sheet, tiles and labels, as one PNG">Save PNG</button>
        <button type="button" class="sweep-close" aria-label="Close sweep">Close</button>
      </div>
      <div class="sweep-warnings" role="status" hidden></div>
      <div class="sweep-grid"></div>`;
    this.grid = this.root.querySelector('.sweep-grid')!;
    this.progress = this.root.querySelector('.sweep-progress')!;
    this.bar = this.root.querySelector('.sweep-progress-bar')!;
    this.progressText = this.root.querySelector('.sweep-progress-text')!;
    this.root.querySelector('.sweep-save')!.addEventListener('click', () => void this.save());
    this.root.querySelector('.sweep-close')!.addEventListener('click', options.onClose);
    stage.appendChild(this.root);
    this.offs.push(store.subscribe(() => this.queueRestart()), options.onSceneChange(() => this.queueRestart()));
    if (typeof ResizeObserver !== 'undefined') {
      let first = true;
      const ro = new ResizeObserver(() => {
        if (first) first = false; // the observer reports once on observe
        else this.queueRestart();
      });
      ro.observe(app.canvas);
      this.offs.push(() => ro.disconnect());
    }
    this.setSpec(spec);
  }

  setSpec(spec: SweepSpec): void {
    this.spec = spec;
    this.root.querySelector('.sweep-title')!.textContent = `Sweep: ${sweepTitle(spec)}`;
    this.start();
  }

  /** Resolves once every tile of the sheet as it is now is drawn. */
  whenDone(): Promise<SweepResult> {
    return new Promise<void>((resolve) => {
      if (this.next >= this.cells.length && !this.raf && !this.restartQueued) resolve();
      else this.waiters.push(resolve);
    }).then(() => this.result());
  }

  /** Where each tile is, in canvas CSS pixels, and its values. */
  result(): SweepResult {
    const view = this.app.canvas.getBoundingClientRect();
    return {
      tiles: this.canvases.map((c, i) => {
        const r = c.getBoundingClientRect();
        return { x: r.left - view.left, y: r.top - view.top, width: r.width, height: r.height, values: { ...this.cells[i].values } };
      }),
      warnings: [...this.warnings],
    };
  }

  /** Warns of a swept parameter whose switch is off (params/inert.ts): its tiles would all be alike. */
  private showWarnings(): void {
    this.warnings = sweepWarnings(this.spec, this.store.peek());
    const list = this.root.querySelector<HTMLElement>('.sweep-warnings')!;
    list.replaceChildren(...this.warnings.map((w) => Object.assign(document.createElement('p'), { textContent: `⚠ ${w}` })));
    list.hidden = this.warnings.length === 0;
  }

  /** The free part of the stage: below the toolbar, left of the panel (above it on a phone). */
  private freeArea(): { top: number; right: number; bottom: number; width: number; height: number } {
    const view = this.app.canvas.getBoundingClientRect();
    const toolbar = document.getElementById('toolbar');
    const top = toolbar && toolbar.getClientRects().length > 0 ? Math.max(0, toolbar.getBoundingClientRect().bottom - view.top) : 0;
    const right = this.app.insets.right;
    // On a phone the panel is a sheet along the bottom (it takes no width, view-insets.ts).
    const panel = document.getElementById('panel');
    const p = panel && panel.getClientRects().length > 0 ? panel.getBoundingClientRect() : null;
    const bottom = p && p.width >= view.width * 0.9 ? Math.max(0, view.bottom - p.top) : 0;
    const head = (this.root.querySelector('.sweep-head') as HTMLElement).offsetHeight + (this.root.querySelector('.sweep-warnings') as HTMLElement).offsetHeight;
    return { top, right, bottom, width: view.width - right - 2 * PAD, height: view.height - top - bottom - head - PAD };
  }

  /** Lays out the grid for the current page size and starts drawing tiles from the first. */
  private start(): void {
    this.restartQueued = 0;
    if (this.raf) cancelAnimationFrame(this.raf);
    this.raf = 0;
    this.showWarnings(); // before the layout: they take room above the grid
    const free = this.freeArea();
    this.root.style.top = `${free.top}px`;
    this.root.style.right = `${free.right}px`;
    this.root.style.bottom = `${free.bottom}px`;
    const canvas = this.app.canvas;
    const view = { width: canvas.clientWidth || canvas.width, height: canvas.clientHeight || canvas.height };
    const area = { width: free.width, height: free.height };
    // One axis: the column count that gives the biggest tiles; two axes fix the grid.
    let columns = sweepGrid(this.spec).columns;
    if (this.spec.axes.length === 1) {
      let best = -1;
      for (let c = 1; c <= this.spec.axes[0].values.length; c++) {
        const s = tileScale(c, sweepGrid(this.spec, c).rows, view, area);
        if (s > best + 1e-9) [best, columns] = [s, c];
      }
    }
    const grid = sweepGrid(this.spec, columns);
    const scale = tileScale(grid.columns, grid.rows, view, area);
    // The tile is the canvas scaled (screenshot({ scale }) at that scale draws the same picture).
    this.tilePx = { width: Math.max(1, Math.round(canvas.width * scale)), height: Math.max(1, Math.round(canvas.height * scale)) };
    const css = { width: this.tilePx.width * (view.width / canvas.width), height: this.tilePx.height * (view.height / canvas.height) };
    this.cells = sweepCells(this.spec, columns);
    this.grid.style.gridTemplateColumns = `repeat(${grid.columns}, ${css.width}px)`;
    this.grid.replaceChildren();
    this.canvases = this.cells.map((cell) => {
      const a = document.createElement('a');
      a.className = 'sweep-tile';
      a.href = this.options.linkFor(cell.values);
      a.target = '_blank';
      a.rel = 'noopener';
      a.title = `Open ${cell.label} on its own`;
      a.setAttribute('aria-label', `${cell.label}: open on its own`);
      const c = document.createElement('canvas');
      c.width = this.tilePx.width;
      c.height = this.tilePx.height;
      c.style.width = `${css.width}px`;
      c.style.height = `${css.height}px`;
      const label = document.createElement('span');
      label.textContent = cell.short;
      label.style.maxWidth = `${css.width}px`;
      a.append(c, label);
      this.grid.appendChild(a);
      return c;
    });
    this.next = 0;
    this.runStart = performance.now();
    this.showProgress();
    this.raf = requestAnimationFrame(() => this.drawTile());
  }

  /** Changes arrive in bursts (a slider drag): start again once, on the next frame. */
  private queueRestart(): void {
    if (this.restartQueued) return;
    if (this.raf) cancelAnimationFrame(this.raf);
    this.raf = 0;
    this.restartQueued = requestAnimationFrame(() => this.start());
  }

  /** Draws tiles for up to FRAME_BUDGET_MS (at least one), then asks for the next frame unless the sheet is done. */
  private drawTile(): void {
    this.raf = 0;
    const t0 = performance.now();
    do {
      const i = this.next;
      const cell = this.cells[i];
      if (!cell) return;
      const params = { ...this.store.peek(), ...cell.values } as Params;
      const loading = this.app.ensureShaders(params); // a lighting view's lazy GLSL
      if (loading) {
        void loading.then(() => void (this.raf ||= requestAnimationFrame(() => this.drawTile())));
        return;
      }
      try {
        const image = this.app.renderImage(params, this.tilePx.width, this.tilePx.height, { insets: false });
        this.canvases[i].getContext('2d')!.putImageData(image, 0, 0);
      } catch {
        // A lost context: the sheet is drawn again when the parameters change; the tile stays blank.
      }
      this.next = i + 1;
    } while (this.next < this.cells.length && performance.now() - t0 < FRAME_BUDGET_MS);
    this.showProgress();
    if (this.next < this.cells.length) this.raf = requestAnimationFrame(() => this.drawTile());
    else {
      this.lastRunMs = performance.now() - this.runStart;
      const waiters = this.waiters;
      this.waiters = [];
      for (const w of waiters) w();
    }
  }

  private showProgress(): void {
    const n = this.cells.length;
    const pct = n ? Math.round((this.next / n) * 100) : 100;
    this.progress.setAttribute('aria-valuenow', String(pct));
    this.progress.setAttribute('aria-valuetext', `${this.next} of ${n} tiles drawn`);
    this.bar.style.width = `${pct}%`;
    this.progressText.textContent = this.next < n ? `${this.next} / ${n}` : `${n} tiles`;
  }

  /** The sheet as one PNG: the tiles in their grid with their labels (Blob). */
  async png(): Promise<Blob> {
    await this.whenDone();
    const grid = sweepGrid(this.spec, Math.max(...this.cells.map((c) => c.column)) + 1);
    const { width: tw, height: th } = this.tilePx;
    const label = 18;
    const title = 24;
    const out = document.createElement('canvas');
    out.width = grid.columns * tw + (grid.columns + 1) * GAP;
    out.height = title + grid.rows * (th + label) + (grid.rows + 1) * GAP;
    const g = out.getContext('2d')!;
    g.fillStyle = '#0d0d0d';
    g.fillRect(0, 0, out.width, out.height);
    g.fillStyle = '#e8e8e8';
    g.font = '600 14px system-ui, sans-serif';
    g.textBaseline = 'middle';
    g.fillText(`Sweep: ${sweepTitle(this.spec)}`, GAP, title / 2, out.width - 2 * GAP);
    g.font = '12px system-ui, sans-serif';
    this.cells.forEach((cell, i) => {
      const x = GAP + cell.column * (tw + GAP);
      const y = title + GAP + cell.row * (th + label + GAP);
      g.drawImage(this.canvases[i], x, y);
      g.fillStyle = '#a8a8a8';
      g.fillText(cell.short, x, y + th + label / 2, tw);
    });
    return new Promise((resolve, reject) => out.toBlob((b) => (b ? resolve(b) : reject(new Error('the sheet could not be encoded as PNG'))), 'image/png'));
  }

  private async save(): Promise<void> {
    const blob = await this.png();
    const a = document.createElement('a');
    a.href = URL.createObjectURL(blob);
    a.download = `${this.options.fileStem()}.png`;
    a.click();
    setTimeout(() => URL.revokeObjectURL(a.href), 10_000);
  }

  dispose(): void {
    for (const off of this.offs) off();
    if (this.raf) cancelAnimationFrame(this.raf);
    if (this.restartQueued) cancelAnimationFrame(this.restartQueued);
    this.raf = this.restartQueued = 0;
    this.root.remove();
    const waiters = this.waiters;
    this.waiters = [];
    for (const w of waiters) w(); // a closed sheet answers with what it had
  }
}
