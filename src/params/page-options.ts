// The page options of the URL (`embed`, `controls`, `zoom`, `bg=transparent`, `t`, `allowOrigin`):
// how the page is laid out and who may talk to it. Read at boot, never written by the link (a URL
// rewrite keeps them as they were). Pure (no DOM).

export interface PageOptions {
  /** `embed=1`: no panel, a small overlay. */
  embed: boolean;
  /** `controls=0`: no UI at all (panel, toolbar, overlay). */
  controls: boolean;
  /** `zoom=0`: the wheel scrolls the host page. */
  zoom: boolean;
  /** `bg=transparent`. */
  transparent: boolean;
  /** `t=<seconds>`: the animation clock frozen at that moment (null: running from 0). */
  time: number | null;
  /** `allowOrigin=a,b`: origins the postMessage API accepts (empty = the embedding parent's). */
  allowOrigins: string[];
  /** `lab=1`: the noise lab panel opens at boot. */
  lab: boolean;
  warnings: string[];
}

export function readPageOptions(search: URLSearchParams): PageOptions {
  const warnings: string[] = [];
  const allowOrigins: string[] = [];
  for (const raw of search.getAll('allowOrigin').flatMap((v) => v.split(/[\s,]+/)).filter(Boolean)) {
    const origin = normaliseOrigin(raw);
    if (origin) allowOrigins.push(origin);
    else warnings.push(`Ignored allowOrigin "${raw}": it must be an origin like https://example.com.`);
  }
  return {
    embed: search.get('embed') === '1',
    controls: search.get('controls') !== '0',
    zoom: search.get('zoom') !== '0',
    transparent: search.get('bg') === 'transparent',
    time: readTime(search.get('t'), warnings),
    allowOrigins,
    lab: search.get('lab') === '1',
    warnings,
  };
}

function readTime(raw: string | null, warnings: string[]): number | null {
  if (raw === null) return null;
  const t = Number(raw);
  if (raw.trim() !== '' && Number.isFinite(t) && t >= 0) return t;
  warnings.push(`Ignored t="${raw}": it must be a time in seconds, 0 or more.`);
  return null;
}

/** "https://Example.com:443/" → "https://example.com"; null unless http(s) with a host. */
export function normaliseOrigin(text: string): string | null {
  try {
    const u = new URL(text);
    if ((u.protocol !== 'http:' && u.protocol !== 'https:') || !u.host) return null;
    return u.origin;
  } catch {
    return null;
  }
}
