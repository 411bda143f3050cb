// Path and URI helpers shared by the file-drop and URL resource resolvers.
// Kept free of DOM/Node APIs so they are trivially unit-testable.

/** "a\\b/./c/../d.bin" → "a/b/d.bin"; leading "./" and "/" removed. ".." above the root is dropped. */
export function normalisePath(path: string): string {
  const out: string[] = [];
  for (const part of path.replace(/\\/g, '/').split('/')) {
    if (part === '' || part === '.') continue;
    if (part === '..') out.pop();
    else out.push(part);
  }
  return out.join('/');
}

export function dirname(path: string): string {
  const i = path.lastIndexOf('/');
  return i < 0 ? '' : path.slice(0, i);
}

export function basename(path: string): string {
  const clean = path.replace(/[?#].*$/, '');
  return clean.slice(clean.lastIndexOf('/') + 1);
}

export function extension(path: string): string {
  const name = basename(path);
  const i = name.lastIndexOf('.');
  return i < 0 ? '' : name.slice(i + 1).toLowerCase();
}

/** decodeURIComponent that never throws: glTF URIs should be percent-encoded but often are not. */
export function safeDecode(uri: string): string {
  try {
    return decodeURIComponent(uri);
  } catch {
    return uri;
  }
}

/** Scheme of an absolute URI ("http", "data", "javascript"), or null for a relative reference. */
export function uriScheme(uri: string): string | null {
  const m = /^([a-z][a-z0-9+.-]*):/i.exec(uri);
  // A single letter followed by ":" is a Windows drive ("C:\..."), not a scheme.
  if (!m || m[1].length === 1) return null;
  return m[1].toLowerCase();
}

/**
 * Why `uri` is not a URI reference at all, or null when it is one. A ":" in the first path
 * segment must end a scheme (RFC 3986 §4.2), so ":" or "1x:y" name nothing that can be fetched
 * or dropped. Windows drive paths ("C:\…") are left to the resolver, which explains them.
 */
export function malformedUri(uri: string): string | null {
  if (uriScheme(uri) !== null || /^[a-z]:[\\/]/i.test(uri)) return null;
  const first = uri.split(/[/?#]/)[0];
  return first.includes(':') ? 'it has a ":" that does not follow a valid URI scheme' : null;
}

export function isDataUri(uri: string): boolean {
  return /^data:/i.test(uri);
}

/**
 * Decodes a data: URI. Returns null when it is malformed (no comma, bad base64),
 * so the caller can name the buffer/image in its own error.
 */
export function decodeDataUri(uri: string): { mimeType: string; bytes: Uint8Array } | null {
  const comma = uri.indexOf(',');
  if (comma < 0) return null;
  const header = uri.slice(5, comma);
  const payload = uri.slice(comma + 1);
  const parts = header.split(';');
  const mimeType = parts[0].trim().toLowerCase();
  const base64 = parts.slice(1).some((p) => p.trim().toLowerCase() === 'base64');
  if (base64) {
    const clean = payload.replace(/\s+/g, '');
    if (!/^[A-Za-z0-9+/\-_]*={0,2}$/.test(clean) || clean.length % 4 === 1) return null;
    return { mimeType, bytes: base64ToBytes(clean) };
  }
  const text = safeDecode(payload);
  const bytes = new Uint8Array(text.length);
  for (let i = 0; i < text.length; i++) {
    const c = text.charCodeAt(i);
    if (c > 255) return null; // percent-encoded data URIs carry bytes, not Unicode
    bytes[i] = c;
  }
  return { mimeType, bytes };
}

const B64 = new Int16Array(128).fill(-1);
'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/'.split('').forEach((ch, i) => {
  B64[ch.charCodeAt(0)] = i;
});
B64['-'.charCodeAt(0)] = 62; // base64url alphabet, seen in the wild
B64['_'.charCodeAt(0)] = 63;

type FromBase64 = (s: string, options: { alphabet: 'base64' | 'base64url' }) => Uint8Array;
const fromBase64 = (Uint8Array as unknown as { fromBase64?: FromBase64 }).fromBase64;

/** The engine's own decoder where it has one (Chromium 140+, Firefox 133+, Safari 18.2+); else ours. */
function base64ToBytes(s: string): Uint8Array {
  // It takes one alphabet at a time; a string mixing both (seen in the wild) takes the slow path.
  const url = /[-_]/.test(s);
  if (fromBase64 && !(url && /[+/]/.test(s))) {
    try {
      return fromBase64(s, { alphabet: url ? 'base64url' : 'base64' });
    } catch {
      // Non-zero padding bits and the like: the lenient decoder below accepts them.
    }
  }
  return decodeBase64(s);
}

// Hand-rolled so it works the same in browsers and Node without atob's Latin-1 string detour
// (embedded buffers can be hundreds of MB).
function decodeBase64(s: string): Uint8Array {
  const end = s.replace(/=+$/, '').length;
  const out = new Uint8Array(Math.floor((end * 3) / 4));
  let o = 0;
  let acc = 0;
  let bits = 0;
  for (let i = 0; i < end; i++) {
    acc = (acc << 6) | B64[s.charCodeAt(i)];
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out[o++] = (acc >> bits) & 0xff;
    }
  }
  return out;
}

/**
 * Resolves `ref` against `base` like a browser would. Works for absolute bases (via URL) and
 * for relative bases such as "models/box.gltf" when no page URL is known (Node tests).
 */
export function resolveUrl(base: string, ref: string): string {
  if (uriScheme(ref)) return ref;
  if (uriScheme(base)) return new URL(ref, base).href;
  if (ref.startsWith('/')) return ref;
  const [refPath, ...rest] = ref.split(/(?=[?#])/);
  const joined = normalisePath(`${dirname(base.replace(/[?#].*$/, ''))}/${refPath}`);
  return (base.startsWith('/') ? '/' : '') + joined + rest.join('');
}
