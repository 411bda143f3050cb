// Public input types of the loader (re-exported by load.ts).

export interface InputFile {
  /** Relative path as dropped, e.g. "Box/Box0.bin" or "Box0.bin". */
  name: string;
  bytes: Uint8Array;
}

/** A URL (relative, or absolute http/https) or the files of a drag-and-drop. */
export type ModelSource = string | InputFile[];

export interface LoadOptions {
  /** Called with a fraction 0..1 and a short label while the model is read; may be called often. */
  onProgress?: (fraction: number, label: string) => void;
  /** Replaces the global fetch (tests, custom headers). */
  fetch?: typeof fetch;
  /** Base for relative URLs; defaults to the page location when there is one. */
  baseUrl?: string;
}

/** Progress reporter with the callback's errors contained (a broken progress bar must not fail a load). */
export type Progress = (fraction: number, label: string) => void;

export function makeProgress(cb?: (fraction: number, label: string) => void): Progress {
  let last = 0;
  return (fraction, label) => {
    if (!cb) return;
    // Monotonic and clamped, so a bar never jumps backwards between stages.
    last = Math.max(last, Math.min(1, Math.max(0, Number.isFinite(fraction) ? fraction : 0)));
    try {
      cb(last, label);
    } catch {
      /* ignore */
    }
  };
}
