// The toolbar: model picker, "Open file…" and the preset picker (grouped by thesis figure).
// It reflects the session (a preset or the API may change the model) and drives it.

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

export class Toolbar {
  constructor(
    private session: Session,
    private els: ToolbarElements,
    messages: Messages,
  ) {
    const { modelSelect, presetSelect, openButton, fileInput } = els;
    for (const m of session.models) modelSelect.add(new Option(m.label, m.id));
    modelSelect.addEventListener('change', () => {
      if (modelSelect.value !== OTHER) void session.load(modelSelect.value).catch(() => {});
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
      if (e.type === 'model') this.showModel();
      if (e.type === 'preset') this.showPreset();
    });
    this.showModel();
    this.showPreset();
  }

  /** Pre-selects a model before it has loaded (the first load from the URL). */
  showModel(pending?: string): void {
    const sel = this.els.modelSelect;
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

  private showPreset(): void {
    const sel = this.els.presetSelect;
    const id = this.session.presetId;
    sel.value = id ?? OTHER;
    const preset = id ? PRESET_BY_ID.get(id) : undefined;
    sel.title = preset ? preset.doc : 'Presets reproduce the thesis figures; changing a control keeps the preset as the base of the link';
  }
}
