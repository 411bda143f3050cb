// The control panel, generated from the parameter schema: one folder per group, one control per
// parameter, its doc text as the tooltip. A new schema entry needs no UI code here.

import GUI, { type Controller } from 'lil-gui';
import { PARAMS, type ParamDef, type Params } from '../params/schema';
import type { ParamStore } from '../params/store';

export class Panel {
  readonly gui: GUI;
  private proxy: Record<string, unknown> = {};
  private controllers = new Map<string, Controller[]>();
  private unsubscribe: () => void;

  constructor(private store: ParamStore, container?: HTMLElement) {
    this.gui = new GUI({ title: 'Patina controls', container, width: 290 });
    const folders = new Map<string, GUI>();
    for (const def of PARAMS) {
      let folder = folders.get(def.group);
      if (!folder) {
        folder = this.gui.addFolder(def.group);
        if (def.group.startsWith('Light')) folder.close();
        folders.set(def.group, folder);
      }
      this.addControl(folder, def);
    }
    this.sync(store.peek());
    this.unsubscribe = store.subscribe((_changed, params) => this.sync(params));
  }

  private addControl(folder: GUI, def: ParamDef): void {
    const set = (value: unknown) => this.store.set({ [def.id]: value });
    const ctrls: Controller[] = [];
    switch (def.type) {
      case 'number':
        this.proxy[def.id] = def.default;
        ctrls.push(folder.add(this.proxy, def.id, def.min, def.max, def.step).onChange(set));
        break;
      case 'boolean':
        this.proxy[def.id] = def.default;
        ctrls.push(folder.add(this.proxy, def.id).onChange(set));
        break;
      case 'color':
        this.proxy[def.id] = def.default;
        ctrls.push(folder.addColor(this.proxy, def.id).onChange(set));
        break;
      case 'enum':
        this.proxy[def.id] = def.default;
        ctrls.push(folder.add(this.proxy, def.id, Object.fromEntries(def.options.map((o) => [o.label, o.value]))).onChange(set));
        break;
      case 'vec3':
        ['x', 'y', 'z'].forEach((axis, i) => {
          const key = `${def.id}.${axis}`;
          this.proxy[key] = def.default[i];
          const c = folder.add(this.proxy, key, def.min, def.max, def.step).name(`${def.label} ${axis}`);
          c.onChange(() => set([0, 1, 2].map((j) => this.proxy[`${def.id}.${'xyz'[j]}`] as number)));
          ctrls.push(c);
        });
        break;
    }
    for (const c of ctrls) {
      if (def.type !== 'vec3') c.name(def.label);
      c.domElement.title = def.doc;
      c.domElement.dataset.param = def.id;
    }
    this.controllers.set(def.id, ctrls);
  }

  /** Reflects store values (changed by URL, API or presets) in the controls. */
  private sync(params: Readonly<Params>): void {
    for (const def of PARAMS) {
      const v = params[def.id];
      if (def.type === 'vec3') (v as number[]).forEach((x, i) => (this.proxy[`${def.id}.${'xyz'[i]}`] = x));
      else this.proxy[def.id] = v;
      for (const c of this.controllers.get(def.id) ?? []) c.updateDisplay();
    }
  }

  dispose(): void {
    this.unsubscribe();
    this.gui.destroy();
  }
}
