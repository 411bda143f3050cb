// Where the inspector's card goes: a free rectangle of the window that overlaps none of the
// obstacles (the control panel, the toolbar, and a square around the crosshair big enough to
// hold the start of the next drag), chosen to show as much of the card as it can. Pure: rects in.

export interface Rect { left: number; top: number; right: number; bottom: number }

export interface Placement { left: number; top: number; maxWidth: number; maxHeight: number }

/** Half the side of the square around the crosshair the card keeps clear (CSS px): the crosshair and where a drag after the click starts. */
export const CROSSHAIR_CLEARANCE = 96;
/** A free rectangle as wide as the card wins over wider-showing ones if it is at least this tall (or as tall as the card). */
export const MIN_HEIGHT = 200;
/** The card's distance from the window's edges and the obstacles (CSS px). */
export const MARGIN = 8;

const overlaps = (a: Rect, b: Rect): boolean => a.left < b.right && b.left < a.right && a.top < b.bottom && b.top < a.bottom;
const grow = (r: Rect, d: number): Rect => ({ left: r.left - d, top: r.top - d, right: r.right + d, bottom: r.bottom + d });

/**
 * The card's place: inside `viewport` less MARGIN, clear of every obstacle (grown by MARGIN).
 * Candidates are the rectangles between the obstacles' edges. One that shows the card's whole
 * width (every column: GPU beside CPU) and at least MIN_HEIGHT of it wins; among equals, the one
 * showing the most of a `card`-sized box (the card scrolls inside the rest), then the one nearest `near`.
 * Null when no free rectangle exists.
 */
export function placeCard(card: { width: number; height: number }, viewport: { width: number; height: number }, obstacles: readonly Rect[], near: { x: number; y: number }): Placement | null {
  const bounds: Rect = { left: MARGIN, top: MARGIN, right: viewport.width - MARGIN, bottom: viewport.height - MARGIN };
  const blocks = obstacles.filter((o) => o.right > o.left && o.bottom > o.top).map((o) => grow(o, MARGIN));
  const clampX = (v: number) => Math.min(bounds.right, Math.max(bounds.left, v));
  const clampY = (v: number) => Math.min(bounds.bottom, Math.max(bounds.top, v));
  const xs = [...new Set([bounds.left, bounds.right, ...blocks.flatMap((b) => [b.left, b.right]).map(clampX)])].sort((a, b) => a - b);
  const ys = [...new Set([bounds.top, bounds.bottom, ...blocks.flatMap((b) => [b.top, b.bottom]).map(clampY)])].sort((a, b) => a - b);
  let best: { rect: Rect; columns: boolean; shown: number; distance: number } | null = null;
  for (let i = 0; i < xs.length; i++)
    for (let j = i + 1; j < xs.length; j++)
      for (let k = 0; k < ys.length; k++)
        for (let l = k + 1; l < ys.length; l++) {
          const rect: Rect = { left: xs[i], right: xs[j], top: ys[k], bottom: ys[l] };
          if (blocks.some((b) => overlaps(rect, b))) continue;
          const w = Math.min(card.width, rect.right - rect.left);
          const h = Math.min(card.height, rect.bottom - rect.top);
          const shown = w * h;
          const columns = w >= card.width && h >= Math.min(card.height, MIN_HEIGHT);
          // The card sits in the rect's corner nearest `near`: its distance from it breaks ties.
          const cx = near.x < (rect.left + rect.right) / 2 ? rect.left + w / 2 : rect.right - w / 2;
          const cy = near.y < (rect.top + rect.bottom) / 2 ? rect.top + h / 2 : rect.bottom - h / 2;
          const distance = Math.hypot(cx - near.x, cy - near.y);
          const better = !best || (columns !== best.columns ? columns
            : shown > best.shown + 0.5 || (Math.abs(shown - best.shown) <= 0.5 && distance < best.distance));
          if (better) best = { rect, columns, shown, distance };
        }
  if (!best) return null;
  const { rect } = best;
  const maxWidth = rect.right - rect.left;
  const maxHeight = rect.bottom - rect.top;
  const w = Math.min(card.width, maxWidth);
  const h = Math.min(card.height, maxHeight);
  return {
    left: near.x < (rect.left + rect.right) / 2 ? rect.left : rect.right - w,
    top: near.y < (rect.top + rect.bottom) / 2 ? rect.top : rect.bottom - h,
    maxWidth,
    maxHeight,
  };
}

/** The square around the crosshair at (x, y) that the card keeps clear. */
export function crosshairZone(x: number, y: number): Rect {
  return { left: x - CROSSHAIR_CLEARANCE, top: y - CROSSHAIR_CLEARANCE, right: x + CROSSHAIR_CLEARANCE, bottom: y + CROSSHAIR_CLEARANCE };
}
