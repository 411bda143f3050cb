import { describe, expect, it } from 'vitest';
import { crosshairZone, placeCard, MARGIN, type Rect } from '../../../../src/ui/inspector/placement';

const rectOf = (p: { left: number; top: number }, w: number, h: number): Rect => ({ left: p.left, top: p.top, right: p.left + w, bottom: p.top + h });
const overlaps = (a: Rect, b: Rect) => a.left < b.right && b.left < a.right && a.top < b.bottom && b.top < a.bottom;

describe('placeCard', () => {
  const viewport = { width: 1100, height: 700 };
  const panel: Rect = { left: 1100 - 8 - 300, top: 8, right: 1092, bottom: 692 };
  const toolbar: Rect = { left: 0, top: 0, right: 760, bottom: 44 };

  it('at 1100×700 with the pixel left of centre: clear of the panel, the toolbar and the crosshair, inside the window', () => {
    for (const x of [150, 300, 420, 520]) {
      const zone = crosshairZone(x, 350);
      const card = { width: 600, height: 900 };
      const p = placeCard(card, viewport, [zone, panel, toolbar], { x, y: 350 })!;
      const shown = rectOf(p, Math.min(card.width, p.maxWidth), Math.min(card.height, p.maxHeight));
      for (const o of [zone, panel, toolbar]) expect(overlaps(shown, o), `x ${x}: ${JSON.stringify(shown)} vs ${JSON.stringify(o)}`).toBe(false);
      expect(shown.left).toBeGreaterThanOrEqual(MARGIN);
      expect(shown.top).toBeGreaterThanOrEqual(MARGIN);
      expect(shown.right).toBeLessThanOrEqual(viewport.width - MARGIN);
      expect(shown.bottom).toBeLessThanOrEqual(viewport.height - MARGIN);
    }
  });

  it('a card that fits whole somewhere is shown whole, near the crosshair', () => {
    const zone = crosshairZone(200, 300);
    const p = placeCard({ width: 200, height: 150 }, viewport, [zone, panel], { x: 200, y: 300 })!;
    expect(p.maxWidth).toBeGreaterThanOrEqual(200);
    expect(p.maxHeight).toBeGreaterThanOrEqual(150);
    const shown = rectOf(p, 200, 150);
    expect(overlaps(shown, zone) || overlaps(shown, panel)).toBe(false);
    expect(Math.hypot((shown.left + shown.right) / 2 - 200, (shown.top + shown.bottom) / 2 - 300)).toBeLessThan(300);
  });

  it('prefers the free rectangle that shows most of a big card', () => {
    // The crosshair at the far left: the room to its right is the largest.
    const zone = crosshairZone(60, 350);
    const p = placeCard({ width: 560, height: 2000 }, viewport, [zone, panel], { x: 60, y: 350 })!;
    expect(p.left).toBeGreaterThanOrEqual(zone.right);
    expect(p.maxHeight).toBe(700 - 2 * MARGIN);
  });

  it('no free room: null', () => {
    expect(placeCard({ width: 100, height: 100 }, { width: 100, height: 100 }, [{ left: 0, top: 0, right: 100, bottom: 100 }], { x: 50, y: 50 })).toBeNull();
  });

  it('prefers a rectangle that shows every column (the whole width) over a taller, narrower one', () => {
    const zone = crosshairZone(430, 350);
    const p = placeCard({ width: 615, height: 900 }, viewport, [zone, panel, toolbar], { x: 430, y: 350 })!;
    expect(p.maxWidth).toBeGreaterThanOrEqual(615);
    expect(p.maxHeight).toBeGreaterThanOrEqual(200);
  });
});
