// Fills a <select> with one <optgroup> per group, in first-seen order (the preset pickers of the
// app's toolbar).

export function appendGroupedOptions<T extends { group: string }>(
  select: HTMLSelectElement,
  items: readonly T[],
  option: (item: T) => HTMLOptionElement,
): void {
  const groups = new Map<string, HTMLOptGroupElement>();
  for (const item of items) {
    let g = groups.get(item.group);
    if (!g) {
      g = document.createElement('optgroup');
      g.label = item.group;
      groups.set(item.group, g);
      select.append(g);
    }
    g.append(option(item));
  }
}
