// Opens and closes the noise lab: the toolbar's "Noise lab" button (aria-pressed) and `?lab=1`.
// The panel itself (lab-panel.ts, its plots and Figure 3's sources) is a lazy chunk loaded the
// first time it opens. The address bar keeps `lab=1` while it is open, so the link reopens it.

import type { App } from '../app';
import type { Session } from '../session';
import type { LabLineState } from './lab-line';

export interface LabHost {
  app: App;
  session: Session;
  line: LabLineState;
  /** the toolbar button that toggles the lab */
  button: HTMLButtonElement;
  /** where the panel goes */
  container: HTMLElement;
}

interface OpenPanel {
  dispose(): void;
  focus(): void;
}

export function installLabLauncher(host: LabHost, openAtStart: boolean): { toggle(open?: boolean): Promise<void> } {
  let panel: OpenPanel | null = null;
  let opening: Promise<void> | null = null;
  const { button } = host;
  button.hidden = false;

  const reflect = (open: boolean): void => {
    button.setAttribute('aria-pressed', String(open));
    const url = new URL(location.href);
    if (open === (url.searchParams.get('lab') === '1')) return;
    if (open) url.searchParams.set('lab', '1');
    else url.searchParams.delete('lab');
    history.replaceState(history.state, '', `${url.pathname}${url.search}${url.hash}`);
  };

  const toggle = async (open = !panel && !opening, focus = false): Promise<void> => {
    if (!open) {
      await opening;
      panel?.dispose();
      panel = null;
      reflect(false);
      return;
    }
    if (panel || opening) return opening ?? undefined;
    opening = import('./lab-panel').then(({ NoiseLabPanel }) => {
      panel = new NoiseLabPanel(host, () => void toggle(false).then(() => button.focus()));
      opening = null;
      reflect(true);
      if (focus) panel.focus();
    });
    return opening;
  };

  button.addEventListener('click', () => void toggle(undefined, true));
  if (openAtStart) void toggle(true);
  return { toggle: (open?: boolean) => toggle(open) };
}
