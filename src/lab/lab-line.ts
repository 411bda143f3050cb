// The noise lab's current sample line, shared by patina.lab() (first-paint chunk) and the lab
// panel (lazy chunk): the line the user drew, or the default through the model centre along x.
// Kept here, outside the panel, so lab() answers for the same line whether the panel is open or not.

import { DEFAULT_LAB_LINE, type LabLine } from './series';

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
