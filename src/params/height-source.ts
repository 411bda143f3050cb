// The live height function's source as it travels: its checks (one GLSL function
// `float height(vec3 p) { … }` that cannot reach out of itself) and its link form (base64url of
// the UTF-8 text, `?height=`). Pure (no DOM, no GL). The source is only ever compiled as GLSL,
// never evaluated as JavaScript; the checks are what keeps it inside its function.

/** Largest source accepted from the link, a settings file, the embed API or the editor (bytes of UTF-8). */
export const HEIGHT_SOURCE_MAX_BYTES = 8 * 1024;

/** A problem at a line of the user's own source (1-based). */
export interface HeightError {
  line: number;
  message: string;
}

/** `setHeight`'s answer: ok, or the errors at the user's lines. */
export interface HeightResult {
  ok: boolean;
  errors: HeightError[];
}

const SIGNATURE = /^\s*(?:(?:highp|mediump|lowp)\s+)?float\s+height\s*\(\s*(?:const\s+)?(?:in\s+)?(?:(?:highp|mediump|lowp)\s+)?vec3\s+[A-Za-z_]\w*\s*\)\s*\{/;
/** Names that reach out of the function: the shader's outputs, uniforms, varyings, declarations, and the scope's own state. */
const OUTSIDE = /^(?:gl_\w*|u_\w*|v_\w*|fragColor|discard|uniform|layout|attribute|varying|heightScope\w*|enterHeightScope)$/;

const lineAt = (text: string, index: number): number => text.slice(0, index).split('\n').length;

/** The text with comments blanked (newlines kept), so positions and lines stay the source's. */
export function blankComments(text: string): string {
  return text.replace(/\/\*[\s\S]*?(?:\*\/|$)|\/\/[^\n]*/g, (c) => c.replace(/[^\n]/g, ' '));
}

/** The problems that stop `source` from being compiled as the height function; [] when it may be. */
export function checkHeightSource(source: unknown): HeightError[] {
  if (typeof source !== 'string') return [{ line: 1, message: 'the height function must be GLSL text: float height(vec3 p) { … }' }];
  const bytes = new TextEncoder().encode(source).length;
  if (bytes > HEIGHT_SOURCE_MAX_BYTES) return [{ line: 1, message: `the source is ${bytes} bytes; at most ${HEIGHT_SOURCE_MAX_BYTES} are accepted` }];
  const errors: HeightError[] = [];
  source.split('\n').forEach((text, i) => {
    if (/[^\t\r\x20-\x7e]/.test(text)) errors.push({ line: i + 1, message: 'only ASCII characters can be compiled (GLSL ES source)' });
    else if (text.includes('\\')) errors.push({ line: i + 1, message: 'a backslash (line continuation) is not allowed' });
  });
  const code = blankComments(source);
  for (const m of code.matchAll(/#/g)) {
    errors.push({ line: lineAt(code, m.index!), message: 'preprocessor directives (#…) are not allowed: the source is one function, float height(vec3 p) { … }' });
  }
  for (const m of code.matchAll(/\b[A-Za-z_]\w*\b/g)) {
    if (OUTSIDE.test(m[0])) errors.push({ line: lineAt(code, m.index!), message: `"${m[0]}" is outside the height function: it may use p, the noise functions and the Noise parameters` });
  }
  const body = code.replace(/#[^\n]*/g, (d) => ' '.repeat(d.length)); // directives are reported above
  const head = SIGNATURE.exec(body);
  if (!head) {
    const first = body.search(/\S/);
    errors.push({ line: first < 0 ? 1 : lineAt(body, first), message: 'the source must be one function: float height(vec3 p) { … }' });
    return errors;
  }
  let depth = 1;
  let end = head[0].length;
  for (; end < body.length && depth > 0; end++) {
    if (body[end] === '{') depth++;
    else if (body[end] === '}') depth--;
  }
  if (depth > 0) errors.push({ line: lineAt(body, body.length), message: 'the function is not closed: a "}" is missing' });
  else {
    const extra = body.slice(end).search(/\S/);
    if (extra >= 0) errors.push({ line: lineAt(body, end + extra), message: 'only the height function may be written here: move this into its body' });
  }
  return errors.sort((a, b) => a.line - b.line);
}

/** base64url (RFC 4648 §5, no padding) of the source's UTF-8: the `?height=` value. */
export function encodeHeightParam(source: string): string {
  let binary = '';
  for (const b of new TextEncoder().encode(source)) binary += String.fromCharCode(b);
  return btoa(binary).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

/** The source a `?height=` value carries; null when it is not base64url of UTF-8 text. */
export function decodeHeightParam(value: string): string | null {
  if (!/^[A-Za-z0-9_-]*$/.test(value) || value.length % 4 === 1) return null;
  try {
    const binary = atob(value.replace(/-/g, '+').replace(/_/g, '/'));
    return new TextDecoder('utf-8', { fatal: true }).decode(Uint8Array.from(binary, (c) => c.charCodeAt(0)));
  } catch {
    return null;
  }
}
