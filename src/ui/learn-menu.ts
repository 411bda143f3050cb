// The toolbar's Learn menu: the teaching tools (noise lab, pixel inspector, height function,
// comparisons, tours) behind one button, so the toolbar keeps to one row at 1280 px. A
// disclosure: the button shows or hides the group of tool buttons under it; Escape, a click
// elsewhere or the focus leaving hide it, and so does pressing a tool (once the tool has its
// click). Every tool button keeps its id, name and state (aria-pressed / aria-expanded).

export function installLearnMenu(toggle: HTMLButtonElement, menu: HTMLElement): void {
  const root = toggle.parentElement!;
  const items = (): HTMLButtonElement[] => [...menu.querySelectorAll<HTMLButtonElement>(':scope > button')];
  const setOpen = (open: boolean): void => {
    menu.hidden = !open;
    toggle.setAttribute('aria-expanded', String(open));
  };

  toggle.addEventListener('click', () => {
    setOpen(menu.hidden);
    if (!menu.hidden) items().find((b) => !b.hidden)?.focus();
  });
  // Bubbling: the tool's own handler has run; its panel takes the focus later (lazy chunks).
  menu.addEventListener('click', (e) => {
    const item = (e.target as Element).closest('button');
    if (!item) return;
    setOpen(false);
    if (document.activeElement === item || document.activeElement === document.body) toggle.focus();
  });
  root.addEventListener('keydown', (e) => {
    if (e.key !== 'Escape' || menu.hidden) return;
    e.stopPropagation();
    setOpen(false);
    toggle.focus();
  });
  root.addEventListener('focusout', (e) => {
    const to = e.relatedTarget as Node | null;
    if (to && !root.contains(to)) setOpen(false);
  });
  document.addEventListener('pointerdown', (e) => {
    if (!menu.hidden && !root.contains(e.target as Node)) setOpen(false);
  });
  // A tool gives the focus back to its button when it closes (the tours, the lab, the chooser):
  // with the menu shut that would drop the focus, so the menu opens for it.
  for (const item of items()) {
    item.focus = (options?: FocusOptions): void => {
      if (menu.hidden && !item.hidden) setOpen(true);
      HTMLElement.prototype.focus.call(item, options);
    };
  }
}
