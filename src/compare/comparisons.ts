// The page's comparisons: at most one split view (`?compare=`, patina.compare) or one sweep sheet
// (`?sweep=`, patina.sweep) at a time. A lazy chunk (main.ts loads it on the first call or for a
// link that asks for one), as are the views themselves. The address bar carries the open one's
// spec, so a copied link reopens it.

import type { App } from '../app';
import type { ParamStore } from '../params/store';
import type { Params } from '../params/schema';
import type { Session } from '../session';
import { parseCompareSpec, parseSweepSpec } from '../params/compare-spec';
import type { SplitView, SplitViewState } from './split-view';
import type { SweepResult, SweepSheet } from './sweep-sheet';

export type CompareResult = SplitViewState;
export type { SweepResult, SweepTile } from './sweep-sheet';

export interface ComparisonsOptions {
  stage: HTMLElement;
  /** Shows a problem with a spec in the page (null clears it). */
  report: (message: string | null) => void;
}

type Kind = 'compare' | 'sweep';

export class Comparisons {
  private split: SplitView | null = null;
  private sheet: SweepSheet | null = null;
  /** Calls run one after another (a second call waits for the first's chunk and draw). */
  private queue: Promise<unknown> = Promise.resolve();

  constructor(
    private app: App,
    private store: ParamStore,
    private session: Session,
    private options: ComparisonsOptions,
  ) {}

  /** Opens the split view for `spec` (a preset id or `param:value`), or closes it (null); resolves once both sides are drawn. */
  compare(spec: string | null): Promise<CompareResult | null> {
    return this.serial(async () => {
      if (spec === null) {
        this.closeSplit();
        await this.app.nextFrame();
        return null;
      }
      const parsed = parseCompareSpec(String(spec));
      if (!parsed.ok) throw this.fail('compare', parsed.error);
      this.options.report(null);
      this.closeSheet();
      if (this.split) this.split.setSpec(parsed.spec);
      else {
        const { SplitView } = await import('./split-view');
        this.split = new SplitView(this.app, this.store, this.options.stage, parsed.spec, { onClose: () => void this.compare(null) });
      }
      this.setUrlKey('compare', parsed.spec.text);
      await this.app.nextFrame();
      return this.split.state;
    });
  }

  /** Shows a sweep sheet for `spec` (`id:v1,v2;id2:w1,w2`), or closes it (null); resolves once every tile is drawn. */
  sweep(spec: string | null): Promise<SweepResult | null> {
    return this.serial(async () => {
      if (spec === null) {
        this.closeSheet();
        return null;
      }
      const parsed = parseSweepSpec(String(spec));
      if (!parsed.ok) throw this.fail('sweep', parsed.error);
      this.options.report(null);
      this.closeSplit();
      if (this.sheet) this.sheet.setSpec(parsed.spec);
      else {
        const { SweepSheet } = await import('./sweep-sheet');
        this.sheet = new SweepSheet(this.app, this.store, this.options.stage, parsed.spec, {
          linkFor: (values) => this.linkWith(values),
          fileStem: () => `patina-sweep-${this.session.modelSlug()}`,
          onClose: () => void this.sweep(null),
          onSceneChange: (listener) => this.session.on((e) => {
            if (e.type === 'model' || e.type === 'camera') listener();
          }),
        });
      }
      this.setUrlKey('sweep', parsed.spec.text);
      return this.sheet.whenDone();
    });
  }

  /** Which comparison is open, if any (the toolbar's chooser offers to end it). */
  get showing(): Kind | null {
    return this.split ? 'compare' : this.sheet ? 'sweep' : null;
  }

  /** The sheet's PNG (what its Save button downloads); null without a sheet. */
  async sweepPng(): Promise<Blob | null> {
    return this.sheet ? this.sheet.png() : null;
  }

  /** Milliseconds the open sheet's last complete run took, or null. */
  get sweepMs(): number | null {
    return this.sheet?.lastRunMs ?? null;
  }

  /** Opens what the link asks for (`?compare=` or `?sweep=`); a bad spec is reported, not thrown. */
  async openFromUrl(search: URLSearchParams): Promise<void> {
    const compare = search.get('compare');
    const sweep = search.get('sweep');
    try {
      if (sweep !== null) await this.sweep(sweep);
      else if (compare !== null) await this.compare(compare);
    } catch {
      // already shown in the page by fail()
    }
  }

  private serial<T>(run: () => Promise<T>): Promise<T> {
    const p = this.queue.then(run, run);
    this.queue = p.catch(() => undefined);
    return p;
  }

  private fail(kind: Kind, message: string): Error {
    const text = `Cannot ${kind === 'compare' ? 'compare' : 'sweep'}: ${message}.`;
    this.options.report(text);
    return new Error(text);
  }

  private closeSplit(): void {
    this.split?.dispose();
    this.split = null;
    this.setUrlKey('compare', null);
  }

  private closeSheet(): void {
    this.sheet?.dispose();
    this.sheet = null;
    this.setUrlKey('sweep', null);
  }

  /** The app's link with `values` on top of the current parameters (a sweep tile on its own). */
  private linkWith(values: Readonly<Record<string, unknown>>): string {
    const here = new URL(location.href);
    here.searchParams.delete('sweep');
    here.searchParams.delete('compare');
    const params = { ...this.store.peek(), ...values } as Params;
    return this.session.link(here, { params });
  }

  private setUrlKey(key: Kind, value: string | null): void {
    const url = new URL(location.href);
    if (value === null ? !url.searchParams.has(key) : url.searchParams.get(key) === value) return;
    if (value === null) url.searchParams.delete(key);
    else url.searchParams.set(key, value);
    const query = url.searchParams.toString().replace(/%2C/gi, ',').replace(/%3A/gi, ':').replace(/%3B/gi, ';');
    history.replaceState(history.state, '', `${url.pathname}${query ? `?${query}` : ''}${url.hash}`);
  }
}
