// The postMessage bridge of an embedded Patina (see protocol.ts for the messages). Only the
// embedding parent window is listened to, only from an allowed origin; replies go to that
// origin, events to the parent's origin. Every request is validated before anything happens.

import type { Session } from '../session';
import { PRESETS } from '../params/presets';
import { OriginPolicy, API_VERSION, eventMessage, parseRequest, reply, type EventName, type Request } from './protocol';

export interface BridgeStats {
  accepted: number;
  /** Messages ignored: not from the parent window, or from an origin that is not allowed. */
  refused: number;
  /** Messages from an allowed sender that failed validation (answered with an error). */
  invalid: number;
}

function blobToDataUrl(blob: Blob): Promise<string> {
  return new Promise((resolve, reject) => {
    const r = new FileReader();
    r.onload = () => resolve(String(r.result));
    r.onerror = () => reject(r.error ?? new Error('could not read the screenshot'));
    r.readAsDataURL(blob);
  });
}

/** The embedding page's origin as far as the browser tells us (null if it does not). */
export function discoverParentOrigin(): string | null {
  const ancestors = (location as Location & { ancestorOrigins?: DOMStringList }).ancestorOrigins;
  if (ancestors && ancestors.length) return ancestors[0];
  try {
    return document.referrer ? new URL(document.referrer).origin : null;
  } catch {
    return null;
  }
}

export class EmbedBridge {
  readonly stats: BridgeStats = { accepted: 0, refused: 0, invalid: 0 };
  readonly policy: OriginPolicy;
  private ready = false;
  private off: (() => void)[] = [];

  constructor(
    private session: Session,
    allowOrigins: readonly string[],
    parentOrigin: string | null = discoverParentOrigin(),
  ) {
    this.policy = new OriginPolicy(parentOrigin, allowOrigins);
    const onMessage = (e: MessageEvent): void => void this.onMessage(e);
    window.addEventListener('message', onMessage);
    this.off.push(() => window.removeEventListener('message', onMessage));
    this.off.push(
      session.on((e) => {
        if (!this.ready) return;
        if (e.type === 'params') {
          const params = session.store.peek();
          this.emit('change', { params: Object.fromEntries([...e.changed].map((id) => [id, params[id]])), preset: session.presetId });
        } else if (e.type === 'preset') this.emit('change', { params: {}, preset: e.id });
        else if (e.type === 'model') this.emit('load', { model: e.ref, name: e.name });
        else if (e.type === 'model-error') this.emit('error', { message: e.message });
      }),
    );
  }

  /** Announces readiness once the first model is on screen. */
  announce(ready: Promise<void>): void {
    void ready.then(() => {
      this.ready = true;
      this.emit('ready', {
        version: API_VERSION,
        ...this.state(),
        presets: PRESETS.map((p) => ({ id: p.id, label: p.label, group: p.group, doc: p.doc, model: p.model ?? null })),
        models: this.session.models.map((m) => ({ id: m.id, label: m.label })),
      });
    });
  }

  private state() {
    const s = this.session;
    return { params: s.store.get(), model: s.modelRef, name: s.app.modelName, preset: s.presetId, camera: s.camera() };
  }

  private emit(event: EventName, data: unknown): void {
    if (window.parent === window) return;
    for (const origin of this.policy.eventTargets()) window.parent.postMessage(eventMessage(event, data), origin);
  }

  private async onMessage(e: MessageEvent): Promise<void> {
    if (window.parent === window || e.source !== window.parent || !this.policy.accepts(e.origin)) {
      this.stats.refused++;
      return;
    }
    const wasKnown = this.policy.parentOrigin !== null;
    this.policy.learn(e.origin);
    const origin = e.origin;
    const parsed = parseRequest(e.data);
    if (!parsed.ok) {
      this.stats.invalid++;
      window.parent.postMessage(reply(parsed.id, { ok: false, error: parsed.error }), origin);
      return;
    }
    this.stats.accepted++;
    const { id } = parsed.request;
    try {
      const result = await this.handle(parsed.request, origin);
      window.parent.postMessage(reply(id, { ok: true, result }), origin);
    } catch (err) {
      window.parent.postMessage(reply(id, { ok: false, error: err instanceof Error ? err.message : String(err) }), origin);
    }
    // A parent whose origin the browser did not reveal learns of readiness on its first message.
    if (!wasKnown && this.ready) this.emit('ready', { version: API_VERSION, ...this.state() });
  }

  private async handle(req: Request, origin: string): Promise<unknown> {
    const s = this.session;
    switch (req.type) {
      case 'get':
        return this.state();
      case 'set':
        s.store.set(req.params);
        return { params: s.store.get() };
      case 'preset':
        await s.applyPreset(req.name);
        return this.state();
      case 'load':
        await s.load(req.url);
        return { model: s.modelRef, name: s.app.modelName };
      case 'camera':
        if (req.camera !== null) s.setCamera(req.camera);
        return s.camera();
      case 'screenshot': {
        const size = { width: Math.round(s.app.canvas.width * req.scale), height: Math.round(s.app.canvas.height * req.scale) };
        const blob = await s.app.screenshot(req.scale);
        return { dataUrl: await blobToDataUrl(blob), ...size };
      }
      case 'export': {
        // A baked GLB runs to tens of MB: only for a host that named itself in allowOrigin=.
        if (!this.policy.allowsLargeResults(origin)) throw new Error(`export is off for ${origin}: the embed's URL must list this origin in allowOrigin=`);
        const result = await s.app.exportGlb({ size: req.size });
        return { glb: result.blob, bytes: result.blob.size, size: result.size, materials: result.materials, warnings: result.warnings };
      }
      case 'height':
        return s.setHeight(req.source);
    }
  }

  dispose(): void {
    for (const f of this.off) f();
  }
}
