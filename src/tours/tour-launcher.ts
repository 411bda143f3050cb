// Starts a guided tour: from a link (?tour=<chapter>&step=<n>, once the first model is on
// screen) or from the toolbar's "Tours" button (the list of chapters). The panel and the tour
// data are a lazy chunk (tour-panel.ts, tours.ts).

import type { Session } from '../session';
import { readTourLink, type TourLink } from './tour-link';

export interface TourHost {
  session: Session;
  /** the toolbar button that opens the list of tours */
  button: HTMLButtonElement;
  container: HTMLElement;
  /** shows a warning in the page */
  warn(text: string): void;
}

interface OpenTour {
  show(link: TourLink | null): Promise<void>;
  focus(): void;
  close(): void;
}

export function installTourLauncher(host: TourHost, search: URLSearchParams, ready: Promise<void>): void {
  let panel: Promise<OpenTour> | null = null;
  const open = (): Promise<OpenTour> =>
    (panel ??= import('./tour-panel').then(({ TourPanel }) => {
      const p = new TourPanel(host, () => {
        panel = null;
        host.button.setAttribute('aria-pressed', 'false');
        host.button.focus();
      });
      host.button.setAttribute('aria-pressed', 'true');
      return p;
    }));
  host.button.hidden = false;
  host.button.addEventListener('click', () => {
    if (panel) return void panel.then((p) => p.close()); // a toggle, like the Noise lab's button
    void open().then(async (p) => {
      await p.show(null);
      p.focus();
    });
  });
  const { link, warning } = readTourLink(search);
  if (warning) host.warn(warning);
  if (link) void ready.then(() => open()).then((p) => p.show(link));
}
