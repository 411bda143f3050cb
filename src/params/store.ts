// Typed parameter values with clamping and change notification. No DOM, no GL.

import { PARAMS, cloneValue, defaults, type ParamValue, type Params } from './schema';
import { checkPartial, type CheckedPartial } from './validate';

export type Listener = (changed: ReadonlySet<string>, params: Readonly<Params>) => void;

function same(a: ParamValue, b: ParamValue): boolean {
  if (Array.isArray(a) && Array.isArray(b)) return a.every((x, i) => x === b[i]);
  return a === b;
}

export class ParamStore {
  private values: Params = defaults();
  private listeners = new Set<Listener>();

  get(): Params {
    return Object.fromEntries(Object.entries(this.values).map(([k, v]) => [k, cloneValue(v)]));
  }

  /** Read without copying, for the renderer's hot path. */
  peek(): Readonly<Params> {
    return this.values;
  }

  /**
   * Applies the valid part of `partial` (clamping out-of-range numbers) and reports what was
   * refused. Callers that must be all-or-nothing (postMessage, import) check the result first.
   */
  set(partial: unknown): CheckedPartial {
    const checked = checkPartial(partial);
    const changed = new Set<string>();
    for (const [id, v] of Object.entries(checked.values)) {
      if (!same(this.values[id], v)) {
        this.values[id] = cloneValue(v);
        changed.add(id);
      }
    }
    if (changed.size) this.emit(changed);
    return checked;
  }

  reset(ids?: readonly string[]): void {
    const d = defaults();
    const partial = Object.fromEntries((ids ?? PARAMS.map((p) => p.id)).map((id) => [id, d[id]]));
    this.set(partial);
  }

  subscribe(listener: Listener): () => void {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  }

  private emit(changed: Set<string>): void {
    for (const l of this.listeners) l(changed, this.values);
  }
}
