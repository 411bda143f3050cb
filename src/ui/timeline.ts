// The animation timeline, shown while the model has glTF animations: play/pause, the clip
// picker (when there are several, plus "Rest pose"), a scrub bar over the clip and the time.
// Play, the clip and the clock are the same parameters and clock as everywhere else (play,
// animationClip, patina.time()), so the URL, presets and the embed API see what it does.

import type { App } from '../app';
import type { ParamStore } from '../params/store';
import type { Session } from '../session';

export interface TimelineElements {
  root: HTMLElement;
  play: HTMLButtonElement;
  clip: HTMLSelectElement;
  scrub: HTMLInputElement;
  time: HTMLOutputElement;
}

const REST = '-1';

export class Timeline {
  private clipsKey = '';
  private raf = 0;

  constructor(
    private app: App,
    private store: ParamStore,
    session: Session,
    private els: TimelineElements,
  ) {
    els.play.addEventListener('click', () => {
      const params = this.store.peek();
      if (this.app.clipPlays(params)) {
        this.store.set({ play: false });
        return;
      }
      // Not playing, or played to its end: play (from the start if it has finished).
      this.app.restartFinishedClip(params);
      this.store.set({ play: true });
      this.refresh();
    });
    els.clip.addEventListener('change', () => {
      this.app.setTime(0);
      this.store.set({ animationClip: Number(els.clip.value) });
      this.showTime();
    });
    els.scrub.addEventListener('input', () => {
      // Scrubbing pauses: the picture shows the moment under the thumb. (Read the thumb first:
      // pausing refreshes the bar, which moves the thumb to the clock.)
      const t = Number(els.scrub.value);
      this.app.setTime(t);
      this.store.set({ play: false });
      this.showTime(); // already paused: no change event would refresh the label
    });
    session.on((e) => {
      if (e.type === 'model' || e.type === 'params') this.refresh();
    });
    this.refresh();
  }

  /** Rebuilds the picker when the model changes, and follows the clock while it runs. */
  refresh(): void {
    const clips = this.app.clips();
    const { root, clip, play, scrub } = this.els;
    root.hidden = clips.length === 0;
    if (root.hidden) return;
    const key = clips.map((c) => `${c.name}:${c.duration}`).join('|');
    if (key !== this.clipsKey) {
      this.clipsKey = key;
      clip.replaceChildren(...clips.map((c, i) => new Option(`${c.name} (${c.duration.toFixed(2)} s)`, String(i))), new Option('Rest pose', REST));
    }
    const params = this.store.peek();
    const current = this.app.clipFor(params);
    clip.value = current ? String(current.index) : REST;
    clip.hidden = clips.length < 2;
    const playing = this.app.clipPlays(params);
    play.textContent = playing ? 'Pause' : 'Play';
    play.setAttribute('aria-pressed', String(playing));
    scrub.disabled = !current;
    scrub.max = String(current?.duration ?? 0);
    this.showTime();
    if (this.app.clipPlays(params) && !this.raf) this.follow();
  }

  private follow(): void {
    this.raf = requestAnimationFrame(() => {
      this.raf = 0;
      this.showTime();
      // Only while frames are drawn for the clip: paused, finished or on the rest pose, nothing.
      if (this.app.clipPlays(this.store.peek()) && !this.els.root.hidden) this.follow();
    });
  }

  private showTime(): void {
    const params = this.store.peek();
    const current = this.app.clipFor(params);
    const t = current ? this.app.clipTime(params, current.duration) : 0;
    this.els.scrub.value = String(t);
    this.els.scrub.setAttribute('aria-valuetext', `${t.toFixed(2)} of ${(current?.duration ?? 0).toFixed(2)} seconds`);
    this.els.time.value = current ? `${t.toFixed(2)} / ${current.duration.toFixed(2)} s` : 'rest pose';
  }
}
