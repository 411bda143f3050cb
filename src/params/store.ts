// Typed parameter values with clamping and change notification. No DOM, no GL.

import { PARAMS, cloneValue, defaults, type ParamId, type ParamValue, type ParamValues, type Params } from './schema';
import { checkPartial, type CheckedPartial } from './validate';

export type Listener = (changed: ReadonlySet<ParamId>, params: Readonly<Params>) => void;

function same(a: ParamValue, b: ParamValue): boolean {
  if (Array.isArray(a) && Array.isArray(b)) return a.every((x, i) => x === b[i]);
  return a === b;
}

export class ParamStore {
  private values: Params = defaults();
  private listeners = new Set<Listener>();

  get(): Params {
    return Object.fromEntries(Object.entries(this.values).map(([k, v]) => [k, cloneValue(v)])) as Params;
  }

  /** Read without copying, for the renderer's hot path. */
  peek(): Readonly<Params> {
    return this.values;
  }

  /**
   * Applies the valid part of `partial` (clamping out-of-range numbers) and reports what was
   * refused. Typed: a mistyped id does not compile. Values are still checked (ranges, integers).
   */
  set(partial: Partial<Params>): CheckedPartial {
    return this.setFromInput(partial);
  }

  /**
   * The same for data from outside (the console, a file, a message): anything may come in, and
   * unknown ids or wrong types are refused. Callers that must be all-or-nothing (postMessage,
   * import) check the result first.
   */
  setFromInput(input: unknown): CheckedPartial {
    const checked = checkPartial(input);
    const changed = new Set<ParamId>();
    const values: ParamValues = this.values;
    for (const [id, v] of Object.entries(checked.values) as [ParamId, ParamValue][]) {
      if (!same(values[id], v)) {
        values[id] = cloneValue(v);
        changed.add(id);
      }
    }
    if (changed.size) this.emit(changed);
    return checked;
  }

  reset(ids?: readonly ParamId[]): void {
    const d: ParamValues = defaults();
    this.setFromInput(Object.fromEntries((ids ?? PARAMS.map((p) => p.id)).map((id) => [id, d[id]])));
  }

  subscribe(listener: Listener): () => void {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  }

  private emit(changed: Set<ParamId>): void {
    for (const l of this.listeners) l(changed, this.values);
  }
}
