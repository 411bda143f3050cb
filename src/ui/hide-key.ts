// Key H hides and shows the controls (panel and toolbar), unless the user is typing in a field.

function isTyping(target: EventTarget | null): boolean {
  if (!(target instanceof HTMLElement)) return false;
  if (target.isContentEditable) return true;
  if (target instanceof HTMLTextAreaElement || target instanceof HTMLSelectElement) return true;
  if (target instanceof HTMLInputElement) return !['checkbox', 'radio', 'button', 'submit', 'reset', 'range', 'color', 'file'].includes(target.type);
  return false;
}

export function installHideKey(elements: HTMLElement[], fallbackFocus: HTMLElement): () => void {
  const onKey = (e: KeyboardEvent): void => {
    if (e.key !== 'h' && e.key !== 'H') return;
    if (e.ctrlKey || e.altKey || e.metaKey || e.repeat || isTyping(e.target)) return;
    e.preventDefault();
    const hide = !elements.every((el) => el.hidden);
    if (hide && elements.some((el) => el.contains(document.activeElement))) fallbackFocus.focus({ preventScroll: true });
    for (const el of elements) el.hidden = hide;
    document.body.classList.toggle('controls-hidden', hide);
  };
  document.addEventListener('keydown', onKey);
  return () => document.removeEventListener('keydown', onKey);
}
