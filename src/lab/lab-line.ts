// The noise lab's current sample line, shared by patina.lab() (first-paint chunk) and the lab
// panel (lazy chunk): the line the user drew, or the default through the model centre along x.
// Kept here, outside the panel, so lab() answers for the same line whether the panel is open or not.

/** A segment in normalised model space, from `a` to `b`. */
export interface LabLine {
  readonly a: readonly [number, number, number];
  readonly b: readonly [number, number, number];
}

/** Through the model centre along x, across the whole unit bounding sphere. */
export const DEFAULT_LAB_LINE: LabLine = Object.freeze({ a: Object.freeze([-1, 0, 0] as const), b: Object.freeze([1, 0, 0] as const) });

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
