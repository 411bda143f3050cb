// The noise lab's lines on the model, on the canvas side: the scanline follows the pointer over
// the canvas, "Draw on the model" turns the next drag on the canvas into a line (instead of an
// orbit), and an overlay draws the current line over the model so a learner sees where the plots
// come from. Part of the lab's lazy chunk; the numbers come from current-series.ts.

import type { LabLine, LabLineState } from './lab-line';

const SVG = 'http://www.w3.org/2000/svg';
/** A drawn line shorter than this (CSS px) is a click, not a line. */
const MIN_LINE = 6;

export interface ModelLineToolHost {
  canvas: HTMLCanvasElement;
  line: LabLineState;
  /** The canvas' CSS px from the left that the UI leaves free, [from, to] (the scanline is drawn across them). */
  freeSpan(): [number, number];
  /** Called when drawing starts or ends (the panel's button shows it). */
  onDrawingChange(drawing: boolean): void;
}

export class ModelLineTool {
  private overlay: SVGSVGElement;
  private path: SVGLineElement;
  private dot: SVGCircleElement;
  private armed = false;
  private drag: { from: [number, number]; to: [number, number]; id: number } | null = null;
  private justDrew = false;
  private disposers: (() => void)[] = [];

  constructor(private host: ModelLineToolHost) {
    this.overlay = document.createElementNS(SVG, 'svg');
    this.overlay.classList.add('lab-overlay');
    this.overlay.setAttribute('aria-hidden', 'true');
    this.path = document.createElementNS(SVG, 'line');
    this.dot = document.createElementNS(SVG, 'circle');
    this.dot.setAttribute('r', '4');
    this.overlay.append(this.path, this.dot);
    document.body.append(this.overlay);
    const { canvas } = host;
    const local = (e: PointerEvent): [number, number] => {
      const r = canvas.getBoundingClientRect();
      return [e.clientX - r.left, e.clientY - r.top];
    };
    const onMove = (e: PointerEvent): void => {
      if (this.drag && e.pointerId === this.drag.id) {
        this.drag.to = local(e);
        this.draw();
        return;
      }
      if (e.target !== canvas || this.armed) return;
      const current = host.line.line;
      if (current.kind !== 'scanline') return;
      const [x, y] = local(e);
      host.line.set({ kind: 'scanline', y, x });
    };
    // Capture phase on the window: while armed, the canvas' own handlers (orbit, inspector) never see the drag.
    const onDown = (e: PointerEvent): void => {
      if (!this.armed || e.target !== canvas || e.button !== 0) return;
      e.preventDefault();
      e.stopImmediatePropagation();
      const p = local(e);
      this.drag = { from: p, to: p, id: e.pointerId };
      this.draw();
    };
    const onUp = (e: PointerEvent): void => {
      if (!this.drag || e.pointerId !== this.drag.id) return;
      e.stopImmediatePropagation();
      this.justDrew = true; // the click that follows is the drag's, not an inspection
      const { from } = this.drag;
      const to = local(e);
      this.drag = null;
      this.setArmed(false);
      if (Math.hypot(to[0] - from[0], to[1] - from[1]) >= MIN_LINE) host.line.set({ kind: 'screen', from, to });
      else this.draw();
    };
    const swallowClick = (e: MouseEvent): void => {
      if (e.target === canvas && (this.armed || this.justDrew)) e.stopImmediatePropagation();
      this.justDrew = false;
    };
    const onKey = (e: KeyboardEvent): void => {
      if (e.key === 'Escape' && this.armed) {
        e.preventDefault();
        this.drag = null;
        this.setArmed(false);
        this.draw();
      }
    };
    const listen = <K extends keyof WindowEventMap>(type: K, fn: (e: WindowEventMap[K]) => void): void => {
      window.addEventListener(type, fn, true);
      this.disposers.push(() => window.removeEventListener(type, fn, true));
    };
    listen('pointermove', onMove);
    listen('pointerdown', onDown);
    listen('pointerup', onUp);
    listen('click', swallowClick);
    listen('keydown', onKey);
    const ro = new ResizeObserver(() => this.draw());
    ro.observe(canvas);
    this.disposers.push(() => ro.disconnect(), host.line.subscribe(() => this.draw()));
    this.draw();
  }

  get drawing(): boolean {
    return this.armed;
  }

  /** Arms (or disarms) drawing: the next drag on the canvas draws the line. */
  setArmed(armed: boolean): void {
    if (this.armed === armed) return;
    this.armed = armed;
    this.host.canvas.classList.toggle('lab-drawing', armed);
    this.host.onDrawingChange(armed);
  }

  dispose(): void {
    this.setArmed(false);
    for (const d of this.disposers) d();
    this.overlay.remove();
  }

  /** The overlay over the canvas: the scanline, the drawn line (or the one being drawn) and the pointer's pixel. */
  private draw(): void {
    const r = this.host.canvas.getBoundingClientRect();
    Object.assign(this.overlay.style, { left: `${r.left}px`, top: `${r.top}px`, width: `${r.width}px`, height: `${r.height}px` });
    this.overlay.setAttribute('viewBox', `0 0 ${r.width} ${r.height}`);
    const shown = this.drag ? { kind: 'screen' as const, from: this.drag.from, to: this.drag.to } : this.host.line.line;
    const segment = segmentOf(shown, this.host.freeSpan());
    this.overlay.classList.toggle('lab-overlay-hidden', !segment);
    if (!segment) return;
    const [[x1, y1], [x2, y2], dot] = segment;
    this.path.setAttribute('x1', String(x1));
    this.path.setAttribute('y1', String(y1));
    this.path.setAttribute('x2', String(x2));
    this.path.setAttribute('y2', String(y2));
    this.dot.style.display = dot ? '' : 'none';
    if (dot) {
      this.dot.setAttribute('cx', String(dot[0]));
      this.dot.setAttribute('cy', String(dot[1]));
    }
  }
}

/** The overlay's segment (canvas CSS px) and the pointer dot, or null for the plane line (it is on the lab's map). */
function segmentOf(line: LabLine, [from, to]: [number, number]): [[number, number], [number, number], [number, number] | null] | null {
  if (line.kind === 'scanline') return [[from, line.y], [to, line.y], line.x === undefined ? null : [line.x, line.y]];
  if (line.kind === 'screen') return [[line.from[0], line.from[1]], [line.to[0], line.to[1]], [line.to[0], line.to[1]]];
  return null;
}
