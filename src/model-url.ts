// The one policy for model references that come from outside (a link's ?model=, a settings file,
// a postMessage `load`, the file fetcher): a bundled model id, a relative URL or an http(s) URL.
// Everything else — javascript:, data:, file:, blob:, control characters, absurd lengths — is
// refused with a reason a person can act on. Pure (no DOM).

export const MAX_MODEL_URL_LENGTH = 2048;

export type ModelRefKind = 'bundled' | 'relative' | 'http';

export type ModelRefCheck = { ok: true; kind: ModelRefKind } | { ok: false; reason: string };

/** Scheme of `ref` in lower case ("https", "javascript", "c" for "C:\…"), or null when relative. */
function scheme(ref: string): string | null {
  const m = /^([a-z][a-z0-9+.-]*):/i.exec(ref);
  return m ? m[1].toLowerCase() : null;
}

/**
 * Classifies a model reference, or says why it is refused. `bundled` lists the bundled model ids
 * (a bundled id is also a valid relative URL, so without the list it reads as relative).
 */
export function checkModelRef(ref: unknown, bundled: readonly string[] = []): ModelRefCheck {
  if (typeof ref !== 'string' || !ref.trim()) return { ok: false, reason: 'the model must be a bundled model id or a URL' };
  if (ref.length > MAX_MODEL_URL_LENGTH) return { ok: false, reason: `the model URL is longer than ${MAX_MODEL_URL_LENGTH} characters` };
  // eslint-disable-next-line no-control-regex
  if (/[\u0000-\u001f\u007f]/.test(ref)) return { ok: false, reason: 'the model URL contains control characters' };
  if (bundled.includes(ref)) return { ok: true, kind: 'bundled' };
  const s = scheme(ref.trim());
  if (s === null) return { ok: true, kind: 'relative' };
  if (s === 'http' || s === 'https') return { ok: true, kind: 'http' };
  return { ok: false, reason: `only http(s) and relative URLs are allowed, not "${s}:" URLs` };
}

/** The reason `ref` is refused, or null when it is acceptable. */
export function modelRefProblem(ref: unknown): string | null {
  const c = checkModelRef(ref);
  return c.ok ? null : c.reason;
}
