// Keeps the address bar in step with what is on screen: every change (parameters, model, preset,
// camera) schedules one history.replaceState, debounced (300 ms after the last change, at most
// 1 s after the first, so a running auto-rotate still updates it). No history entries are added.

import type { Session } from '../session';

export function startUrlSync(session: Session, options: { delay?: number; maxWait?: number } = {}): () => void {
  const delay = options.delay ?? 300;
  const maxWait = options.maxWait ?? 1000;
  let timer = 0;
  let first = 0;
  const write = (): void => {
    timer = 0;
    first = 0;
    const here = new URL(location.href);
    const query = session.query(here);
    if (query !== here.search) history.replaceState(history.state, '', `${here.pathname}${query}${here.hash}`);
  };
  const schedule = (): void => {
    const now = performance.now();
    if (!first) first = now;
    clearTimeout(timer);
    timer = window.setTimeout(write, Math.max(0, Math.min(delay, first + maxWait - now)));
  };
  const off = session.on(schedule);
  schedule();
  return () => {
    off();
    clearTimeout(timer);
  };
}
