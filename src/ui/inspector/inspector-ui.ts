// The pixel inspector on the page (a lazy chunk, loaded by the toolbar's "Inspect pixel" button):
// a crosshair over the canvas — a click without a drag puts it on a pixel, arrow keys move it one
// pixel (Shift: ten), Enter or Space inspects — and a card with the pixel's values, GPU beside CPU
// (card.ts). Escape closes the card, a second press of the button leaves the inspector.

import './inspector.css';
import type { App } from '../../app';
import type { ParamStore } from '../../params/store';
import { inspectAt } from '../../inspect/inspect';
import { renderCard } from './card';
import { crosshairZone, placeCard, type Rect } from './placement';

/** Pointer travel (CSS px) below which a press on the canvas is a click, not an orbit drag. */
const CLICK_SLOP = 4;

export class InspectorUi {
  private readonly crosshair: HTMLDivElement;
  private readonly card: HTMLElement;
  private x: number;
  private y: number;
  private down: { x: number; y: number } | null = null;
  private busy = false;
  private readonly cleanups: (() => void)[] = [];

  constructor(
    private app: App,
    private store: ParamStore,
    private stage: HTMLElement,
    private canvas: HTMLCanvasElement,
    private button: HTMLButtonElement,
  ) {
    this.x = Math.round(canvas.clientWidth / 2);
    this.y = Math.round(canvas.clientHeight / 2);
    this.crosshair = Object.assign(document.createElement('div'), { className: 'inspector-crosshair', tabIndex: 0 });
    this.crosshair.setAttribute('role', 'button');
    this.card = Object.assign(document.createElement('section'), { className: 'inspector-card', id: 'inspector-card', tabIndex: 0, hidden: true });
    this.card.setAttribute('aria-label', 'Pixel inspector');
    this.crosshair.setAttribute('aria-controls', this.card.id);
    stage.append(this.crosshair, this.card);
    this.place();

    const onDown = (e: PointerEvent) => (this.down = { x: e.clientX, y: e.clientY });
    const onUp = (e: PointerEvent) => {
      const d = this.down;
      this.down = null;
      if (!d || Math.hypot(e.clientX - d.x, e.clientY - d.y) > CLICK_SLOP) return;
      const r = this.canvas.getBoundingClientRect();
      this.moveTo(e.clientX - r.left, e.clientY - r.top);
      void this.inspect();
    };
    canvas.addEventListener('pointerdown', onDown);
    canvas.addEventListener('pointerup', onUp);
    this.cleanups.push(() => canvas.removeEventListener('pointerdown', onDown), () => canvas.removeEventListener('pointerup', onUp));
    this.crosshair.addEventListener('keydown', (e) => this.onKey(e));
    this.card.addEventListener('keydown', (e) => {
      if (e.key === 'Escape') this.closeCard(true);
    });
    button.setAttribute('aria-pressed', 'true');
    this.crosshair.focus();
  }

  private onKey(e: KeyboardEvent): void {
    const step = e.shiftKey ? 10 : 1;
    const moves: Record<string, [number, number]> = { ArrowLeft: [-step, 0], ArrowRight: [step, 0], ArrowUp: [0, -step], ArrowDown: [0, step] };
    const move = moves[e.key];
    if (move) {
      this.moveTo(this.x + move[0], this.y + move[1]);
    } else if (e.key === 'Enter' || e.key === ' ') {
      void this.inspect();
    } else if (e.key === 'Escape') {
      this.closeCard(false);
    } else return;
    e.preventDefault();
    e.stopPropagation(); // the orbit controls' keys must not move the camera meanwhile
  }

  private moveTo(x: number, y: number): void {
    this.x = Math.min(Math.max(0, Math.round(x)), Math.max(0, this.canvas.clientWidth - 1));
    this.y = Math.min(Math.max(0, Math.round(y)), Math.max(0, this.canvas.clientHeight - 1));
    this.place();
  }

  private place(): void {
    const r = this.canvas.getBoundingClientRect();
    const s = this.stage.getBoundingClientRect();
    this.crosshair.style.left = `${r.left - s.left + this.x}px`;
    this.crosshair.style.top = `${r.top - s.top + this.y}px`;
    this.crosshair.setAttribute('aria-label', `Inspector crosshair at ${this.x}, ${this.y}: arrow keys move it, Enter inspects this pixel`);
  }

  /** Inspects the crosshair's pixel and shows the card. */
  async inspect(): Promise<void> {
    if (this.busy) return;
    this.busy = true;
    this.card.hidden = false;
    this.card.setAttribute('aria-busy', 'true');
    try {
      const result = await inspectAt(this.app, this.store.get(), this.x, this.y);
      renderCard(this.card, result, () => this.closeCard(true));
      this.placeCard();
    } catch (e) {
      this.card.replaceChildren(Object.assign(document.createElement('p'), { textContent: `Could not inspect this pixel: ${e instanceof Error ? e.message : String(e)}` }));
    } finally {
      this.card.removeAttribute('aria-busy');
      this.busy = false;
    }
  }

  /**
   * Puts the card where it covers neither the control panel, the toolbar, the noise lab or tour
   * panel, nor the crosshair and the square around it where a drag after the click starts
   * (placement.ts), fully in the window; where it does not fit whole it gets the free rectangle
   * that shows most of it, and scrolls.
   */
  private placeCard(): void {
    const card = this.card;
    Object.assign(card.style, { left: '0px', top: '0px', maxWidth: 'none', maxHeight: 'none' });
    const natural = card.getBoundingClientRect();
    const cross = this.crosshair.getBoundingClientRect();
    const x = cross.left + cross.width / 2;
    const y = cross.top + cross.height / 2;
    const obstacles: Rect[] = [crosshairZone(x, y)];
    // The panels drawn over the card (hidden ones measure 0 × 0 and are skipped).
    for (const e of document.querySelectorAll('#panel, #toolbar, .lab-panel, .tour-panel')) obstacles.push(e.getBoundingClientRect());
    const place = placeCard({ width: natural.width, height: natural.height }, { width: window.innerWidth, height: window.innerHeight }, obstacles, { x, y });
    if (!place) return void Object.assign(card.style, { left: '', top: '', maxWidth: '', maxHeight: '' }); // no free room: the stylesheet's place
    Object.assign(card.style, { left: `${place.left}px`, top: `${place.top}px`, maxWidth: `${place.maxWidth}px`, maxHeight: `${place.maxHeight}px` });
  }

  private closeCard(refocus: boolean): void {
    this.card.hidden = true;
    if (refocus) this.crosshair.focus();
  }

  dispose(): void {
    for (const c of this.cleanups) c();
    this.crosshair.remove();
    this.card.remove();
    this.button.setAttribute('aria-pressed', 'false');
    this.button.focus();
  }
}

let current: InspectorUi | null = null;

/** The toolbar button: turns the inspector on (crosshair at the canvas centre) or off. */
export function toggleInspector(app: App, store: ParamStore, stage: HTMLElement, canvas: HTMLCanvasElement, button: HTMLButtonElement): void {
  if (current) {
    current.dispose();
    current = null;
    return;
  }
  current = new InspectorUi(app, store, stage, canvas, button);
}
