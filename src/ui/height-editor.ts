// The live height function's editor (lazy chunk, with CodeMirror 6): a panel with the GLSL of
// `float height(vec3 p)`, a snippet menu, Apply (also Ctrl/Cmd-Enter), "Use the built-in
// height" and Close (also Escape). Apply goes through session.setHeight; its errors come back
// as lint diagnostics on the user's own lines and in a status line, and the picture keeps the
// last source that compiled.

import { EditorView, basicSetup } from 'codemirror';
import { keymap } from '@codemirror/view';
import { cpp } from '@codemirror/lang-cpp';
import { oneDark } from '@codemirror/theme-one-dark';
import { HighlightStyle, syntaxHighlighting } from '@codemirror/language';
import { tags } from '@lezer/highlight';
import { lintGutter, setDiagnostics, type Diagnostic } from '@codemirror/lint';
import type { Session } from '../session';
import type { HeightError } from '../params/height-source';
import { FBM_AS_TEXT, HEIGHT_SNIPPETS } from './height-snippets';
import './height-editor.css';
import { el } from './dom';

export interface HeightEditor {
  open(): void;
  close(): void;
  readonly isOpen: boolean;
}

/** The diagnostics of a result's errors, each over its whole line (clamped to the document). */
function diagnosticsFor(view: EditorView, errors: readonly HeightError[]): Diagnostic[] {
  const doc = view.state.doc;
  return errors.map((e) => {
    const line = doc.line(Math.min(Math.max(1, e.line), doc.lines));
    return { from: line.from, to: Math.max(line.from, line.to), severity: 'error', message: e.message };
  });
}

export function createHeightEditor(session: Session, button: HTMLButtonElement): HeightEditor {
  const status = el('p', { className: 'height-editor-status' });
  status.setAttribute('role', 'status');
  const snippet = el('select', { id: 'height-editor-snippet' }, el('option', { value: '', textContent: 'Choose…' }));
  for (const s of HEIGHT_SNIPPETS) snippet.append(el('option', { value: s.id, textContent: s.label }));
  const apply = el('button', { type: 'button', textContent: 'Apply', title: 'Compile and show it (Ctrl+Enter)' });
  const builtIn = el('button', { type: 'button', textContent: 'Use the built-in height' });
  const closeButton = el('button', { type: 'button', textContent: 'Close', title: 'Close (Escape)' });
  const title = el('h2', { id: 'height-editor-title', textContent: 'Height function' });
  const help = el('p', {
    className: 'height-editor-help',
    textContent:
      'float height(vec3 p) replaces the bump’s fractal f (the threshold and invert still apply). In scope: cnoise, fbm, turbulence, marble, bandWeight(f), marbleAxis() and frequency, amplitude, persistence, lacunarity, octaves, seed, marbleFrequency, marbleDistortion.',
  });
  const host = el('div', { className: 'height-editor-code' });
  const panel = el(
    'section',
    { id: 'height-editor', className: 'height-editor', hidden: true },
    el('header', {}, title, closeButton),
    help,
    el('label', { className: 'field', htmlFor: 'height-editor-snippet' }, el('span', { textContent: 'Snippet' }), snippet),
    host,
    el('div', { className: 'height-editor-actions' }, apply, builtIn),
    status,
  );
  panel.setAttribute('aria-labelledby', title.id);
  document.body.append(panel);

  const view = new EditorView({
    doc: session.height ?? FBM_AS_TEXT,
    parent: host,
    extensions: [
      keymap.of([{ key: 'Mod-Enter', run: () => (void run(), true) }]),
      basicSetup,
      cpp(),
      lintGutter(),
      EditorView.contentAttributes.of({ 'aria-label': 'GLSL source of float height(vec3 p)' }),
      oneDark,
      // One Dark's grey (#7d8799) is below 4.5:1 on its background: comments and line numbers lighter.
      syntaxHighlighting(HighlightStyle.define([{ tag: tags.comment, color: '#a9b2c3' }])),
      // Wrapped lines and no height limit: the editor never scrolls by itself (the panel does), so
      // no scrollable region without a keyboard stop.
      EditorView.lineWrapping,
    ],
  });

  const show = (errors: readonly HeightError[], ok: string): void => {
    view.dispatch(setDiagnostics(view.state, diagnosticsFor(view, errors)));
    status.classList.toggle('error', errors.length > 0);
    status.textContent = errors.length
      ? `Not applied (the last height that compiled stays): ${errors.map((e) => `line ${e.line}: ${e.message}`).join('; ')}`
      : ok;
  };

  async function run(): Promise<void> {
    status.textContent = 'Compiling…';
    const result = await session.setHeight(view.state.doc.toString());
    show(result.errors, 'Applied: the bump, the relief colour and the height view use this function.');
  }

  apply.addEventListener('click', () => void run());
  builtIn.addEventListener('click', () => {
    void session.setHeight(null).then(() => show([], 'The built-in height (the Bump group’s fractal) is back.'));
  });
  snippet.addEventListener('change', () => {
    const s = HEIGHT_SNIPPETS.find((x) => x.id === snippet.value);
    if (!s) return;
    view.dispatch({ changes: { from: 0, to: view.state.doc.length, insert: s.source } });
    show([], `“${s.label}” is in the editor: Apply shows it.`);
  });

  const editor: HeightEditor = {
    get isOpen() {
      return !panel.hidden;
    },
    open() {
      // Below the toolbar, however many rows it wraps into.
      panel.style.top = `${Math.round(document.getElementById('toolbar')?.getBoundingClientRect().bottom ?? 0) + 8}px`;
      panel.hidden = false;
      button.setAttribute('aria-expanded', 'true');
      button.setAttribute('aria-controls', panel.id);
      if (session.height === null && !status.textContent) {
        const p = session.params();
        if (!p.bumpOn && !p.reliefOn) status.textContent = 'Switch on the Bump or Relief colour to see the height on the model.';
      }
      view.focus();
    },
    close() {
      panel.hidden = true;
      button.setAttribute('aria-expanded', 'false');
      button.focus();
    },
  };
  closeButton.addEventListener('click', () => editor.close());
  panel.addEventListener('keydown', (e) => {
    if (e.key === 'Escape' && !e.defaultPrevented) editor.close();
  });
  return editor;
}
