// The toolbar's "Height function" button: loads the editor (a lazy chunk with CodeMirror) on
// first use, then opens and closes it. Only this stays in first paint.

import type { Session } from '../session';
import type { HeightEditor } from './height-editor';

export function installHeightEditorButton(button: HTMLButtonElement, session: Session): void {
  let editor: Promise<HeightEditor> | null = null;
  button.addEventListener('click', () => {
    editor ??= import('./height-editor').then((m) => m.createHeightEditor(session, button));
    void editor.then((e) => (e.isOpen ? e.close() : e.open()));
  });
}
