// How much of the canvas the control panel covers, told to the app so it frames the model in the
// rest (app.setViewInsets). On a desktop the panel is a column on the right: the covered width is
// from its left edge to the canvas' right edge, and the toolbar above covers the top. Collapsed to its title, hidden (key H), or laid
// out as a bottom sheet (phones), it covers nothing worth framing around.

export interface Rect {
  left: number;
  right: number;
  top: number;
  bottom: number;
  width: number;
  height: number;
}

/**
 * CSS pixels of `canvas` covered on the right by a panel at `panel` (null: hidden or collapsed).
 * Only a panel that sits in the canvas' right half counts: a bottom sheet spans the width.
 */
export function coveredRight(panel: Rect | null, canvas: Rect): number {
  if (!panel || panel.width <= 0 || panel.height <= 0 || canvas.width <= 0) return 0;
  if (panel.left < canvas.left + canvas.width / 2) return 0;
  if (panel.bottom <= canvas.top || panel.top >= canvas.bottom) return 0;
  return Math.max(0, canvas.right - panel.left);
}

/** CSS pixels of `canvas` covered on the left by a panel at `panel` (the noise lab): only one in the canvas' left half counts. */
export function coveredLeft(panel: Rect | null, canvas: Rect): number {
  if (!panel || panel.width <= 0 || panel.height <= 0 || canvas.width <= 0) return 0;
  if (panel.right > canvas.left + canvas.width / 2) return 0;
  if (panel.bottom <= canvas.top || panel.top >= canvas.bottom) return 0;
  return Math.max(0, panel.right - canvas.left);
}

/**
 * CSS pixels of `canvas` covered at the top by a toolbar at `toolbar`, counted only beside a side
 * panel (a desktop layout): on a phone the toolbar and the bottom sheet leave the framing alone.
 */
export function coveredTop(toolbar: Rect | null, canvas: Rect, right: number): number {
  if (!toolbar || right <= 0 || toolbar.width <= 0 || toolbar.height <= 0) return 0;
  if (toolbar.top > canvas.top + canvas.height / 2) return 0;
  return Math.max(0, Math.min(canvas.height / 2, toolbar.bottom - canvas.top));
}

export interface PanelInsetsOptions {
  panel: HTMLElement;
  canvas: HTMLElement;
  /** The toolbar over the canvas' top, if any. */
  toolbar?: HTMLElement;
  /** Whether the panel shows its controls (not collapsed to its title bar). */
  isOpen: () => boolean;
  onChange: (insets: { right: number; top: number }) => void;
}

/**
 * Measures the panel now and whenever it or the canvas changes size (opening, collapsing, H,
 * window resizes); the caller also calls update() after an open/close, which changes no width.
 */
export function watchPanelInsets(options: PanelInsetsOptions): { update(): void; dispose(): void } {
  const { panel, canvas, toolbar, isOpen, onChange } = options;
  let last = '';
  const update = (): void => {
    const shown = !panel.hidden && isOpen();
    const box = canvas.getBoundingClientRect();
    const right = Math.round(coveredRight(shown ? panel.getBoundingClientRect() : null, box));
    const top = Math.round(coveredTop(toolbar && !toolbar.hidden ? toolbar.getBoundingClientRect() : null, box, right));
    const key = `${right},${top}`;
    if (key === last) return;
    last = key;
    onChange({ right, top });
  };
  const ro = typeof ResizeObserver === 'undefined' ? null : new ResizeObserver(update);
  ro?.observe(panel);
  if (toolbar) ro?.observe(toolbar);
  ro?.observe(canvas);
  window.addEventListener('resize', update);
  update();
  return {
    update,
    dispose: () => {
      ro?.disconnect();
      window.removeEventListener('resize', update);
    },
  };
}

/**
 * Keeps the CSS variable --toolbar-bottom (px from the window's top) at the toolbar's bottom edge,
 * however many rows it wraps to: the panels on the left (noise lab, tours, compare chooser) sit
 * under it (ui/style.css).
 */
export function watchToolbarBottom(toolbar: HTMLElement): () => void {
  const update = (): void => document.documentElement.style.setProperty('--toolbar-bottom', `${Math.round(toolbar.getBoundingClientRect().bottom)}px`);
  const ro = typeof ResizeObserver === 'undefined' ? null : new ResizeObserver(update);
  ro?.observe(toolbar);
  window.addEventListener('resize', update);
  update();
  return () => {
    ro?.disconnect();
    window.removeEventListener('resize', update);
  };
}
