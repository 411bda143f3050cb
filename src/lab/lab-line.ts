// The noise lab's current sample line, shared by patina.lab() (first-paint chunk) and the lab
// panel (lazy chunk). Three kinds:
//   - a segment on the model's central plane (normalised model space, z = 0), picked on the lab's
//     map — the default runs through the model centre along x;
//   - the scanline under the pointer: a row of the canvas, sampled on the model where it covers it;
//   - a line drawn on the model: a canvas segment, sampled on the model where it covers it.
// Kept here, outside the panel, so lab() answers for the same line whether the panel is open or not.

/** A segment in normalised model space, from `a` to `b`, on (or off) the central plane. */
export interface PlaneLine {
  readonly kind?: 'plane';
  readonly a: readonly [number, number, number];
  readonly b: readonly [number, number, number];
}

/** Row `y` of the canvas (CSS px from the top); `x` is the pointer on it (the band-limit weights' pixel), if any. */
export interface ScanLine {
  readonly kind: 'scanline';
  readonly y: number;
  readonly x?: number;
}

/** A segment drawn on the canvas (CSS px), `from` → `to`; the weights are those at `to`, where the pointer let go. */
export interface ScreenLine {
  readonly kind: 'screen';
  readonly from: readonly [number, number];
  readonly to: readonly [number, number];
}

export type LabLine = PlaneLine | ScanLine | ScreenLine;
/** The lines sampled on the model's surface (through the GPU), not on the plane. */
export type SurfaceLine = ScanLine | ScreenLine;

export const isSurfaceLine = (line: LabLine): line is SurfaceLine => line.kind === 'scanline' || line.kind === 'screen';

/** Through the model centre along x, across the whole unit bounding sphere. */
export const DEFAULT_LAB_LINE: PlaneLine = Object.freeze({ a: Object.freeze([-1, 0, 0] as const), b: Object.freeze([1, 0, 0] as const) });

export class LabLineState {
  private current: LabLine = DEFAULT_LAB_LINE;
  private listeners = new Set<(line: LabLine) => void>();

  get line(): LabLine {
    return this.current;
  }

  set(line: LabLine | null): void {
    this.current = line ?? DEFAULT_LAB_LINE;
    for (const l of [...this.listeners]) l(this.current);
  }

  subscribe(listener: (line: LabLine) => void): () => void {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  }
}
