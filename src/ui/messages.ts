// In-page messages (errors, warnings, notices) and the progress bar. Nothing is ever only a
// console warning or an alert(): everything a user should know lands here.

export type MessageKind = 'error' | 'warning' | 'info';

export class Messages {
  constructor(
    private root: HTMLElement,
    private progress: HTMLElement,
  ) {}

  /**
   * Shows a message. `key` replaces an earlier message with the same key; `group` lets a caller
   * clear its own messages (clearGroup); `timeout` (ms) removes a passing notice by itself.
   */
  show(kind: MessageKind, text: string, key?: string, options: { group?: string; timeout?: number } = {}): HTMLElement {
    if (key) this.root.querySelector(`[data-key="${CSS.escape(key)}"]`)?.remove();
    const el = document.createElement('div');
    el.className = `message ${kind}`;
    el.setAttribute('role', kind === 'error' ? 'alert' : 'status');
    el.dataset.kind = kind;
    if (key) el.dataset.key = key;
    if (options.group) el.dataset.group = options.group;
    if (options.timeout) setTimeout(() => el.remove(), options.timeout);
    const body = document.createElement('span');
    body.className = 'message-text';
    body.textContent = text;
    const close = document.createElement('button');
    close.type = 'button';
    close.className = 'close';
    close.setAttribute('aria-label', 'Dismiss message');
    close.textContent = '×';
    close.addEventListener('click', () => el.remove());
    el.append(body, close);
    this.root.append(el);
    return el;
  }

  clear(kind?: MessageKind): void {
    for (const el of this.root.querySelectorAll<HTMLElement>('.message')) if (!kind || el.dataset.kind === kind) el.remove();
  }

  clearGroup(group: string): void {
    for (const el of this.root.querySelectorAll<HTMLElement>('.message')) if (el.dataset.group === group) el.remove();
  }

  setProgress(fraction: number | null, label = ''): void {
    if (fraction === null) {
      this.progress.hidden = true;
      return;
    }
    const pct = Math.round(Math.max(0, Math.min(1, fraction)) * 100);
    this.progress.hidden = false;
    this.progress.setAttribute('aria-valuenow', String(pct));
    (this.progress.querySelector('.progress-bar') as HTMLElement).style.width = `${pct}%`;
    (this.progress.querySelector('.progress-label') as HTMLElement).textContent = `${label} ${pct}%`;
  }
}

/** Replaces the canvas with a plain explanation (no WebGL2, fatal boot error). */
export function showFatal(container: HTMLElement, text: string): void {
  container.innerHTML = '';
  const wrap = document.createElement('div');
  wrap.className = 'fatal';
  wrap.setAttribute('role', 'alert');
  const box = document.createElement('div');
  box.textContent = text;
  wrap.append(box);
  container.append(wrap);
}
