// embed.html: an example host page. It knows nothing of Patina's code: it talks to the iframe only
// through postMessage, the way any other site would (copy PatinaClient into your page).

interface ReplyMessage {
  api: 'patina';
  version: number;
  id: string | number | null;
  ok: boolean;
  result?: unknown;
  error?: string;
}
interface EventMessage {
  api: 'patina';
  version: number;
  event: 'ready' | 'change' | 'load' | 'error';
  data: Record<string, unknown>;
}

/** A minimal client: requests with ids, replies matched by id, events by name. */
export class PatinaClient {
  private next = 1;
  private pending = new Map<string | number, { resolve: (v: unknown) => void; reject: (e: Error) => void; timer: number }>();
  private listeners: ((e: EventMessage) => void)[] = [];
  private replyListeners: ((r: ReplyMessage) => void)[] = [];

  constructor(
    private frame: HTMLIFrameElement,
    /** The embed's origin: messages go only there, and only its messages are read. */
    readonly origin: string,
  ) {
    window.addEventListener('message', (e) => {
      if (e.source !== frame.contentWindow || e.origin !== origin) return;
      const m = e.data as Partial<ReplyMessage & EventMessage>;
      if (!m || typeof m !== 'object' || m.api !== 'patina') return;
      if (typeof m.event === 'string') {
        for (const l of this.listeners) l(m as EventMessage);
        return;
      }
      for (const l of this.replyListeners) l(m as ReplyMessage);
      const p = m.id !== undefined && m.id !== null ? this.pending.get(m.id) : undefined;
      if (!p) return;
      this.pending.delete(m.id!);
      clearTimeout(p.timer);
      if (m.ok) p.resolve(m.result);
      else p.reject(new Error(m.error ?? 'request failed'));
    });
  }

  onEvent(listener: (e: EventMessage) => void): void {
    this.listeners.push(listener);
  }

  onReply(listener: (r: ReplyMessage) => void): void {
    this.replyListeners.push(listener);
  }

  /** Sends any object as-is (for showing what an invalid request gets back). */
  sendRaw(message: unknown): void {
    this.frame.contentWindow?.postMessage(message, this.origin);
  }

  request<T = unknown>(type: string, payload: Record<string, unknown> = {}, timeoutMs = 30_000): Promise<T> {
    const id = `h${this.next++}`;
    return new Promise<T>((resolve, reject) => {
      const timer = window.setTimeout(() => {
        this.pending.delete(id);
        reject(new Error(`no reply to ${type} within ${timeoutMs / 1000} s`));
      }, timeoutMs);
      this.pending.set(id, { resolve: resolve as (v: unknown) => void, reject, timer });
      this.frame.contentWindow?.postMessage({ api: 'patina', version: 1, id, type, ...payload }, this.origin);
    });
  }
}

// --- the example page ----------------------------------------------------------------------------

const $ = <T extends HTMLElement>(id: string): T => document.getElementById(id) as T;

function appUrl(): URL {
  const here = new URL(location.href);
  let base = new URL('./', location.href);
  const requested = here.searchParams.get('app');
  if (requested) {
    try {
      const u = new URL(requested, location.href);
      if (u.protocol === 'http:' || u.protocol === 'https:') base = u;
    } catch {
      /* keep the default */
    }
  }
  const src = new URL(base.href);
  src.searchParams.set('embed', '1');
  for (const [k, v] of here.searchParams) if (k !== 'app') src.searchParams.set(k, v);
  return src;
}

const frame = $<HTMLIFrameElement>('patina');
const src = appUrl();
const client = new PatinaClient(frame, src.origin);
const log = $<HTMLOListElement>('log');
const status = $<HTMLParagraphElement>('status');
const received: unknown[] = [];

function addLog(text: string, error = false): void {
  const li = document.createElement('li');
  li.textContent = text;
  if (error) li.className = 'error';
  log.append(li);
  while (log.children.length > 200) log.firstElementChild?.remove();
  log.parentElement!.scrollTop = log.parentElement!.scrollHeight;
}

const short = (v: unknown): string => {
  const s = JSON.stringify(v, (k, x) => (k === 'dataUrl' && typeof x === 'string' ? `${x.slice(0, 30)}…` : x));
  return s.length > 240 ? `${s.slice(0, 240)}…` : s;
};

client.onEvent((e) => {
  received.push(e);
  addLog(`event ${e.event} ${short(e.data)}`, e.event === 'error');
  if (e.event === 'ready') onReady(e.data);
});
client.onReply((r) => {
  received.push(r);
  addLog(`reply ${r.id}: ${r.ok ? `ok ${short(r.result)}` : `error: ${r.error}`}`, !r.ok);
});

function onReady(data: Record<string, unknown>): void {
  status.textContent = `Patina is ready (API version ${String(data.version)}).`;
  const presets = (data.presets as { id: string; label: string; group: string }[] | undefined) ?? [];
  const models = (data.models as { id: string; label: string }[] | undefined) ?? [];
  const presetSel = $<HTMLSelectElement>('preset');
  const modelSel = $<HTMLSelectElement>('model');
  if (presets.length && !presetSel.options.length) {
    const groups = new Map<string, HTMLOptGroupElement>();
    for (const p of presets) {
      let g = groups.get(p.group);
      if (!g) {
        g = document.createElement('optgroup');
        g.label = p.group;
        groups.set(p.group, g);
        presetSel.append(g);
      }
      g.append(new Option(p.label, p.id));
    }
  }
  if (models.length && !modelSel.options.length) for (const m of models) modelSel.add(new Option(m.label, m.id));
  for (const id of ['preset', 'btn-preset', 'model', 'btn-load']) ($(id) as HTMLButtonElement).disabled = false;
}

const run = (fn: () => Promise<unknown>) => () => {
  fn().catch((e: Error) => {
    status.textContent = `Refused: ${e.message}`;
  });
};

$('btn-polished').addEventListener('click', run(() => client.request('set', { params: { roughness: 0.1 } })));
$('btn-rough').addEventListener('click', run(() => client.request('set', { params: { roughness: 0.8 } })));
$('btn-gold').addEventListener('click', run(() => client.request('set', { params: { materialOverride: true, albedo: '#ffc35a', metallic: 1 } })));
$('btn-turn').addEventListener(
  'click',
  run(async () => {
    const cam = await client.request<{ yaw: number }>('camera');
    return client.request('camera', { camera: { yaw: cam.yaw + 30 } });
  }),
);
$('btn-preset').addEventListener('click', run(() => client.request('preset', { name: $<HTMLSelectElement>('preset').value })));
$('btn-load').addEventListener('click', run(() => client.request('load', { url: $<HTMLSelectElement>('model').value })));
$('btn-shot').addEventListener(
  'click',
  run(async () => {
    const shot = await client.request<{ dataUrl: string; width: number; height: number }>('screenshot', { scale: 1 });
    const img = $<HTMLImageElement>('shot');
    img.src = shot.dataUrl;
    img.width = shot.width;
    img.dataset.width = String(shot.width);
    img.dataset.height = String(shot.height);
    img.hidden = false;
  }),
);
$('btn-get').addEventListener(
  'click',
  run(async () => {
    const state = await client.request('get');
    const pre = $<HTMLPreElement>('state');
    pre.textContent = JSON.stringify(state, null, 2);
    pre.hidden = false;
  }),
);
// Out of range on purpose: Patina answers { ok: false, error } and changes nothing.
$('btn-bad').addEventListener('click', run(() => client.request('set', { params: { roughness: 5 } })));

frame.src = src.href;

declare global {
  interface Window {
    patinaHost: { client: PatinaClient; received: unknown[] };
  }
}
window.patinaHost = { client, received };
