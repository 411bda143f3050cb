// The control panel, generated from the parameter schema: one folder per group (groups named
// "<Word> <n>", like "Light 1", are gathered in a "<Word>s" folder), one control per parameter,
// each with its label and its doc text (tooltip, screen-reader description, and a help line shown
// while the control has focus or always with "Show explanations"). Every folder has a reset
// button; folders remember whether they are open (localStorage). A new schema entry needs no UI
// code here.

import GUI, { type Controller } from 'lil-gui';
import { PARAMS, type ParamId, type Params, type SchemaParam } from '../params/schema';
import type { ParamStore } from '../params/store';
import { FrameMonitor } from './monitor';

export interface PanelActions {
  copyLink(): void;
  savePng(scale: number): void;
  exportSettings(): void;
  importSettings(): void;
  exportShader(): void;
  exportGlb(size: number): void;
  resetAll(): void;
  resetGroup(ids: readonly ParamId[]): void;
}

export interface PanelOptions {
  container: HTMLElement;
  /** Start with the whole panel collapsed (phone-sized screens). */
  startClosed: boolean;
  storage?: Storage | null;
  /** The whole panel was opened or collapsed (the view's framing follows it). */
  onToggle?: () => void;
}

const STORAGE_KEY = 'patina.panel.v1';

interface Remembered {
  open: Record<string, boolean>;
  explain: boolean;
}

function readRemembered(storage: Storage | null | undefined): Remembered {
  try {
    const raw = storage?.getItem(STORAGE_KEY);
    const data = raw ? (JSON.parse(raw) as Partial<Remembered>) : {};
    const open: Record<string, boolean> = {};
    if (data.open && typeof data.open === 'object') for (const [k, v] of Object.entries(data.open)) if (typeof v === 'boolean') open[k] = v;
    return { open, explain: data.explain === true };
  } catch {
    return { open: {}, explain: false };
  }
}

/** "Light 2" → "Lights"; other groups are top-level folders. */
export function parentGroup(group: string): string | null {
  const m = /^(.*\S)\s+\d+$/.exec(group);
  return m ? `${m[1]}s` : null;
}

let helpCounter = 0;

export class Panel {
  readonly gui: GUI;
  readonly monitor: FrameMonitor;
  private proxy: Record<string, unknown> = {};
  private controllers = new Map<string, Controller[]>();
  private helps = new Map<string, HTMLElement>();
  private remembered: Remembered;
  private unsubscribe: () => void;
  private glbSize = { size: 2048 };
  private pngScale = { scale: 1 };

  constructor(
    private store: ParamStore,
    private actions: PanelActions,
    private options: PanelOptions,
  ) {
    this.remembered = readRemembered(options.storage);
    this.gui = new GUI({ title: 'Controls', container: options.container, width: 300 });
    this.gui.domElement.id = 'controls';
    this.gui.domElement.classList.add('patina-panel');
    this.gui.domElement.classList.toggle('show-help', this.remembered.explain);
    this.gui.$title.setAttribute('title', 'Show or hide the controls (key H hides the whole panel)');

    const monitorEl = document.createElement('div');
    monitorEl.className = 'patina-monitor';
    this.gui.$children.append(monitorEl);
    this.monitor = new FrameMonitor(monitorEl);

    const hint = document.createElement('p');
    hint.className = 'patina-hint';
    hint.textContent = 'Each control explains itself while it has focus. H hides the panel.';
    this.gui.$children.append(hint);

    const explain = { explain: this.remembered.explain };
    this.gui
      .add(explain, 'explain')
      .name('Show explanations')
      .onChange((on: boolean) => {
        this.gui.domElement.classList.toggle('show-help', on);
        this.remembered.explain = on;
        this.save();
      });

    this.buildShareFolder();
    this.buildParamFolders();

    const resetAll = this.gui.add({ reset: () => this.actions.resetAll() }, 'reset').name('Reset all');
    resetAll.domElement.classList.add('patina-reset-all');
    resetAll.domElement.title = 'Every parameter back to its default (the model and the camera stay)';

    // Keyboard focus shows the control's help line. Focus from a click does not change which line
    // is shown: a line appearing or vanishing between mousedown and mouseup would move the
    // control away from under the pointer (mouse users have the tooltip, or "Show explanations").
    let pointerAt = -Infinity;
    this.gui.domElement.addEventListener('pointerdown', () => (pointerAt = performance.now()), true);
    this.gui.domElement.addEventListener('focusin', (e) => {
      if (performance.now() - pointerAt > 800) this.showHelpFor(e.target as Element);
    });
    this.gui.onOpenClose((changed) => {
      if (changed === this.gui) {
        this.options.onToggle?.();
        return;
      }
      const path = changed.domElement.dataset.path;
      if (!path) return;
      this.remembered.open[path] = !changed._closed;
      this.save();
    });
    if (options.startClosed) this.gui.close();

    this.sync(store.peek(), null);
    this.unsubscribe = store.subscribe((changed, params) => this.sync(params, changed));
  }

  private save(): void {
    try {
      this.options.storage?.setItem(STORAGE_KEY, JSON.stringify(this.remembered));
    } catch {
      /* storage full or blocked: the panel still works, it just forgets */
    }
  }

  private folder(parent: GUI, title: string, path: string, openByDefault: boolean): GUI {
    const f = parent.addFolder(title);
    f.domElement.dataset.path = path;
    f.domElement.classList.add('patina-folder');
    const open = this.remembered.open[path] ?? openByDefault;
    if (!open) f.close();
    return f;
  }

  private buildShareFolder(): void {
    const f = this.folder(this.gui, 'Share & save', 'Share & save', false);
    const a = this.actions;
    const describe = (c: Controller, text: string): Controller => {
      this.attachHelp(c, [c], `share-${helpCounter++}`, text);
      return c;
    };
    describe(f.add({ copy: () => a.copyLink() }, 'copy').name('Copy link'), 'Copies a link that reopens exactly this picture: every changed parameter, the model and the camera.');
    describe(
      f.add(this.pngScale, 'scale', { '1× (canvas size)': 1, '2×': 2, '4×': 4 }).name('PNG size'),
      'Screenshots are rendered again off-screen at this multiple of the canvas size, not upscaled.',
    );
    describe(f.add({ save: () => a.savePng(this.pngScale.scale) }, 'save').name('Save PNG'), 'Downloads the view as a PNG named after the model and the preset.');
    describe(f.add({ exp: () => a.exportSettings() }, 'exp').name('Export settings'), 'Downloads every parameter, the model and the camera as a JSON file.');
    describe(f.add({ imp: () => a.importSettings() }, 'imp').name('Import settings…'), 'Reads a JSON file saved with Export settings. Values out of range are clamped; anything else wrong rejects the file.');
    describe(
      f.add({ glsl: () => a.exportShader() }, 'glsl').name('Export shader'),
      'Downloads the noise, the layers that are on and the bump as one GLSL file to paste into another renderer (three.js example in the README). Placement masks are left out: it applies everywhere.',
    );
    describe(
      f.add(this.glbSize, 'size', { '512 px': 512, '1024 px': 1024, '2048 px': 2048, '4096 px': 4096 }).name('Texture size'),
      'Size of each texture the worn GLB carries (base colour, occlusion-roughness-metallic, normal, emission). 4096 px takes about 16× as long as 1024 px.',
    );
    describe(
      f.add({ glb: () => a.exportGlb(this.glbSize.size) }, 'glb').name('Export worn GLB…'),
      'Bakes every layer that is on — with the placement masks and the file’s own textures — into textures in the model’s UV space, and downloads the model as a GLB that any glTF viewer shows as it looks here (the lighting is the viewer’s). Models without usable UVs get a generated atlas. Cancel from the message it shows.',
    );
  }

  private buildParamFolders(): void {
    const folders = new Map<string, GUI>();
    const groupIds = new Map<string, ParamId[]>();
    for (const def of PARAMS) {
      const ids = groupIds.get(def.group) ?? [];
      ids.push(def.id);
      groupIds.set(def.group, ids);
    }
    const firstGroup = PARAMS[0]?.group;
    const resetButtons = new Map<GUI, () => void>();
    for (const def of PARAMS) {
      let folder = folders.get(def.group);
      if (!folder) {
        const parentName = parentGroup(def.group);
        let parent = this.gui;
        let path = def.group;
        if (parentName) {
          let p = folders.get(`\u0000${parentName}`);
          if (!p) {
            p = this.folder(this.gui, parentName, parentName, false);
            folders.set(`\u0000${parentName}`, p);
          }
          parent = p;
          path = `${parentName}/${def.group}`;
        }
        folder = this.folder(parent, def.group, path, !parentName && def.group === firstGroup);
        folder.domElement.dataset.group = def.group;
        folders.set(def.group, folder);
        const ids = groupIds.get(def.group)!;
        const group = def.group;
        // The reset button goes last: add it once all of the group's controls exist.
        const f = folder;
        resetButtons.set(f, () => {
          const c = f.add({ reset: () => this.actions.resetGroup(ids) }, 'reset').name(`Reset ${group}`);
          c.domElement.classList.add('patina-reset');
          c.domElement.title = `The ${group} parameters back to their defaults`;
        });
      }
      this.addControl(folder, def);
    }
    for (const add of resetButtons.values()) add();
  }

  private addControl(folder: GUI, def: SchemaParam): void {
    // lil-gui hands back untyped values: the store checks them against the schema.
    const set = (value: unknown) => this.store.setFromInput({ [def.id]: value });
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
      c.domElement.dataset.param = def.id;
    }
    this.attachHelp(ctrls[ctrls.length - 1], ctrls, def.id, def.doc);
    this.controllers.set(def.id, ctrls);
  }

  /** Tooltip, aria-describedby and a help line after `after`. */
  private attachHelp(after: Controller, ctrls: Controller[], key: string, doc: string): void {
    const help = document.createElement('p');
    help.className = 'patina-help';
    help.id = `help-${key.replace(/[^a-zA-Z0-9_-]/g, '_')}`;
    help.textContent = doc;
    after.domElement.after(help);
    for (const c of ctrls) {
      c.domElement.title = doc;
      c.domElement.dataset.help = help.id;
      const name = c.domElement.querySelector('.lil-name')?.textContent ?? '';
      for (const el of c.domElement.querySelectorAll('input, select, button')) {
        el.setAttribute('aria-describedby', help.id);
        // lil-gui labels inputs with aria-labelledby; the same words as aria-label keep the
        // name when a checker ignores a label scrolled out of the panel's view.
        if (name && el.tagName !== 'BUTTON') el.setAttribute('aria-label', name);
      }
    }
    this.helps.set(help.id, help);
  }

  private showHelpFor(target: Element): void {
    const id = target.closest<HTMLElement>('[data-help]')?.dataset.help;
    for (const [hid, el] of this.helps) el.classList.toggle('active', hid === id);
  }

  /** Reflects store values (changed by URL, API, presets, resets) in the controls. */
  private sync(params: Readonly<Params>, changed: ReadonlySet<ParamId> | null): void {
    for (const def of PARAMS) {
      if (changed && !changed.has(def.id)) continue;
      const v = params[def.id];
      if (def.type === 'vec3') (v as number[]).forEach((x, i) => (this.proxy[`${def.id}.${'xyz'[i]}`] = x));
      else this.proxy[def.id] = v;
      for (const c of this.controllers.get(def.id) ?? []) c.updateDisplay();
    }
  }

  /** Whether the controls show (the panel is not collapsed to its title bar). */
  get open(): boolean {
    return !this.gui._closed;
  }

  get hidden(): boolean {
    return this.gui._hidden;
  }

  dispose(): void {
    this.unsubscribe();
    this.monitor.dispose();
    this.gui.destroy();
  }
}
