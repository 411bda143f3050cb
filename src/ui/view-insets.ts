// How much of the canvas the control panel covers, told to the app so it frames the model in the
// rest (app.setViewInsets). On a desktop the panel is a column on the right: the covered width is
// from its left edge to the canvas' right edge. Collapsed to its title, hidden (key H), or laid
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

export interface PanelInsetsOptions {
  panel: HTMLElement;
  canvas: HTMLElement;
  /** Whether the panel shows its controls (not collapsed to its title bar). */
  isOpen: () => boolean;
  onChange: (right: number) => void;
}

/**
 * Measures the panel now and whenever it or the canvas changes size (opening, collapsing, H,
 * window resizes); the caller also calls update() after an open/close, which changes no width.
 */
export function watchPanelInsets(options: PanelInsetsOptions): { update(): void; dispose(): void } {
  const { panel, canvas, isOpen, onChange } = options;
  let last = -1;
  const update = (): void => {
    const shown = !panel.hidden && isOpen();
    const right = Math.round(coveredRight(shown ? panel.getBoundingClientRect() : null, canvas.getBoundingClientRect()));
    if (right === last) return;
    last = right;
    onChange(right);
  };
  const ro = typeof ResizeObserver === 'undefined' ? null : new ResizeObserver(update);
  ro?.observe(panel);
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
