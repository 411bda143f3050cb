// The toolbar's Compare chooser (a lazy chunk, loaded on the first press of the button): a small
// non-modal panel that opens the comparisons patina.compare / patina.sweep and the ?compare= /
// ?sweep= links open, without typing a spec. Side B can be a preset or the current look with one
// parameter changed (suggestions that flip a switch the thesis compares: shading, bump method,
// band-limiting, noise quality, the threshold); a sweep takes a spec, with examples to start from.
// Escape or × closes it and gives the focus back to the button. Choosing closes it (the view shows).

import { PARAM_BY_ID, type ParamId, type Params } from '../params/schema';
import { PRESETS } from '../params/presets';
import { encodeValue } from '../params/url';
import { parseCompareSpec, parseSweepSpec } from '../params/compare-spec';
import type { ParamStore } from '../params/store';
import type { Session } from '../session';
import { appendGroupedOptions } from '../ui/grouped-select';
import type { Comparisons } from './comparisons';
import './compare.css';
import { el } from '../ui/dom';

export interface CompareChooserHost {
  /** the toolbar button that opens it (aria-expanded follows) */
  button: HTMLButtonElement;
  store: ParamStore;
  session: Session;
  comparisons: () => Promise<Comparisons>;
  container: HTMLElement;
}

/** Parameters whose other value makes a telling split view (the thesis' comparisons). */
const ONE_CHANGE: readonly ParamId[] = ['shading', 'bumpMethod', 'bandLimit', 'noiseQuality', 'bumpThresholdOn'] as ParamId[];

/** Sweep specs to start from (README *Teaching* › *Comparisons*). */
export const SWEEP_EXAMPLES: readonly string[] = [
  'octaves:1,2,4,8',
  'bumpThreshold:0.3,0.2,0.1,0.05',
  'frequency:2,4,8,16',
  'metallic:0,0.5,1;roughness:0.1,0.5,0.9',
];

/** `id:value` for the parameter's other value: the switch flipped, the enum's next option. */
export function flippedSpec(id: ParamId, params: Readonly<Params>): string | null {
  const def = PARAM_BY_ID.get(id);
  if (!def) return null;
  const current = params[id];
  if (def.type === 'boolean') return `${id}:${encodeValue(def, !current)}`;
  if (def.type === 'enum') {
    const other = def.options.find((o) => o.value !== current);
    return other ? `${id}:${encodeValue(def, other.value)}` : null;
  }
  return null;
}

class CompareChooser {
  readonly root: HTMLElement;
  private status: HTMLElement;
  private suggestions: HTMLElement;
  private endButton: HTMLButtonElement;
  private unsubscribe: () => void;

  constructor(private host: CompareChooserHost, private onClosed: () => void) {
    const title = el('h2', { id: 'compare-chooser-title', textContent: 'Compare' });
    const close = el('button', { type: 'button', className: 'lab-close', textContent: '×', title: 'Close (Escape)' });
    close.setAttribute('aria-label', 'Close the comparisons chooser');
    close.addEventListener('click', () => this.close());

    const presetSelect = el('select', { id: 'compare-preset' });
    appendGroupedOptions(presetSelect, PRESETS, (p) => el('option', { value: p.id, textContent: p.label, title: p.doc }));
    const other = PRESETS.find((p) => p.id !== host.session.presetId);
    if (other) presetSelect.value = other.id;
    const presetButton = el('button', { type: 'button', textContent: 'Compare with preset' });
    presetButton.addEventListener('click', () => void this.run('compare', presetSelect.value));

    this.suggestions = el('div', { className: 'compare-chooser-chips' });

    const sweepInput = el('input', { id: 'compare-sweep-spec', type: 'text', placeholder: 'id:v1,v2,…;id2:w1,w2,…', spellcheck: false, autocomplete: 'off' });
    sweepInput.value = SWEEP_EXAMPLES[0];
    const sweepButton = el('button', { type: 'button', textContent: 'Sweep' });
    sweepButton.addEventListener('click', () => void this.run('sweep', sweepInput.value));
    sweepInput.addEventListener('keydown', (e) => {
      if (e.key === 'Enter') void this.run('sweep', sweepInput.value);
    });
    const examples = el('div', { className: 'compare-chooser-chips' });
    for (const spec of SWEEP_EXAMPLES) {
      const b = el('button', { type: 'button', textContent: spec, title: `Put ${spec} in the field` });
      b.addEventListener('click', () => {
        sweepInput.value = spec;
        sweepInput.focus();
      });
      examples.append(b);
    }

    this.endButton = el('button', { type: 'button', textContent: 'End the comparison' });
    this.endButton.addEventListener('click', () => void this.end());
    this.status = el('p', { className: 'lab-note compare-chooser-status' });
    this.status.setAttribute('role', 'status');

    this.root = el(
      'section',
      { id: 'compare-chooser', className: 'compare-chooser' },
      el('div', { className: 'lab-head' }, title, close),
      el('p', { className: 'lab-note', textContent: 'A split view puts this look (A, left) beside another (B, right) under one camera; a sweep sheet lays out live renders of one or two parameters.' }),
      el('h3', { textContent: 'Split view against a preset' }),
      el('div', { className: 'lab-field' }, el('label', { htmlFor: 'compare-preset', textContent: 'Preset' }), presetSelect, presetButton),
      el('h3', { textContent: 'Split view with one parameter changed' }),
      this.suggestions,
      el('h3', { textContent: 'Sweep sheet' }),
      el('div', { className: 'lab-field' }, el('label', { htmlFor: 'compare-sweep-spec', textContent: 'Values' }), sweepInput, sweepButton),
      el('p', { className: 'lab-note', textContent: 'Examples:' }),
      examples,
      this.endButton,
      this.status,
    );
    this.root.setAttribute('role', 'dialog');
    this.root.setAttribute('aria-labelledby', title.id);
    this.root.addEventListener('keydown', (e) => {
      if (e.key === 'Escape') {
        e.stopPropagation();
        this.close();
      }
    });
    host.container.append(this.root);
    host.button.setAttribute('aria-expanded', 'true');
    host.button.setAttribute('aria-controls', this.root.id);
    this.unsubscribe = host.store.subscribe(() => this.showSuggestions());
    this.showSuggestions();
    void this.showEnd();
  }

  focus(): void {
    this.root.querySelector<HTMLElement>('select, button:not(.lab-close)')?.focus();
  }

  /** The one-change buttons for the current look (a flipped switch reads against what is on now). */
  private showSuggestions(): void {
    const params = this.host.store.peek();
    const buttons = ONE_CHANGE.flatMap((id) => {
      const spec = flippedSpec(id, params);
      const def = PARAM_BY_ID.get(id);
      if (!spec || !def) return [];
      const b = el('button', { type: 'button', textContent: spec.replace(':', ': '), title: `B: ${def.label} changed to ${spec.slice(spec.indexOf(':') + 1)}` });
      b.addEventListener('click', () => void this.run('compare', spec));
      return [b];
    });
    const focused = this.suggestions.contains(document.activeElement) ? [...this.suggestions.children].indexOf(document.activeElement!) : -1;
    this.suggestions.replaceChildren(...buttons);
    if (focused >= 0) (buttons[focused] ?? buttons[0])?.focus();
  }

  private async showEnd(): Promise<void> {
    this.endButton.hidden = (await this.host.comparisons()).showing === null;
  }

  /** Opens a comparison; on success the chooser closes so the view shows, a refused spec stays here with its reason. */
  private async run(kind: 'compare' | 'sweep', spec: string): Promise<void> {
    const parsed = kind === 'compare' ? parseCompareSpec(spec) : parseSweepSpec(spec);
    if (!parsed.ok) {
      this.status.textContent = `Cannot ${kind}: ${parsed.error}.`;
      return;
    }
    this.status.textContent = '';
    const c = await this.host.comparisons();
    this.close(false);
    // A failure past the parse (a lost context) is reported in the page by Comparisons.
    await (kind === 'compare' ? c.compare(spec) : c.sweep(spec)).catch(() => undefined);
  }

  private async end(): Promise<void> {
    const c = await this.host.comparisons();
    await (c.showing === 'sweep' ? c.sweep(null) : c.compare(null));
    this.close();
  }

  /** Removes the panel; `refocus`: the button gets the focus back (not when a comparison takes the view). */
  close(refocus = true): void {
    if (!this.root.isConnected) return;
    this.unsubscribe();
    this.root.remove();
    this.host.button.setAttribute('aria-expanded', 'false');
    this.host.button.removeAttribute('aria-controls');
    this.onClosed();
    if (refocus) this.host.button.focus();
  }
}

let open: CompareChooser | null = null;

/** The button's action: opens the chooser (focus inside it), or closes it when open. */
export function toggleCompareChooser(host: CompareChooserHost): void {
  if (open) {
    open.close();
    return;
  }
  open = new CompareChooser(host, () => (open = null));
  open.focus();
}
