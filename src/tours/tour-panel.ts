// The tour panel (lazy chunk): the list of tours, or one step — its preset applied (with the
// step's parameters and camera), the control to look at highlighted in the panel, the thesis
// quoted in Portuguese with an English translation, and the task with a ✓ that follows the
// parameter store. Every step is a link (?tour=<chapter>&step=<n>); following one inside the
// page applies the step without a reload and puts its link in the address bar.

import type { TourHost } from './tour-launcher';
import { TOURS, tourByChapter, type TourStep } from './tours';
import { tourQuery, type TourLink } from './tour-link';
import { PARAMS } from '../params/schema';
import { el } from '../ui/dom';

const LABELS = new Map<string, string>(PARAMS.map((p) => [p.id, `${p.label} (${p.group})`]));

/** The thesis' *emphasis* as <em> (the full text marks it with asterisks). */
function withEmphasis(text: string): (Node | string)[] {
  return text.split(/\*([^*]+)\*/).map((part, i) => (i % 2 ? el('em', {}, part) : part));
}

/** Opens the lil-gui folders around a parameter's control, marks it and scrolls it into view; returns the control. */
export function highlightControl(paramId: string): HTMLElement | null {
  for (const old of document.querySelectorAll('.tour-focus')) old.classList.remove('tour-focus');
  const control = document.querySelector<HTMLElement>(`#panel [data-param="${paramId}"]`);
  if (!control) return null;
  for (let f = control.parentElement?.closest<HTMLElement>('.lil-gui'); f; f = f.parentElement?.closest<HTMLElement>('.lil-gui')) {
    if (!f.classList.contains('lil-closed')) continue;
    f.querySelector<HTMLElement>(':scope > .lil-title')?.click();
    // The folder opens with a height transition: scroll again once it has its height.
    f.querySelector(':scope > .lil-children')?.addEventListener('transitionend', () => control.scrollIntoView({ block: 'nearest' }), { once: true });
  }
  control.classList.add('tour-focus');
  control.scrollIntoView({ block: 'nearest' });
  return control;
}

export class TourPanel {
  readonly root: HTMLElement;
  private body: HTMLElement;
  private check: { mark: HTMLElement; status: HTMLElement; step: TourStep } | null = null;
  private unsubscribe: () => void;
  private placeWatch: ResizeObserver | null = null;

  constructor(
    private host: TourHost,
    private onClose: () => void,
  ) {
    const close = el('button', { type: 'button', class: 'lab-close', 'aria-label': 'Close the tour', title: 'Close the tour' }, '×');
    close.addEventListener('click', () => this.close());
    this.body = el('div');
    this.root = el(
      'section',
      { id: 'tour-panel', class: 'tour-panel', role: 'region', 'aria-labelledby': 'tour-title' },
      el('div', { class: 'lab-head' }, el('h2', { id: 'tour-title' }, 'Tours'), close),
      this.body,
    );
    host.container.append(this.root);
    const toolbar = document.getElementById('toolbar');
    if (toolbar) {
      const place = (): void => void (this.root.style.top = `${Math.round(toolbar.getBoundingClientRect().bottom + 8)}px`);
      this.placeWatch = new ResizeObserver(place);
      this.placeWatch.observe(toolbar);
      place();
    }
    this.unsubscribe = host.session.on((e) => {
      if (e.type === 'params') this.updateCheck();
    });
  }

  focus(): void {
    (this.root.querySelector<HTMLElement>('.tour-step-title, .tour-chapters a') ?? this.root.querySelector<HTMLElement>('.lab-close'))?.focus();
  }

  close(): void {
    this.unsubscribe();
    this.placeWatch?.disconnect();
    for (const old of document.querySelectorAll('.tour-focus')) old.classList.remove('tour-focus');
    this.root.remove();
    this.onClose();
  }

  /** Shows a step (applying it) or, with null, the list of tours. */
  async show(link: TourLink | null): Promise<void> {
    const tour = link ? tourByChapter(link.chapter) : undefined;
    if (link && !tour) {
      this.host.warn(`There is no tour of chapter ${link.chapter}: the tours are of chapters ${TOURS.map((t) => t.chapter).join(', ')}.`);
      link = null;
    }
    if (link && tour && link.step > tour.steps.length) {
      this.host.warn(`Tour ${link.chapter} has ${tour.steps.length} steps; showing the last.`);
      link = { chapter: link.chapter, step: tour.steps.length };
    }
    this.writeAddress(link);
    if (!link || !tour) {
      this.check = null;
      this.body.replaceChildren(el('p', { class: 'lab-note' }, 'A short guided path through each chapter of the thesis. Each step sets a preset and asks you to change one control.'), this.chapterList());
      return;
    }
    const step = tour.steps[link.step - 1];
    this.renderStep(tour.chapter, tour.title, link.step, tour.steps.length, step);
    await this.apply(step);
  }

  private chapterList(): HTMLElement {
    return el(
      'ol',
      { class: 'tour-chapters', 'aria-label': 'Tours' },
      ...TOURS.map((t) => el('li', {}, this.stepLink({ chapter: t.chapter, step: 1 }, `Chapter ${t.chapter}: ${t.title}`), ` (${t.steps.length} steps)`)),
    );
  }

  private stepLink(link: TourLink, text: string, rel?: string): HTMLAnchorElement {
    const a = el('a', { href: tourQuery(link), ...(rel ? { rel } : {}) }, text);
    a.addEventListener('click', (e) => {
      if (e.metaKey || e.ctrlKey || e.shiftKey || e.button !== 0) return; // a new tab gets the plain link
      e.preventDefault();
      void this.show(link).then(() => this.focus());
    });
    return a;
  }

  /** "All tours": the list, whose link is the page without the tour keys. */
  private listLink(): HTMLAnchorElement {
    const a = el('a', { href: '?' }, 'All tours');
    a.addEventListener('click', (e) => {
      if (e.metaKey || e.ctrlKey || e.shiftKey || e.button !== 0) return;
      e.preventDefault();
      void this.show(null).then(() => this.focus());
    });
    return a;
  }

  private renderStep(chapter: number, title: string, n: number, count: number, step: TourStep): void {
    const mark = el('span', { class: 'tour-check', 'aria-hidden': 'true' }, '○');
    const status = el('span', { class: 'tour-status', role: 'status' });
    const look = el('button', { type: 'button' }, 'Show the control');
    look.addEventListener('click', () => {
      const c = highlightControl(step.focus);
      c?.querySelector<HTMLElement>('input, select, button')?.focus();
    });
    const solve = el('button', { type: 'button' }, 'Show me');
    solve.addEventListener('click', () => void this.host.session.store.set(step.solution));
    const quote = el(
      'figure',
      { class: 'tour-quote' },
      el('blockquote', { lang: 'pt', cite: 'B. F. D. Fragoso, Aplicação de textura e bump procedural em superfícies, PUC-Rio 2019' }, el('p', {}, ...withEmphasis(step.quote.pt))),
      el('p', {}, step.quote.en),
      el('figcaption', { class: 'lab-note' }, `Thesis, ${step.quote.source}`),
    );
    const nav = el(
      'nav',
      { class: 'tour-nav', 'aria-label': 'Tour steps' },
      n > 1 ? this.stepLink({ chapter, step: n - 1 }, '← Previous', 'prev') : el('span'),
      this.listLink(),
      n < count ? this.stepLink({ chapter, step: n + 1 }, 'Next →', 'next') : el('span'),
    );
    this.body.replaceChildren(
      el('p', { class: 'lab-note' }, `Chapter ${chapter}: ${title} — step ${n} of ${count}`),
      el('h3', { class: 'tour-step-title', tabindex: '-1' }, step.title),
      quote,
      el('p', {}, 'Look at: ', el('strong', {}, LABELS.get(step.focus) ?? step.focus), ' ', look),
      el('p', { class: 'tour-task' }, mark, el('span', {}, step.task)),
      el('p', {}, solve, ' ', status),
      nav,
    );
    this.check = { mark, status, step };
    this.updateCheck();
  }

  private async apply(step: TourStep): Promise<void> {
    const { session } = this.host;
    try {
      await session.applyPreset(step.preset);
    } catch {
      return; // the page already explains a model that failed to load
    }
    if (step.params) session.store.set(step.params);
    // Every step starts from the model's home view, turned by the step's own camera if it has one.
    session.setCamera('home');
    if (step.camera) session.setCamera(step.camera);
    highlightControl(step.focus);
    this.updateCheck();
  }

  private updateCheck(): void {
    if (!this.check) return;
    const done = this.check.step.done(this.host.session.store.peek());
    const was = this.check.mark.classList.contains('done');
    this.check.mark.textContent = done ? '✓' : '○';
    this.check.mark.classList.toggle('done', done);
    this.root.dataset.done = String(done);
    if (done !== was) this.check.status.textContent = done ? '✓ Done: the task is met.' : '';
  }

  /** The address bar carries the step's link (the other keys are the URL sync's). */
  private writeAddress(link: TourLink | null): void {
    const url = new URL(location.href);
    if (link) {
      url.searchParams.set('tour', String(link.chapter));
      url.searchParams.set('step', String(link.step));
    } else {
      url.searchParams.delete('tour');
      url.searchParams.delete('step');
    }
    history.replaceState(history.state, '', `${url.pathname}${url.search}${url.hash}`);
  }
}
