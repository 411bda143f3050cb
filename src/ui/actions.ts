// What the panel's buttons do: copy a link, save a PNG, export / import settings, export the shader, reset. Every
// outcome is a visible message.

import type { Session } from '../session';
import type { Messages } from './messages';
import type { PanelActions } from './panel';
import { MAX_SETTINGS_BYTES, parseSettings, serializeSettings } from '../params/settings-file';

export function download(blob: Blob, name: string): void {
  const href = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = href;
  a.download = name;
  a.hidden = true;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(href), 30_000);
}

const errorText = (e: unknown): string => (e instanceof Error ? e.message : String(e));

export function createActions(session: Session, messages: Messages, settingsInput: HTMLInputElement): PanelActions & {
  importSettingsText(text: string, name: string): Promise<boolean>;
} {
  const importSettingsText = async (text: string, name: string): Promise<boolean> => {
    const parsed = parseSettings(text);
    if (!parsed.ok) {
      const shown = parsed.errors.slice(0, 6);
      const more = parsed.errors.length > shown.length ? ` (and ${parsed.errors.length - shown.length} more)` : '';
      messages.show('error', `Settings file "${name}" was not applied: ${shown.join('; ')}${more}.`, 'settings');
      return false;
    }
    const { params, model, camera, preset, height } = parsed.settings;
    session.store.set(params);
    session.setPreset(preset);
    if (model && model !== session.modelRef) {
      try {
        await session.load(model);
      } catch {
        /* the load error is already on screen; the parameters are applied */
      }
    }
    if (camera) session.setCamera(camera);
    const heightResult = await session.setHeight(height ?? null);
    if (!heightResult.ok) {
      const where = heightResult.errors.map((e) => `line ${e.line}: ${e.message}`).join('; ');
      messages.show('warning', `Settings from "${name}" applied, but its height function does not compile (the last one stays): ${where}.`, 'settings');
    } else if (parsed.clamped.length) {
      messages.show('warning', `Settings from "${name}" applied; out-of-range values were clamped: ${parsed.clamped.join(', ')}.`, 'settings');
    } else messages.show('info', `Settings from "${name}" applied.`, 'settings', { timeout: 6000 });
    return true;
  };

  settingsInput.addEventListener('change', async () => {
    const file = settingsInput.files?.[0];
    settingsInput.value = '';
    if (!file) return;
    if (file.size > MAX_SETTINGS_BYTES) {
      messages.show('error', `Settings file "${file.name}" was not applied: it is ${Math.round(file.size / 1024)} KB; a settings file is a few KB.`, 'settings');
      return;
    }
    await importSettingsText(await file.text(), file.name);
  });

  return {
    async copyLink() {
      const link = session.link(new URL(location.href));
      const note = session.modelRef === null && session.app.modelName ? ' The model came from a local file, which a link cannot carry: the link opens the preset’s or the default model.' : '';
      try {
        if (!navigator.clipboard) throw new Error('no clipboard');
        await navigator.clipboard.writeText(link);
        messages.show('info', `Link copied.${note}`, 'link', { timeout: 5000 });
      } catch {
        // No clipboard access (permissions, insecure context): show the link to copy by hand.
        messages.show('info', `Copy this link: ${link}${note}`, 'link');
      }
    },
    async savePng(scale: number) {
      try {
        const blob = await session.app.screenshot(scale);
        const name = session.fileName('png', scale);
        download(blob, name);
        messages.show('info', `Saved ${name}.`, 'png', { timeout: 5000 });
      } catch (e) {
        messages.show('error', `Could not save the PNG: ${errorText(e)}`, 'png');
      }
    },
    exportSettings() {
      const text = serializeSettings({ params: session.store.get(), model: session.modelRef, camera: session.camera(), preset: session.presetId, height: session.height });
      const name = session.fileName('json');
      download(new Blob([text], { type: 'application/json' }), name);
      messages.show('info', `Saved ${name}.`, 'settings', { timeout: 5000 });
    },
    importSettings() {
      settingsInput.click();
    },
    async exportShader() {
      try {
        const text = await session.exportShader();
        const name = session.fileName('glsl');
        download(new Blob([text], { type: 'text/plain' }), name);
        messages.show('info', `Saved ${name}: the noise, layers and bump as one GLSL chunk (how to use it: its header, and the README's "Export").`, 'shader-export', { timeout: 6000 });
      } catch (e) {
        messages.show('error', `Could not export the shader: ${errorText(e)}`, 'shader-export');
      }
    },
    async exportGlb(size: number) {
      const controller = new AbortController();
      const note = messages.show('info', `Exporting the worn GLB (${size} px textures)…`, 'glb-export');
      const cancel = document.createElement('button');
      cancel.type = 'button';
      cancel.className = 'message-action';
      cancel.textContent = 'Cancel';
      cancel.addEventListener('click', () => controller.abort());
      note.querySelector('.message-text')!.after(cancel);
      try {
        const result = await session.app.exportGlb({ size, signal: controller.signal, onProgress: (f, label) => messages.setProgress(f, label) });
        const name = session.fileName('glb');
        download(result.blob, name);
        const atlas = result.materials.filter((m) => m.uv === 'atlas');
        const atlasNote = atlas.length ? ` ${atlas.length} material${atlas.length === 1 ? '' : 's'} got a generated UV atlas (${atlas.map((m) => `${m.name}: ${m.reason}`).join('; ')}).` : '';
        const warn = result.warnings.length ? ` ${result.warnings.join('; ')}.` : '';
        messages.show('info', `Saved ${name} (${(result.blob.size / 1048576).toFixed(1)} MB, ${result.materials.length} material${result.materials.length === 1 ? '' : 's'} baked in ${(result.ms / 1000).toFixed(1)} s).${atlasNote}${warn}`, 'glb-export', { timeout: 12000 });
      } catch (e) {
        if (e instanceof DOMException && e.name === 'AbortError') messages.show('info', 'The GLB export was cancelled.', 'glb-export', { timeout: 5000 });
        else messages.show('error', `Could not export the GLB: ${errorText(e)}`, 'glb-export');
      } finally {
        messages.setProgress(null);
      }
    },
    resetAll() {
      session.reset();
    },
    resetGroup(ids) {
      session.reset(ids);
    },
    importSettingsText,
  };
}
