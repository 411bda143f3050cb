/**
 * Input → OrbitCamera (DOM events, no GL).
 *
 * Pointer Events cover mouse, pen and touch:
 *  - one pointer drag            → rotate (rotateSpeed °/px, default 0.4)
 *  - right/middle button, or shift+drag → pan
 *  - two pointers                → pinch zoom (if zoom enabled) + pan by the midpoint
 *  - wheel                       → zoom, only when zoom is enabled (otherwise the page scrolls)
 *  - double-click                → reset
 * Keyboard (element focused): arrows rotate 5°, shift+arrows pan, +/= and - zoom,
 * PageUp/PageDown zoom, 0 or Home resets.
 *
 * Direction convention is "model-centric": the content follows the pointer, and an arrow key
 * acts like a short drag in that direction (→ turns the model to the right, ↑ tilts it up).
 *
 * The event → action mapping lives in pure functions (keyToAction, dragToAction,
 * wheelToZoomFactor, pinchToActions) so it can be unit tested without a DOM.
 */
import type { OrbitCamera, CameraState } from './camera';

export type OrbitAction =
  | { kind: 'rotate'; dYaw: number; dPitch: number }
  | { kind: 'pan'; dx: number; dy: number }
  | { kind: 'zoom'; factor: number }
  | { kind: 'reset' };

export interface OrbitOptions {
  /** Wheel + pinch zoom. false leaves the wheel to the host page. */
  zoom: boolean;
  /** Called after every camera change (the app renders on demand). */
  onChange: () => void;
  /** Degrees per pixel of drag. Default 0.4. */
  rotateSpeed?: number;
}

export const DEFAULT_ROTATE_SPEED = 0.4;
/** Degrees per arrow key press. */
export const KEY_ROTATE_STEP = 5;
/** Pan per shift+arrow press, in camera.pan units (fractions of half the view height). */
export const KEY_PAN_STEP = 0.1;
/** Distance factor per +/- press (zoom in divides by this). */
export const KEY_ZOOM_STEP = 1.1;
/** Distance factor per PageUp/PageDown press. */
export const PAGE_ZOOM_STEP = 1.25;
/** Distance factor per wheel pixel: factor = exp(deltaPx · WHEEL_ZOOM_RATE). */
export const WHEEL_ZOOM_RATE = 0.0015;

export const ORBIT_ARIA_LABEL = '3D view: arrow keys rotate, +/- zoom, shift+arrows pan, 0 resets';

export interface KeyLike {
  key: string;
  shiftKey: boolean;
  ctrlKey?: boolean;
  altKey?: boolean;
  metaKey?: boolean;
}

/**
 * Maps a key press to an action, or null if the key is not handled (the caller must then
 * not preventDefault). Ctrl/Alt/Meta combinations are never handled so browser shortcuts
 * (ctrl +/-/0 page zoom, etc.) keep working.
 */
export function keyToAction(e: KeyLike): OrbitAction | null {
  if (e.ctrlKey || e.altKey || e.metaKey) return null;
  const pan = e.shiftKey;
  switch (e.key) {
    case 'ArrowLeft':
      return pan ? { kind: 'pan', dx: KEY_PAN_STEP, dy: 0 } : { kind: 'rotate', dYaw: KEY_ROTATE_STEP, dPitch: 0 };
    case 'ArrowRight':
      return pan ? { kind: 'pan', dx: -KEY_PAN_STEP, dy: 0 } : { kind: 'rotate', dYaw: -KEY_ROTATE_STEP, dPitch: 0 };
    case 'ArrowUp':
      return pan ? { kind: 'pan', dx: 0, dy: -KEY_PAN_STEP } : { kind: 'rotate', dYaw: 0, dPitch: -KEY_ROTATE_STEP };
    case 'ArrowDown':
      return pan ? { kind: 'pan', dx: 0, dy: KEY_PAN_STEP } : { kind: 'rotate', dYaw: 0, dPitch: KEY_ROTATE_STEP };
    case '+':
    case '=':
      return { kind: 'zoom', factor: 1 / KEY_ZOOM_STEP };
    case '-':
    case '_':
      return { kind: 'zoom', factor: KEY_ZOOM_STEP };
    case 'PageUp':
      return { kind: 'zoom', factor: 1 / PAGE_ZOOM_STEP };
    case 'PageDown':
      return { kind: 'zoom', factor: PAGE_ZOOM_STEP };
    case '0':
    case 'Home':
      return { kind: 'reset' };
    default:
      return null;
  }
}

export type DragMode = 'rotate' | 'pan';

/** Which drag mode a pointerdown starts: right (2) or middle (1) button, or shift → pan. */
export function dragModeFor(e: { button: number; shiftKey: boolean }): DragMode {
  return e.button === 1 || e.button === 2 || e.shiftKey ? 'pan' : 'rotate';
}

/**
 * Converts a pointer movement (CSS px, +y down) into an action.
 * Rotate: dragging right lowers yaw (model turns right), dragging down raises pitch.
 * Pan: content follows the pointer; `viewHeightPx` maps px to camera.pan units (2 px/h per unit).
 */
export function dragToAction(
  mode: DragMode,
  dxPx: number,
  dyPx: number,
  viewHeightPx: number,
  rotateSpeed = DEFAULT_ROTATE_SPEED,
): OrbitAction {
  if (mode === 'rotate') return { kind: 'rotate', dYaw: -dxPx * rotateSpeed, dPitch: dyPx * rotateSpeed };
  const h = viewHeightPx > 0 ? viewHeightPx : 1;
  return { kind: 'pan', dx: (-2 * dxPx) / h, dy: (2 * dyPx) / h };
}

/** Wheel delta → distance factor (>1 zooms out). deltaMode: 0 px, 1 lines, 2 pages. */
export function wheelToZoomFactor(deltaY: number, deltaMode = 0): number {
  const px = deltaMode === 1 ? deltaY * 16 : deltaMode === 2 ? deltaY * 400 : deltaY;
  if (!Number.isFinite(px)) return 1;
  // Clamp one event's effect so a huge delta cannot jump across the whole range.
  return Math.exp(Math.max(-300, Math.min(300, px)) * WHEEL_ZOOM_RATE);
}

type Pt = { x: number; y: number };

/**
 * Two-pointer gesture step: spreading the fingers zooms in (distance factor = before/after
 * spread), moving the midpoint pans like a one-pointer pan drag.
 */
export function pinchToActions(
  a0: Pt, b0: Pt, a1: Pt, b1: Pt,
  viewHeightPx: number,
  zoom: boolean,
): OrbitAction[] {
  const out: OrbitAction[] = [];
  const d0 = Math.hypot(b0.x - a0.x, b0.y - a0.y);
  const d1 = Math.hypot(b1.x - a1.x, b1.y - a1.y);
  if (zoom && d0 > 0 && d1 > 0 && d0 !== d1) out.push({ kind: 'zoom', factor: d0 / d1 });
  const mdx = (a1.x + b1.x - a0.x - b0.x) / 2;
  const mdy = (a1.y + b1.y - a0.y - b0.y) / 2;
  if (mdx !== 0 || mdy !== 0) out.push(dragToAction('pan', mdx, mdy, viewHeightPx));
  return out;
}

function snapshot(s: CameraState): string {
  return `${s.yaw},${s.pitch},${s.distance},${s.fovY},${s.target[0]},${s.target[1]},${s.target[2]}`;
}

/** Applies an action to the camera; returns true if the camera state changed. */
export function applyAction(camera: OrbitCamera, action: OrbitAction): boolean {
  const before = snapshot(camera.state);
  switch (action.kind) {
    case 'rotate': camera.rotate(action.dYaw, action.dPitch); break;
    case 'pan': camera.pan(action.dx, action.dy); break;
    case 'zoom': camera.zoom(action.factor); break;
    case 'reset': camera.reset(); break;
  }
  return snapshot(camera.state) !== before;
}

type Listener = { target: EventTarget; type: string; fn: EventListener; opts?: AddEventListenerOptions };

export class OrbitControls {
  private readonly element: HTMLElement;
  private readonly camera: OrbitCamera;
  private readonly onChange: () => void;
  private readonly rotateSpeed: number;
  private zoomEnabled: boolean;
  private readonly listeners: Listener[] = [];
  private readonly pointers = new Map<number, Pt>();
  private mode: DragMode = 'rotate';
  private disposed = false;
  /** Attributes/styles we changed, restored on dispose. */
  private readonly restore: Array<() => void> = [];

  constructor(element: HTMLElement, camera: OrbitCamera, options: OrbitOptions) {
    this.element = element;
    this.camera = camera;
    this.onChange = options.onChange;
    this.rotateSpeed = options.rotateSpeed ?? DEFAULT_ROTATE_SPEED;
    this.zoomEnabled = options.zoom;

    const prevTouchAction = element.style.touchAction;
    element.style.touchAction = 'none';
    this.restore.push(() => { element.style.touchAction = prevTouchAction; });

    if (!element.hasAttribute('tabindex')) {
      element.tabIndex = 0;
      this.restore.push(() => element.removeAttribute('tabindex'));
    }
    if (!element.hasAttribute('aria-label')) {
      element.setAttribute('aria-label', ORBIT_ARIA_LABEL);
      this.restore.push(() => element.removeAttribute('aria-label'));
    }

    this.listen(element, 'pointerdown', (e) => this.onPointerDown(e as PointerEvent));
    this.listen(element, 'pointermove', (e) => this.onPointerMove(e as PointerEvent));
    this.listen(element, 'pointerup', (e) => this.onPointerUp(e as PointerEvent));
    this.listen(element, 'pointercancel', (e) => this.onPointerUp(e as PointerEvent));
    this.listen(element, 'lostpointercapture', (e) => this.onPointerUp(e as PointerEvent));
    this.listen(element, 'contextmenu', (e) => e.preventDefault());
    this.listen(element, 'dblclick', (e) => { e.preventDefault(); this.apply({ kind: 'reset' }); });
    this.listen(element, 'wheel', (e) => this.onWheel(e as WheelEvent), { passive: false });
    this.listen(element, 'keydown', (e) => this.onKeyDown(e as KeyboardEvent));
  }

  setZoomEnabled(on: boolean): void {
    this.zoomEnabled = on;
  }

  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    for (const l of this.listeners) l.target.removeEventListener(l.type, l.fn, l.opts);
    this.listeners.length = 0;
    for (const id of this.pointers.keys()) this.release(id);
    this.pointers.clear();
    for (const r of this.restore.reverse()) r();
    this.restore.length = 0;
  }

  private listen(target: EventTarget, type: string, fn: EventListener, opts?: AddEventListenerOptions): void {
    target.addEventListener(type, fn, opts);
    this.listeners.push({ target, type, fn, opts });
  }

  private apply(action: OrbitAction): void {
    if (applyAction(this.camera, action)) this.onChange();
  }

  private viewHeight(): number {
    return this.element.clientHeight || 1;
  }

  private release(id: number): void {
    try {
      if (this.element.hasPointerCapture?.(id)) this.element.releasePointerCapture(id);
    } catch {
      /* pointer already gone */
    }
  }

  private onPointerDown(e: PointerEvent): void {
    if (this.pointers.size >= 2 || this.pointers.has(e.pointerId)) return;
    if (e.pointerType === 'mouse' && e.button > 2) return;
    try {
      this.element.setPointerCapture(e.pointerId);
    } catch {
      /* e.g. synthetic events */
    }
    if (this.pointers.size === 0) {
      this.mode = dragModeFor(e);
      this.element.focus?.({ preventScroll: true });
    }
    this.pointers.set(e.pointerId, { x: e.clientX, y: e.clientY });
  }

  private onPointerMove(e: PointerEvent): void {
    const prev = this.pointers.get(e.pointerId);
    if (!prev) return;
    const next = { x: e.clientX, y: e.clientY };
    if (this.pointers.size === 1) {
      this.pointers.set(e.pointerId, next);
      const dx = next.x - prev.x;
      const dy = next.y - prev.y;
      if (dx === 0 && dy === 0) return;
      this.apply(dragToAction(this.mode, dx, dy, this.viewHeight(), this.rotateSpeed));
      return;
    }
    // Two pointers: pinch + two-finger pan, using the other pointer's last position.
    let otherId = -1;
    for (const id of this.pointers.keys()) if (id !== e.pointerId) otherId = id;
    const other = this.pointers.get(otherId)!;
    this.pointers.set(e.pointerId, next);
    const actions = pinchToActions(prev, other, next, other, this.viewHeight(), this.zoomEnabled);
    let changed = false;
    for (const a of actions) changed = applyAction(this.camera, a) || changed;
    if (changed) this.onChange();
  }

  private onPointerUp(e: PointerEvent): void {
    if (!this.pointers.has(e.pointerId)) return;
    this.pointers.delete(e.pointerId);
    if (e.type !== 'lostpointercapture') this.release(e.pointerId);
    // A finger lifted from a pinch: the remaining one continues as a rotate drag
    // from its last known position (no jump).
    if (this.pointers.size === 1) this.mode = 'rotate';
  }

  private onWheel(e: WheelEvent): void {
    // Disabled, or a purely horizontal scroll: leave the wheel to the host page.
    if (!this.zoomEnabled || e.deltaY === 0) return;
    e.preventDefault();
    this.apply({ kind: 'zoom', factor: wheelToZoomFactor(e.deltaY, e.deltaMode) });
  }

  private onKeyDown(e: KeyboardEvent): void {
    const action = keyToAction(e);
    if (!action) return;
    e.preventDefault();
    this.apply(action);
  }
}
