// The noise lab panel (thesis Figures 1–3, 17–19 in 1D), a lazy chunk: live plots of the current
// Noise parameters along the lab's line, drawn with canvas 2D from the CPU mirror (series.ts,
// math/noise.ts). It listens to the parameter store, the camera (the band-limit footprint) and the
// line; it never touches GL.
//
// The line (lab-line.ts): the scanline under the pointer (the row under it on the canvas, sampled
// on the model through the GPU; ↑/↓ on the Row slider move it), a line drawn on the model (the
// next drag on the canvas after "Draw on the model", line-on-model.ts), or a segment on a map of
// the fBm over the model's central xy plane (normalised model space, z = 0; drag on the map, or
// focus it and turn it with ←/→ and move it with ↑/↓). On the model the band-limit weights are
// those of the pointer's pixel; on the plane, of a pixel at the camera's target (centreFootprint).
// While open, the lab tells the app how much of the canvas' left it covers, so the model is
// framed beside it (app.setViewInsets).

import type { LabHost } from './lab-launcher';
import { currentLabSeries } from './current-series';
import { DEFAULT_LAB_LINE, transformLine, fractalOptions, gradientNoise1D, latticeGradient, latticeValue, noiseSpacePoint, octaveTerms, valueNoise1D, type FadeKind, type LabSeries, type PlaneLine } from './series';
import { ModelLineTool } from './line-on-model';
import { coveredLeft } from '../ui/view-insets';
import { fbm, seedLattice, type Vec3Tuple } from '../math/noise';
import { LAB_COLORS, drawPlot, drawTile, prepareCanvas, type Series } from './plot';
import { THESIS_FIG3_CAPTION, THESIS_FIG3_CODE, variantSource } from './fig3-source';
import { el } from '../ui/dom';

const MAP_SIZE = 128; // line picker, CSS px (= canvas px)
const MAP_TEXELS = 64; // its fBm tile, texels (scaled up: the fBm is smooth, and 64² keeps a slider drag fluid)
const OCTAVE_TILE = 40; // one octave's 2D tile, texels
const ROW_HEIGHT = 40;
const PLOT_HEIGHT = 64;
const ROTATE_STEP = (5 * Math.PI) / 180;
const MOVE_STEP = 0.05;
/** The lab frames the model beside itself only while that leaves the view at least this wide (CSS px). */
const MIN_FREE_VIEW = 320;

type LineMode = 'scanline' | 'screen' | 'plane';
const LINE_MODES: readonly { value: LineMode; label: string }[] = [
  { value: 'scanline', label: 'The scanline under the pointer' },
  { value: 'screen', label: 'A line drawn on the model' },
  { value: 'plane', label: 'A line on the model’s central plane (map)' },
];

const FADES: readonly { value: FadeKind; label: string }[] = [
  { value: 'linear', label: 'Linear  t' },
  { value: 'smoothstep', label: 'Smoothstep  3t² − 2t³ (Perlin 1985)' },
  { value: 'quintic', label: 'Quintic  6t⁵ − 15t⁴ + 10t³ (Perlin 2002, what cnoise uses)' },
];

const fmt = (v: number, digits = 3): string => String(Number(v.toFixed(digits)));
/** A difference near 0 in scientific notation (2.3e-7), else like fmt. */
const small = (v: number): string => (v !== 0 && Math.abs(v) < 1e-3 ? v.toExponential(1) : fmt(v, 4));
const fmtPoint = (p: Vec3Tuple): string => `(${p.map((v) => fmt(v, 2)).join(', ')})`;

export class NoiseLabPanel {
  readonly root: HTMLElement;
  private fade: FadeKind = 'quintic';
  private frame = 0;
  private disposers: (() => void)[] = [];
  private map!: HTMLCanvasElement;
  private lineText!: HTMLElement;
  private fig1!: { value: HTMLCanvasElement; gradient: HTMLCanvasElement; caption: HTMLElement };
  private octaveList!: HTMLElement;
  private sums!: { fbm: HTMLCanvasElement; turbulence: HTMLCanvasElement; marble: HTMLCanvasElement; caption: HTMLElement };
  private bump!: { plot: HTMLCanvasElement; caption: HTMLElement };
  private fig3!: { patina: HTMLElement; note: HTMLElement };
  private drag: { a: Vec3Tuple } | null = null;
  /** The last line on the central plane (the map shows it whatever the current line is). */
  private planeLine: PlaneLine = DEFAULT_LAB_LINE;
  private modes!: Map<LineMode, HTMLInputElement>;
  private row!: HTMLInputElement;
  private drawButton!: HTMLButtonElement;
  private modelTool!: ModelLineTool;

  constructor(
    private host: LabHost,
    private onClose: () => void,
  ) {
    this.root = this.build();
    host.container.append(this.root);
    this.modelTool = new ModelLineTool({
      canvas: host.app.canvas,
      line: host.line,
      freeSpan: () => {
        const { left, right } = host.app.insets;
        return [left, host.app.canvas.clientWidth - right];
      },
      onDrawingChange: (drawing) => {
        this.drawButton.setAttribute('aria-pressed', String(drawing));
        this.drawButton.textContent = drawing ? 'Drag on the model… (Esc cancels)' : 'Draw on the model';
      },
    });
    this.disposers.push(
      () => this.modelTool.dispose(),
      host.session.on((e) => {
        if (e.type === 'params' || e.type === 'camera' || e.type === 'model') this.schedule();
      }),
      host.line.subscribe((line) => {
        if (line.kind !== 'scanline' && line.kind !== 'screen') this.planeLine = line;
        this.schedule();
      }),
      host.app.onDrawn(() => this.scheduleIfSurface()),
    );
    // Opened on the untouched default, the lab samples the model: the scanline through the canvas' middle until the pointer moves.
    if (host.line.line === DEFAULT_LAB_LINE) host.line.set({ kind: 'scanline', y: Math.round(host.app.canvas.clientHeight / 2) });
    this.watchInsets();
    const resize = new ResizeObserver(() => this.schedule());
    resize.observe(this.root);
    this.disposers.push(() => resize.disconnect());
    this.render();
  }

  focus(): void {
    this.root.querySelector<HTMLElement>('.lab-close')?.focus();
  }

  dispose(): void {
    cancelAnimationFrame(this.frame);
    for (const d of this.disposers) d();
    this.root.remove();
    this.host.app.setViewInsets({}, 'lab');
  }

  /** Frames the model beside the lab (left inset) while that leaves enough of the view. */
  private watchInsets(): void {
    const canvas = this.host.app.canvas;
    const update = (): void => {
      const box = canvas.getBoundingClientRect();
      const left = Math.round(coveredLeft(this.root.getBoundingClientRect(), box));
      const free = box.width - left - this.host.app.insets.right;
      this.host.app.setViewInsets({ left: free >= MIN_FREE_VIEW ? left : 0 }, 'lab');
    };
    const ro = new ResizeObserver(update);
    ro.observe(this.root);
    ro.observe(canvas);
    this.disposers.push(() => ro.disconnect());
    update();
  }

  /** A line on the model follows what is drawn (an animation, a model that loaded, a reframing). */
  private lastDrawnKey = '';
  private scheduleIfSurface(): void {
    const line = this.host.line.line;
    if (line.kind !== 'scanline' && line.kind !== 'screen') return;
    const key = `${this.host.app.time}|${JSON.stringify(this.host.app.insets)}|${this.host.app.canvas.width}x${this.host.app.canvas.height}`;
    if (key === this.lastDrawnKey) return;
    this.lastDrawnKey = key;
    this.schedule();
  }

  private schedule(): void {
    if (this.frame) return;
    this.frame = requestAnimationFrame(() => {
      this.frame = 0;
      this.render();
    });
  }

  // ---- DOM ---------------------------------------------------------------------------------

  private build(): HTMLElement {
    const close = el('button', { type: 'button', className: 'lab-close', 'aria-label': 'Close the noise lab', title: 'Close the noise lab' }, '×');
    close.addEventListener('click', () => this.onClose());

    this.map = el('canvas', {
      className: 'lab-map', tabindex: 0, role: 'img',
      'aria-label': 'Sample line on a map of the fBm over the model’s central plane. Drag to draw a line; with focus, ←/→ turn it and ↑/↓ move it.',
    });
    this.installLinePicker(this.map);
    const reset = el('button', { type: 'button' }, 'Reset line');
    reset.addEventListener('click', () => this.host.line.set(null));
    this.lineText = el('p', { className: 'lab-note', id: 'lab-line-text', 'aria-live': 'polite' });

    this.modes = new Map();
    const modeList = el('fieldset', { className: 'lab-modes' }, el('legend', {}, 'Sample along'));
    for (const m of LINE_MODES) {
      const input = el('input', { type: 'radio', name: 'lab-line-mode', value: m.value });
      input.addEventListener('change', () => input.checked && this.chooseMode(m.value));
      this.modes.set(m.value, input);
      modeList.append(el('label', { className: 'lab-mode' }, input, el('span', {}, m.label)));
    }
    this.row = el('input', { type: 'range', id: 'lab-row', min: '0', max: '100', step: '1', 'aria-describedby': 'lab-line-text' });
    this.row.addEventListener('input', () => {
      const h = this.host.app.canvas.clientHeight;
      const current = this.host.line.line;
      this.host.line.set({ kind: 'scanline', y: Math.round((Number(this.row.value) / 100) * (h - 1)), ...(current.kind === 'scanline' && current.x !== undefined ? { x: current.x } : {}) });
    });
    this.drawButton = el('button', { type: 'button', className: 'lab-draw', 'aria-pressed': 'false' }, 'Draw on the model');
    this.drawButton.addEventListener('click', () => this.modelTool.setArmed(!this.modelTool.drawing));

    const fadeSelect = el('select', { id: 'lab-fade', 'aria-describedby': 'lab-fig1-caption' });
    for (const f of FADES) fadeSelect.add(new Option(f.label, f.value, false, f.value === this.fade));
    fadeSelect.addEventListener('change', () => {
      this.fade = fadeSelect.value as FadeKind;
      this.schedule();
    });
    this.fig1 = {
      value: el('canvas', { role: 'img', 'aria-label': 'Value noise in 1D: random lattice values and their interpolation' }),
      gradient: el('canvas', { role: 'img', 'aria-label': 'Gradient noise in 1D: random lattice slopes and their interpolation' }),
      caption: el('p', { className: 'lab-note', id: 'lab-fig1-caption' }),
    };

    this.octaveList = el('ol', { className: 'lab-octaves', 'aria-label': 'The octave stack' });
    this.sums = {
      fbm: el('canvas', { role: 'img', 'aria-label': 'fBm: the running sum of the octaves' }),
      turbulence: el('canvas', { role: 'img', 'aria-label': 'Turbulence: the sum of the octaves’ absolute values' }),
      marble: el('canvas', { role: 'img', 'aria-label': 'Marble: |sin(k·axis + s·fBm)|' }),
      caption: el('p', { className: 'lab-note', 'aria-live': 'polite' }),
    };
    this.bump = {
      plot: el('canvas', { role: 'img', 'aria-label': 'The bump height: the fractal, the threshold line and the valleys below it that stay bumped' }),
      caption: el('p', { className: 'lab-note', 'aria-live': 'polite' }),
    };
    const thesis = el('pre', { className: 'lab-code', tabindex: 0, 'aria-label': 'Thesis Figure 3, the listing as printed' }, el('code', {}, THESIS_FIG3_CODE));
    this.fig3 = {
      patina: el('pre', { className: 'lab-code', tabindex: 0, 'aria-label': 'The GLSL Patina compiles for the current variant' }),
      note: el('p', { className: 'lab-note' }),
    };

    const section = (title: string, ...content: (Node | string)[]): HTMLElement => el('section', { className: 'lab-section' }, el('h3', {}, title), ...content);
    return el(
      'section',
      { id: 'lab-panel', className: 'lab-panel', role: 'region', 'aria-labelledby': 'lab-title' },
      el('div', { className: 'lab-head' }, el('h2', { id: 'lab-title' }, 'Noise lab'), close),
      section(
        'Sample line',
        modeList,
        el('label', { className: 'lab-field lab-row-field' }, el('span', {}, 'Row'), this.row),
        el('div', { className: 'lab-row' }, this.drawButton),
        el('div', { className: 'lab-row' }, this.map, el('div', {}, this.lineText, reset)),
      ),
      section(
        'Figure 1 — lattice noise in 1D',
        el('label', { className: 'lab-field' }, el('span', {}, 'Fade curve'), fadeSelect),
        el('p', { className: 'lab-plot-title' }, 'Value noise: a random value per lattice point, interpolated'),
        this.fig1.value,
        el('p', { className: 'lab-plot-title' }, 'Gradient noise (Perlin’s): a random slope per lattice point, 0 at each'),
        this.fig1.gradient,
        this.fig1.caption,
      ),
      section(
        'Figure 2 — the octave stack',
        el('p', { className: 'lab-note' }, 'Each row is a_i · n(f_i · x) along the line, with a 2D tile of the octave over the model’s central plane. Octaves that band-limiting removes at the pointer’s pixel (on the plane line: a pixel in the middle of the model) are greyed by their weight.'),
        this.octaveList,
        el('p', { className: 'lab-plot-title' }, 'fBm = Σ a_i · n(f_i · x) (dashed: band-limited at each sample’s own pixel; dots: the GPU’s value there)'),
        this.sums.fbm,
        el('p', { className: 'lab-plot-title' }, 'Turbulence = Σ |a_i · n(f_i · x)|: the fold makes creases at every zero'),
        this.sums.turbulence,
        el('p', { className: 'lab-plot-title' }, 'Marble = |sin(k·axis + s·fBm)|'),
        this.sums.marble,
        this.sums.caption,
      ),
      section(
        'Bump threshold (Figures 17–19 in 1D)',
        this.bump.plot,
        this.bump.caption,
      ),
      section(
        'Figure 3 — the thesis’ loop and Patina’s',
        el('p', { className: 'lab-plot-title' }, 'Thesis (verbatim)'),
        thesis,
        el('p', { className: 'lab-note', lang: 'pt' }, THESIS_FIG3_CAPTION.pt),
        el('p', { className: 'lab-note' }, THESIS_FIG3_CAPTION.en),
        el('p', { className: 'lab-plot-title' }, 'Patina, as compiled for these parameters (uniform values inline)'),
        this.fig3.patina,
        this.fig3.note,
      ),
    );
  }

  // ---- the line picker ---------------------------------------------------------------------

  private chooseMode(mode: LineMode): void {
    const h = this.host.app.canvas.clientHeight;
    if (mode === 'scanline') {
      this.modelTool.setArmed(false);
      this.host.line.set({ kind: 'scanline', y: Math.round((Number(this.row.value) / 100) * (h - 1)) });
    } else if (mode === 'screen') {
      this.modelTool.setArmed(true); // the line is set when the drag ends
    } else {
      this.modelTool.setArmed(false);
      this.host.line.set(this.planeLine);
    }
    this.schedule();
  }

  /** Map pixel (CSS) → normalised model space on the central plane (x right, y up, z = 0). */
  private mapPoint(e: PointerEvent): Vec3Tuple {
    const r = this.map.getBoundingClientRect();
    const x = ((e.clientX - r.left) / r.width) * 2 - 1;
    const y = 1 - ((e.clientY - r.top) / r.height) * 2;
    return [Math.max(-1, Math.min(1, x)), Math.max(-1, Math.min(1, y)), 0];
  }

  private installLinePicker(map: HTMLCanvasElement): void {
    map.addEventListener('pointerdown', (e) => {
      map.setPointerCapture(e.pointerId);
      this.drag = { a: this.mapPoint(e) };
    });
    map.addEventListener('pointermove', (e) => {
      if (!this.drag) return;
      this.drawMapLine({ a: this.drag.a, b: this.mapPoint(e) });
    });
    const finish = (e: PointerEvent): void => {
      if (!this.drag) return;
      const b = this.mapPoint(e);
      const a = this.drag.a;
      this.drag = null;
      if (Math.hypot(b[0] - a[0], b[1] - a[1]) > 0.05) this.host.line.set({ a, b });
      else this.schedule();
    };
    map.addEventListener('pointerup', finish);
    map.addEventListener('pointercancel', () => {
      this.drag = null;
      this.schedule();
    });
    map.addEventListener('keydown', (e) => {
      const turn = e.key === 'ArrowLeft' ? ROTATE_STEP : e.key === 'ArrowRight' ? -ROTATE_STEP : 0;
      const move = e.key === 'ArrowUp' ? MOVE_STEP : e.key === 'ArrowDown' ? -MOVE_STEP : 0;
      if (!turn && !move) return;
      e.preventDefault();
      this.host.line.set(transformLine(this.planeLine, turn, move));
    });
  }

  // ---- drawing -----------------------------------------------------------------------------

  private render(): void {
    const line = this.host.line.line;
    const kind: LineMode = this.modelTool.drawing ? 'screen' : (line.kind ?? 'plane');
    for (const [mode, input] of this.modes) input.checked = mode === kind;
    if (line.kind === 'scanline') this.row.value = String(Math.round((100 * line.y) / Math.max(1, this.host.app.canvas.clientHeight - 1)));
    const params = this.host.session.store.peek();
    const s = currentLabSeries(this.host.app, this.host.session.store, this.host.session, this.host.line);
    const width = Math.max(160, Math.floor((this.root.clientWidth || 400) - 28));
    this.renderLine(s);
    this.renderFig1(s, width, params.noiseSeed);
    this.renderOctaves(s, width);
    this.renderSums(s, width);
    this.renderBump(s, width, params);
    this.renderFig3(params);
  }

  private mapTile(): ((u: number, v: number) => number) {
    const params = this.host.session.store.peek();
    const o = fractalOptions(params);
    const bounds = this.host.app.modelBounds;
    return (u, v) => {
      const p = noiseSpacePoint([u * 2 - 1, v * 2 - 1, 0], params, this.host.app.time, bounds);
      return fbm(p[0], p[1], p[2], o);
    };
  }

  private mapImage: HTMLCanvasElement | null = null;
  private mapKey = '';

  private renderLine(s: LabSeries): void {
    const params = this.host.session.store.peek();
    const key = JSON.stringify([fractalOptions(params), params.noiseSpace, params.noiseScale, params.noiseOffset, params.noiseFlow, this.host.app.time]);
    this.map.width = MAP_SIZE;
    this.map.height = MAP_SIZE;
    const ctx = this.map.getContext('2d');
    if (!ctx) return;
    if (key !== this.mapKey || !this.mapImage) {
      this.mapImage ??= el('canvas', { width: MAP_TEXELS, height: MAP_TEXELS });
      const tctx = this.mapImage.getContext('2d');
      if (tctx) drawTile(tctx, MAP_TEXELS, -0.6, 0.6, this.mapTile());
      this.mapKey = key;
    }
    this.drawMapLine(this.planeLine);
    this.map.classList.toggle('lab-map-idle', s.source !== 'plane');
    this.lineText.textContent = `${this.lineDescription(s)} ${this.footprintDescription(s)}`;
  }

  private lineDescription(s: LabSeries): string {
    const line = this.host.line.line;
    const along = `${fmt(s.length, 2)} noise units, ${s.x.length} samples`;
    if (line.kind === 'scanline' || line.kind === 'screen') {
      const where = line.kind === 'scanline'
        ? `Scanline at row ${Math.round(line.y)} px${line.x === undefined ? ' (move the pointer over the model)' : ''}`
        : `Drawn on the model from (${Math.round(line.from[0])}, ${Math.round(line.from[1])}) to (${Math.round(line.to[0])}, ${Math.round(line.to[1])}) px`;
      if (s.note) return `${where}: ${s.note}`;
      const gaps = s.breaks.length ? `, leaving the model ${s.breaks.length} time${s.breaks.length > 1 ? 's' : ''}` : '';
      return `${where}: ${along} on the model${gaps}, read from the GPU at each pixel.`;
    }
    const isDefault = line === DEFAULT_LAB_LINE;
    return `${isDefault ? 'Through the model centre along x' : 'Drawn on the map'}: model space ${fmtPoint(line.a)} → ${fmtPoint(line.b)}; ${along}.`;
  }

  private footprintDescription(s: LabSeries): string {
    if (!(s.footprint > 0)) return 'Band-limiting is off: every octave keeps its full weight.';
    const at = s.footprintAt === 'pointer' && s.footprintPixel ? `at the pointer’s pixel (${s.footprintPixel.map((v) => Math.round(v)).join(', ')})` : 'at the model centre';
    return `Pixel size in noise space ${at}: ${fmt(s.footprint, 4)}.`;
  }

  private drawMapLine(line: PlaneLine): void {
    const ctx = this.map.getContext('2d');
    if (!ctx || !this.mapImage) return;
    ctx.imageSmoothingEnabled = true;
    ctx.drawImage(this.mapImage, 0, 0, MAP_SIZE, MAP_SIZE);
    const P = (q: Vec3Tuple): [number, number] => [((q[0] + 1) / 2) * MAP_SIZE, ((1 - q[1]) / 2) * MAP_SIZE];
    const [ax, ay] = P(line.a);
    const [bx, by] = P(line.b);
    ctx.strokeStyle = LAB_COLORS.accent;
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.moveTo(ax, ay);
    ctx.lineTo(bx, by);
    ctx.stroke();
    ctx.fillStyle = LAB_COLORS.accent;
    ctx.beginPath();
    ctx.arc(ax, ay, 3, 0, Math.PI * 2);
    ctx.fill();
  }

  private renderFig1(s: LabSeries, width: number, seed: number): void {
    const f0 = s.frequencies[0] ?? 1;
    const cells = Math.max(1, f0 * (s.length || 1));
    const u = s.x.map((_, j) => (j / (s.x.length - 1)) * cells);
    const shift = seedLattice(seed).shift[0];
    const lattice = Array.from({ length: Math.floor(cells) + 1 }, (_, i) => i);
    const draw = (canvas: HTMLCanvasElement, values: number[], points: { x: number; y: number; slope?: number; color: string }[], y: [number, number]) => {
      const ctx = prepareCanvas(canvas, width, PLOT_HEIGHT);
      if (ctx) drawPlot(ctx, width, PLOT_HEIGHT, { x: u, series: [{ values, color: LAB_COLORS.accent }], points, grid: lattice, y });
    };
    draw(
      this.fig1.value,
      u.map((x) => valueNoise1D(x, this.fade, shift)),
      lattice.map((i) => ({ x: i, y: latticeValue(i, shift), color: LAB_COLORS.blue })),
      [-0.05, 1.05],
    );
    draw(
      this.fig1.gradient,
      u.map((x) => gradientNoise1D(x, this.fade, shift)),
      lattice.map((i) => ({ x: i, y: 0, slope: 2 * latticeGradient(i, shift), color: LAB_COLORS.blue })),
      [-1.1, 1.1],
    );
    this.fig1.caption.textContent =
      `${fmt(cells, 1)} lattice cells of the first octave (frequency ${fmt(f0)}) along the line. ` +
      (this.fade === 'linear'
        ? 'Linear interpolation leaves a kink at every lattice point.'
        : 'The fade is flat at both ends of a cell, so the curve joins smoothly at every lattice point.');
  }

  private renderOctaves(s: LabSeries, width: number): void {
    const tiles = this.octaveTiles();
    const rows = [...this.octaveList.children] as HTMLElement[];
    while (rows.length > s.octaves.length) rows.pop()!.remove();
    const plotWidth = Math.max(80, width - OCTAVE_TILE - 8);
    const range = Math.max(0.05, ...s.amplitudes.map((a) => a * 1.05));
    s.octaves.forEach((values, i) => {
      let row = rows[i];
      if (!row) {
        row = el(
          'li',
          { className: 'lab-octave' },
          el('span', { className: 'lab-octave-label' }),
          el('div', { className: 'lab-row' }, el('canvas', { className: 'lab-octave-plot', role: 'img' }), el('canvas', { className: 'lab-octave-tile', role: 'img' })),
        );
        this.octaveList.append(row);
      }
      const w = s.weights[i];
      // Only the pictures fade: the label stays readable (and says the weight).
      (row.querySelector('.lab-row') as HTMLElement).style.opacity = String(0.3 + 0.7 * w);
      row.classList.toggle('lab-removed', w < 1);
      const label = `Octave ${i + 1}: f = ${fmt(s.frequencies[i])}, a = ${fmt(s.amplitudes[i])}` +
        (w < 1 ? ` — band-limit weight ${w > 0.995 ? '> 0.99' : fmt(w, 2)}${w === 0 ? ' (removed at this pixel)' : ''}` : '');
      row.querySelector('.lab-octave-label')!.textContent = label;
      const [plot, tile] = row.querySelectorAll('canvas');
      plot.setAttribute('aria-label', `${label}, along the line`);
      tile.setAttribute('aria-label', `${label}, 2D tile over the model’s central plane`);
      const ctx = prepareCanvas(plot, plotWidth, ROW_HEIGHT);
      if (ctx) drawPlot(ctx, plotWidth, ROW_HEIGHT, { x: s.x, breaks: s.breaks, series: [{ values, color: w < 1 ? LAB_COLORS.text : LAB_COLORS.blue }], y: [-range, range], labels: false });
      if (tile.dataset.key !== tiles.key) {
        tile.dataset.key = tiles.key;
        tile.width = OCTAVE_TILE;
        tile.height = OCTAVE_TILE;
        const tctx = tile.getContext('2d');
        const a = s.amplitudes[i];
        const values = tiles.values;
        if (tctx) drawTile(tctx, OCTAVE_TILE, -a, a, (u, v) => values[Math.floor(v * OCTAVE_TILE) * OCTAVE_TILE + Math.floor(u * OCTAVE_TILE)][i] ?? 0);
      }
    });
  }

  private tileCache: { key: string; values: number[][] } | null = null;

  /** Every octave's term on an OCTAVE_TILE² grid of the central plane (row-major from v = 0), computed once per noise change. */
  private octaveTiles(): { key: string; values: number[][] } {
    const params = this.host.session.store.peek();
    const o = fractalOptions(params);
    const time = this.host.app.time;
    const bounds = this.host.app.modelBounds;
    const key = JSON.stringify([o, params.noiseSpace, params.noiseScale, params.noiseOffset, params.noiseFlow, time, bounds?.radius]);
    if (this.tileCache?.key === key) return this.tileCache;
    const values: number[][] = [];
    for (let j = 0; j < OCTAVE_TILE; j++)
      for (let i = 0; i < OCTAVE_TILE; i++) {
        const p = noiseSpacePoint([((i + 0.5) / OCTAVE_TILE) * 2 - 1, ((j + 0.5) / OCTAVE_TILE) * 2 - 1, 0], params, time, bounds);
        values.push(octaveTerms(p[0], p[1], p[2], o));
      }
    this.tileCache = { key, values };
    return this.tileCache;
  }

  private renderSums(s: LabSeries, width: number): void {
    const plot = (canvas: HTMLCanvasElement, series: Series[], y?: [number, number]) => {
      const ctx = prepareCanvas(canvas, width, PLOT_HEIGHT);
      if (ctx) drawPlot(ctx, width, PLOT_HEIGHT, { x: s.x, breaks: s.breaks, series, y });
    };
    const limited = s.bandLimited.some((v, j) => Math.abs(v - s.fbm[j]) > 1e-9);
    plot(this.sums.fbm, [
      { values: s.fbm, color: LAB_COLORS.accent },
      ...(limited ? [{ values: s.bandLimited, color: LAB_COLORS.text, dash: [4, 3] }] : []),
      ...(s.gpu ? [{ values: s.gpu.fbm, color: LAB_COLORS.blue, dots: true }] : []),
    ]);
    plot(this.sums.turbulence, [{ values: s.turbulence, color: LAB_COLORS.green }]);
    plot(this.sums.marble, [{ values: s.marble, color: LAB_COLORS.pink }], [0, 1]);
    const range = (v: number[]) => (v.length ? `${fmt(Math.min(...v), 2)} … ${fmt(Math.max(...v), 2)}` : '—');
    const kept = s.weights.filter((w) => w > 0).length;
    const pixel = s.footprintAt === 'pointer' ? 'at the pointer’s pixel' : 'at a pixel in the middle of the model';
    const agree = s.gpu && s.gpu.fbm.length
      ? ` The GPU’s fBm differs from the CPU’s band-limited one by at most ${small(Math.max(...s.gpu.fbm.map((g, j) => Math.abs(g - s.bandLimited[j]))))}.`
      : '';
    this.sums.caption.textContent =
      `Along the line: fBm ${range(s.fbm)}, turbulence ${range(s.turbulence)}, marble ${range(s.marble)}. ` +
      `Band-limiting keeps ${kept} of ${s.weights.length} octaves ${pixel}.${agree}`;
  }

  private renderBump(s: LabSeries, width: number, params: ReturnType<LabHost['session']['store']['peek']>): void {
    const f = params.bumpFractal === 'fbm' ? s.fbm : params.bumpFractal === 'marble' ? s.marble : s.turbulence;
    const t = params.bumpThreshold;
    const on = params.bumpThresholdOn;
    const ctx = prepareCanvas(this.bump.plot, width, PLOT_HEIGHT + 16);
    if (ctx)
      drawPlot(ctx, width, PLOT_HEIGHT + 16, {
        x: s.x,
        breaks: s.breaks,
        series: [
          { values: f, color: LAB_COLORS.text, width: 1 },
          { values: s.height, color: LAB_COLORS.accent, width: 2 },
        ],
        levels: on ? [{ y: t, color: LAB_COLORS.accent, dash: [4, 3], label: `threshold ${fmt(t)}` }] : [],
        below: on ? { values: f, level: t, color: LAB_COLORS.shade } : undefined,
      });
    const below = f.filter((v) => on && v < t).length / Math.max(1, f.length);
    this.bump.caption.textContent = on
      ? `h = min(${fmt(t)}, ${params.bumpFractal}): the bump keeps only the shaded valleys below the threshold, ${Math.round(100 * below)} % of the line${params.bumpOn ? '' : ' (the bump is off)'}.`
      : `No threshold: h = ${params.bumpFractal} everywhere, so every point is perturbed (the thesis' "polluted" look)${params.bumpOn ? '' : ' (the bump is off)'}.`;
  }

  private fig3Key = '';

  private renderFig3(params: ReturnType<LabHost['session']['store']['peek']>): void {
    const key = JSON.stringify(params);
    if (key === this.fig3Key) return;
    this.fig3Key = key;
    try {
      const v = variantSource(params);
      this.fig3.patina.replaceChildren(el('code', {}, `// entry/mesh.frag.glsl main()\n${v.callSite}\n\n${v.functions}`));
      this.fig3.note.textContent =
        (v.compiled ? '' : 'No layer reads the noise now, so no program compiles it: this is what a layer would compile. ') +
        'cnoise is glsl-noise’s classic 3D Perlin noise (noise/perlin.glsl). Patina’s loop is the thesis’ with the sum of the values (fBm) beside the sum of their absolute values (turbulence), a band-limit weight and a seed’s lattice.';
    } catch (e) {
      this.fig3.patina.replaceChildren(el('code', {}, `(the shader source could not be assembled: ${e instanceof Error ? e.message : String(e)})`));
    }
  }
}
