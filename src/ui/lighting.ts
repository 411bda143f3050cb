// The lighting indicator: says which lighting is in use — the thesis' four point lights, or an
// image-based environment — and one button that flips between the thesis lighting and the
// studio. It reads the `environment` parameter by id, so it starts working the moment the schema
// has one (an enum with a `none` and a `studio` option); until then it says "Thesis lighting"
// and shows no button.

import type { ParamDef, EnumParam } from '../params/schema';
import { STUDIO_LIGHTING as STUDIO_LOOK, THESIS_LIGHTING as THESIS_LOOK } from '../params/lighting-looks';

export const ENVIRONMENT_ID = 'environment';
/** The environment options the switch flips between. */
export const THESIS_LIGHTING_VALUE = 'none';
export const STUDIO_LIGHTING_VALUE = 'studio';

export interface LightingView {
  /** Which lighting is in use ("Thesis lighting", "Studio lighting"). */
  name: string;
  /** What it is made of (": four point lights"), left out on narrow screens. */
  detail: string;
  /** The switch, or null when there is nothing to switch to (no `environment` parameter yet). */
  switch: { label: string; to: string } | null;
}

/** The `environment` parameter, if the schema has one the switch can use. */
export function environmentParam(schema: readonly ParamDef[]): EnumParam | null {
  const def = schema.find((p) => p.id === ENVIRONMENT_ID);
  if (!def || def.type !== 'enum') return null;
  const values = def.options.map((o) => o.value);
  return values.includes(THESIS_LIGHTING_VALUE) && values.includes(STUDIO_LIGHTING_VALUE) ? def : null;
}

/** What the indicator shows for the environment value `value` (unknown or absent: the thesis lighting). */
export function lightingView(def: EnumParam | null, value: unknown): LightingView {
  const option = def?.options.find((o) => o.value === value);
  if (!def || !option || option.value === THESIS_LIGHTING_VALUE) {
    return {
      name: 'Thesis lighting',
      detail: ': four point lights',
      switch: def ? { label: 'Use studio lighting', to: STUDIO_LIGHTING_VALUE } : null,
    };
  }
  const name = /lighting$/i.test(option.label) ? option.label : `${option.label} lighting`;
  return { name, detail: ' and the point lights', switch: { label: 'Use thesis lighting', to: THESIS_LIGHTING_VALUE } };
}

export interface LightingElements {
  status: HTMLElement;
  button: HTMLButtonElement;
}

/** Anything that holds the parameters: the store (values checked against the schema at run time). */
export interface LightingStore {
  peek(): Readonly<Record<string, unknown>>;
  setFromInput(input: unknown): unknown;
  subscribe(listener: (changed: ReadonlySet<string>) => void): () => void;
}

export class LightingIndicator {
  private readonly def: EnumParam | null;
  private readonly unsubscribe: () => void;

  constructor(
    private store: LightingStore,
    private els: LightingElements,
    schema: readonly ParamDef[],
  ) {
    this.def = environmentParam(schema);
    els.button.addEventListener('click', () => {
      const to = lightingView(this.def, this.value()).switch?.to;
      // The whole look flips, not only the environment: tone mapping, backdrop and floor go with it.
      if (to) store.setFromInput({ ...(to === STUDIO_LIGHTING_VALUE ? STUDIO_LOOK : THESIS_LOOK), [ENVIRONMENT_ID]: to });
    });
    this.unsubscribe = store.subscribe((changed) => {
      if (changed.has(ENVIRONMENT_ID)) this.show();
    });
    this.show();
  }

  private value(): unknown {
    return this.store.peek()[ENVIRONMENT_ID];
  }

  private show(): void {
    const view = lightingView(this.def, this.value());
    const { status, button } = this.els;
    const detail = Object.assign(document.createElement('span'), { className: 'lighting-detail', textContent: view.detail });
    status.replaceChildren(view.name, detail);
    status.title = view.name + view.detail;
    button.hidden = view.switch === null;
    if (view.switch) button.textContent = view.switch.label;
  }

  dispose(): void {
    this.unsubscribe();
  }
}
