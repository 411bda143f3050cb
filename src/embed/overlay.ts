// The small overlay of an embed (?embed=1): the preset's name and a link that opens the same
// picture in the full app in a new tab. Nothing here animates or asks for frames.

import { PRESET_BY_ID } from '../params/presets';
import type { Session } from '../session';

export function installEmbedOverlay(session: Session, parent: HTMLElement): HTMLElement {
  const box = document.createElement('div');
  box.className = 'embed-overlay';
  box.setAttribute('role', 'group');
  box.setAttribute('aria-label', 'Patina');
  const label = document.createElement('span');
  label.className = 'embed-preset';
  const link = document.createElement('a');
  link.className = 'embed-open';
  link.target = '_blank';
  link.rel = 'noopener';
  link.textContent = 'Open in Patina ↗';
  link.title = 'Open this view in the full Patina app, in a new tab';
  const refresh = (): void => {
    link.href = session.link(new URL(location.href), { forFullApp: true });
  };
  const showPreset = (): void => {
    const p = session.presetId ? PRESET_BY_ID.get(session.presetId) : undefined;
    label.textContent = p ? p.label : '';
    label.hidden = !p;
    if (p) label.title = p.doc;
  };
  for (const ev of ['pointerenter', 'focus', 'mousedown', 'click']) link.addEventListener(ev, refresh);
  session.on((e) => {
    if (e.type === 'preset') showPreset();
  });
  refresh();
  showPreset();
  box.append(label, link);
  parent.append(box);
  return box;
}
