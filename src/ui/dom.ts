// One small element builder for the panels built in code (the noise lab, tours, the height editor,
// the compare chooser). Keys that only exist as attributes (aria-*, data-*, role, tabindex, class)
// are set as attributes; every other key as a property (className, type, textContent, href…).

type Props<K extends keyof HTMLElementTagNameMap> = Partial<HTMLElementTagNameMap[K]> & Record<string, unknown>;

const isAttribute = (key: string): boolean => key.startsWith('aria-') || key.startsWith('data-') || key === 'role' || key === 'tabindex' || key === 'class';

/** `<tag>` with `props` and `children` appended. */
export function el<K extends keyof HTMLElementTagNameMap>(tag: K, props: Props<K> = {} as Props<K>, ...children: (Node | string)[]): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(props)) {
    if (isAttribute(k)) e.setAttribute(k, String(v));
    else (e as unknown as Record<string, unknown>)[k] = v;
  }
  e.append(...children);
  return e;
}
