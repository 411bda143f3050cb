// Applying a preset: every parameter back to its default, the preset's values on top, and its
// model loaded if it names one that is not already on screen.

import { PRESET_BY_ID, presetParams } from './presets';
import type { ParamStore } from './store';

export interface ModelLoader {
  modelName: string | null;
  load(idOrUrl: string): Promise<void>;
}

export async function applyPreset(id: string, store: ParamStore, loader: ModelLoader): Promise<void> {
  const preset = PRESET_BY_ID.get(id);
  if (!preset) throw new Error(`unknown preset "${id}"`);
  store.set(presetParams(preset));
  if (preset.model && !loader.modelName?.startsWith(preset.model)) await loader.load(preset.model);
}
