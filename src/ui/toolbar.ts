// The toolbar: model picker, "Open file…" and the preset picker (grouped by thesis figure).
// It reflects the session (a preset or the API may change the model) and drives it. The model
// picker names what is on screen: while the water study draws its own grid it says "Water grid"
// (an entry that cannot be chosen), and picking a model then leaves the study.

import { appendGroupedOptions } from './grouped-select';
import { PRESETS, PRESET_BY_ID } from '../params/presets';
import type { Session } from '../session';
import type { Messages } from './messages';
import { filesFromFileList } from '../gltf/load';

export interface ToolbarElements {
  modelSelect: HTMLSelectElement;
  presetSelect: HTMLSelectElement;
  openButton: HTMLButtonElement;
  fileInput: HTMLInputElement;
}

const OTHER = '';
/** Value of the model picker's entry for the water study's own grid (never a model id: ids are words). */
const WATER_GRID = '#water-grid';
export const WATER_GRID_LABEL = 'Water grid';

export class Toolbar {
  constructor(
    private session: Session,
    private els: ToolbarElements,
    messages: Messages,
  ) {
    const { modelSelect, presetSelect, openButton, fileInput } = els;
    for (const m of session.models) modelSelect.add(new Option(m.label, m.id));
    modelSelect.addEventListener('change', () => {
      const id = modelSelect.value;
      if (!session.models.some((m) => m.id === id)) return;
      // The water study draws its grid instead of any model: choosing one means seeing it.
      if (session.store.peek().study === 'water') session.store.set({ study: 'none' });
      void session.load(id).catch(() => {});
    });
    openButton.addEventListener('click', () => fileInput.click());
    fileInput.addEventListener('change', async () => {
      if (!fileInput.files?.length) return;
      const files = await filesFromFileList([...fileInput.files]);
      fileInput.value = '';
      await session.load(files).catch(() => {});
    });

    presetSelect.add(new Option('Custom', OTHER));
    appendGroupedOptions(presetSelect, PRESETS, (p) => {
      const o = new Option(p.label, p.id);
      o.title = p.doc;
      return o;
    });
    presetSelect.addEventListener('change', () => {
      const id = presetSelect.value;
      if (id === OTHER) {
        session.setPreset(null);
        return;
      }
      const preset = PRESET_BY_ID.get(id);
      if (!preset) return;
      messages.show('info', `${preset.label}: ${preset.doc}`, 'preset-doc', { timeout: 8000 });
      void session.applyPreset(id).catch(() => {});
    });

    session.on((e) => {
      if (e.type === 'model' || (e.type === 'params' && e.changed.has('study'))) this.showModel();
      if (e.type === 'preset') this.showPreset();
    });
    this.showModel();
    this.showPreset();
  }

  /** Pre-selects a model before it has loaded (the first load from the URL). */
  showModel(pending?: string): void {
    const sel = this.els.modelSelect;
    if (this.showStudyScene()) return;
    const ref = pending ?? this.session.modelRef;
    const bundled = ref !== null && this.session.models.some((m) => m.id === ref);
    let other = sel.querySelector<HTMLOptionElement>('option[data-other]');
    if (bundled) {
      other?.remove();
      sel.value = ref!;
      return;
    }
    if (!other) {
      other = new Option('', OTHER);
      other.dataset.other = '1';
      sel.add(other, 0);
    }
    other.textContent = ref === null ? (this.session.app.modelName ? '(local file)' : '(none)') : '(from URL)';
    other.title = ref ?? this.session.app.modelName ?? '';
    sel.value = OTHER;
  }

  /** While the water study is on, the picker says so; returns whether it is. */
  private showStudyScene(): boolean {
    const sel = this.els.modelSelect;
    let entry = sel.querySelector<HTMLOptionElement>('option[data-study]');
    if (this.session.store.peek().study !== 'water') {
      entry?.remove();
      return false;
    }
    if (!entry) {
      entry = new Option(WATER_GRID_LABEL, WATER_GRID);
      entry.dataset.study = 'water';
      entry.disabled = true; // shown, not chosen: the study's parameters switch it
      entry.title = 'The water study draws its own grid. Choose a model to leave the study.';
      sel.add(entry, 0);
    }
    sel.value = WATER_GRID;
    return true;
  }

  private showPreset(): void {
    const sel = this.els.presetSelect;
    const id = this.session.presetId;
    sel.value = id ?? OTHER;
    const preset = id ? PRESET_BY_ID.get(id) : undefined;
    sel.title = preset ? preset.doc : 'Presets reproduce the thesis figures; changing a control keeps the preset as the base of the link';
  }
}
