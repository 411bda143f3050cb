// Boot: read the URL (parameters, preset, model, camera, page options), build the store, the app
// and the session, wire the UI for this mode (full app, ?embed=1, controls=0), the URL sync and,
// inside an iframe, the postMessage bridge; expose window.patina; show any fatal problem (no
// WebGL2) in the page instead of the canvas.

import { installLearnMenu } from './ui/learn-menu';
import { App, type AppState } from './app';
import { createApi, type PatinaApi } from './api';
import { ParamStore } from './params/store';
import { readUrl } from './params/link';
import { readPageOptions } from './params/page-options';
import { NoWebGL2Error } from './gl/context';
import { Session, type BundledModel } from './session';
import { Messages, showFatal } from './ui/messages';
import { installDropZone } from './ui/drop-zone';
import { Panel } from './ui/panel';
import { Toolbar } from './ui/toolbar';
import { LightingIndicator } from './ui/lighting';
import { Timeline } from './ui/timeline';
import { ViewLegend } from './ui/view-legend';
import { PARAMS } from './params/schema';
import { createActions } from './ui/actions';
import { startUrlSync } from './ui/url-sync';
import { installHideKey } from './ui/hide-key';
import { installHeightEditorButton } from './ui/height-editor-button';
import { watchPanelInsets, watchToolbarBottom } from './ui/view-insets';
import type { FrameMonitor } from './ui/monitor';
import { EmbedBridge, discoverParentOrigin } from './embed/bridge';
import { OriginPolicy, eventMessage } from './embed/protocol';
import { installEmbedOverlay } from './embed/overlay';
import { startBench } from './bench';
import type { Comparisons } from './compare/comparisons';
import { LabLineState } from './lab/lab-line';
import { installLabLauncher } from './lab/lab-launcher';
import { installTourLauncher } from './tours/tour-launcher';

declare global {
  interface Window {
    patina: PatinaApi;
    /** Inside an iframe: the postMessage bridge (its stats help hosts and tests see refusals). */
    patinaEmbed?: EmbedBridge;
  }
}

const DEFAULT_MODEL = 'teapot';
/** Phone-sized screens start with the panel collapsed. */
const PHONE_QUERY = '(max-width: 600px), (max-height: 500px)';

async function fetchModelList(): Promise<BundledModel[]> {
  try {
    const res = await fetch(new URL('models/index.json', document.baseURI));
    if (!res.ok) return [];
    return (await res.json()) as BundledModel[];
  } catch {
    return [];
  }
}

function setState(state: AppState): void {
  document.body.dataset.state = state;
}

function safeLocalStorage(): Storage | null {
  try {
    return window.localStorage;
  } catch {
    return null; // sandboxed iframe, storage disabled
  }
}

async function boot(): Promise<void> {
  const url = new URL(location.href);
  const page = readPageOptions(url.searchParams);
  const fromUrl = readUrl(url.searchParams);
  const stage = document.getElementById('stage')!;
  const canvas = document.getElementById('view') as HTMLCanvasElement;
  const toolbarEl = document.getElementById('toolbar')!;
  const panelRoot = document.getElementById('panel')!;
  const messages = new Messages(document.getElementById('messages')!, document.getElementById('progress')!);
  const store = new ParamStore();
  const models = await fetchModelList();
  const withUi = page.controls && !page.embed;
  document.body.classList.toggle('embed', page.embed);
  document.body.classList.toggle('no-controls', !page.controls);

  let session: Session | null = null;
  let monitor: FrameMonitor | null = null;
  let app: App;
  try {
    app = new App(canvas, store, {
      antialias: true,
      maxPixelRatio: 2,
      zoom: page.zoom,
      alpha: page.transparent,
      onState: (state, detail) => {
        setState(state);
        if (state === 'loading') messages.clear('error');
        if (state === 'error' && detail) messages.show('error', detail, 'load-error');
        if (state !== 'loading') messages.setProgress(null);
      },
      onProgress: (fraction, label) => messages.setProgress(fraction, label),
      // Small and out of the way: the model stays visible while its mask data is computed.
      onMaskProgress: (fraction, label) => {
        const el = document.getElementById('mask-status')!;
        el.hidden = fraction === null;
        if (fraction !== null) el.textContent = `${label} ${Math.round(fraction * 100)} %`;
      },
      onWarnings: (warnings) => {
        messages.clearGroup('model');
        for (const w of warnings) messages.show('warning', w, undefined, { group: 'model' });
      },
      onShaderError: (message) => {
        messages.clearGroup('shader');
        if (message) messages.show('error', `A shader failed to compile (the last picture that worked stays): ${message}`, undefined, { group: 'shader' });
      },
      onFrame: (cpuMs) => {
        monitor?.frame(cpuMs);
        session?.checkCamera();
      },
    });
  } catch (e) {
    setState('error');
    const text = e instanceof NoWebGL2Error ? e.message : `Patina could not start: ${e instanceof Error ? e.message : String(e)}`;
    showFatal(stage, text);
    toolbarEl.remove();
    panelRoot.remove();
    document.getElementById('timeline')?.remove();
    // An embedding page learns of it too (there is no API to answer requests without a view).
    const parentOrigin = window.parent !== window ? discoverParentOrigin() : null;
    if (parentOrigin && new OriginPolicy(parentOrigin, page.allowOrigins).accepts(parentOrigin)) {
      window.parent.postMessage(eventMessage('error', { message: text }), parentOrigin);
    }
    return;
  }
  if (page.transparent) document.documentElement.classList.add('transparent');

  // State from the link, before the first load (so the first frame already shows it).
  store.set(fromUrl.params);
  if (page.time !== null) {
    // t=<seconds> freezes the animation clock at that moment (shared links, tests).
    store.set({ play: false });
    app.setTime(page.time);
  }
  const s = new Session(app, store, models, DEFAULT_MODEL);
  session = s;
  s.setPreset(fromUrl.preset);
  for (const w of [...page.warnings, ...fromUrl.warnings]) messages.show('warning', w, undefined, { group: 'url' });
  // ?height=: compiled before the first load, so the first frame already shows it.
  const heightFromUrl = fromUrl.height === null ? null : s.setHeight(fromUrl.height).then((r) => {
    if (!r.ok) messages.show('warning', `The height function in the link does not compile (the built-in height is used): ${r.errors.map((e) => `line ${e.line}: ${e.message}`).join('; ')}`, undefined, { group: 'url' });
  });

  let toolbar: Toolbar | null = null;
  if (withUi) {
    toolbar = new Toolbar(
      s,
      {
        modelSelect: document.getElementById('model-select') as HTMLSelectElement,
        presetSelect: document.getElementById('preset-select') as HTMLSelectElement,
        openButton: document.getElementById('open-file') as HTMLButtonElement,
        fileInput: document.getElementById('file-input') as HTMLInputElement,
      },
      messages,
    );
    new LightingIndicator(
      store,
      { status: document.getElementById('lighting-status')!, button: document.getElementById('lighting-switch') as HTMLButtonElement },
      PARAMS,
    );
    new ViewLegend(store, document.getElementById('view-legend')!, PARAMS);
    const inspectButton = document.getElementById('inspect-toggle') as HTMLButtonElement;
    // The pixel inspector is a lazy chunk: loaded the first time the button is pressed.
    inspectButton.addEventListener('click', () => void import('./ui/inspector/inspector-ui').then((m) => m.toggleInspector(app, store, stage, canvas, inspectButton)));
    new Timeline(app, store, s, {
      root: document.getElementById('timeline')!,
      play: document.getElementById('timeline-play') as HTMLButtonElement,
      clip: document.getElementById('timeline-clip') as HTMLSelectElement,
      scrub: document.getElementById('timeline-scrub') as HTMLInputElement,
      time: document.getElementById('timeline-time') as HTMLOutputElement,
    });
    const actions = createActions(s, messages, document.getElementById('settings-input') as HTMLInputElement);
    let panelInsets: { update(): void } | null = null;
    const panel = new Panel(store, actions, {
      container: panelRoot,
      startClosed: window.matchMedia(PHONE_QUERY).matches,
      storage: safeLocalStorage(),
      onToggle: () => panelInsets?.update(),
    });
    monitor = panel.monitor;
    // Frame the model in the part of the canvas the panel leaves free (embeds and controls=0 keep the whole canvas).
    panelInsets = watchPanelInsets({ panel: panelRoot, canvas, toolbar: toolbarEl, isOpen: () => panel.open, onChange: (insets) => {
      app.setViewInsets(insets);
      // The timeline centres itself in the same free part (ui/style.css).
      document.documentElement.style.setProperty('--view-right', `${insets.right}px`);
    } });
    watchToolbarBottom(toolbarEl); // the panels on the left open under it
    installHideKey([toolbarEl, panelRoot, document.getElementById('timeline')!], canvas);
    installHeightEditorButton(document.getElementById('height-editor-button') as HTMLButtonElement, s);
    installLearnMenu(document.getElementById('learn-toggle') as HTMLButtonElement, document.getElementById('learn-menu')!);
    installDropZone(document.body, document.getElementById('drop-hint')!, (files) => void s.load(files).catch(() => {}));
  } else {
    toolbarEl.remove();
    panelRoot.remove();
    document.getElementById('timeline')?.remove();
    if (page.embed && page.controls) installEmbedOverlay(s, stage);
  }

  const requested = fromUrl.model ?? DEFAULT_MODEL;
  toolbar?.showModel(requested);
  const ready = s
    .load(requested)
    .catch(() => app.nextFrame()) // a bad ?model= still gives a first frame and an explanation
    .then(() => {
      // The first load frames the model (camera home); a camera from the link goes on top.
      if (fromUrl.camera) s.setCamera(fromUrl.camera);
      return heightFromUrl ?? undefined;
    });
  // The split view and sweep sheets arrive as a lazy chunk, on the first call or a link that asks for one.
  let comparisons: Promise<Comparisons> | null = null;
  const openComparisons = (): Promise<Comparisons> =>
    (comparisons ??= import('./compare/comparisons').then(({ Comparisons }) => new Comparisons(app, store, s, {
      stage,
      report: (message) => {
        messages.clearGroup('compare');
        if (message) messages.show('error', message, undefined, { group: 'compare' });
      },
    })));
  const labLine = new LabLineState();
  window.patina = createApi(app, store, s, ready, openComparisons, labLine);
  if (url.searchParams.has('compare') || url.searchParams.has('sweep')) void ready.then(async () => (await openComparisons()).openFromUrl(url.searchParams));
  if (withUi) {
    // The comparisons chooser (a lazy chunk): the toolbar's Compare button.
    const compareButton = document.getElementById('compare-open') as HTMLButtonElement;
    compareButton.addEventListener('click', () => void import('./compare/compare-chooser').then((m) => m.toggleCompareChooser({ button: compareButton, store, session: s, comparisons: openComparisons, container: document.body })));
    // The noise lab (a lazy chunk): the toolbar button, and ?lab=1.
    installLabLauncher(
      { app, session: s, line: labLine, button: document.getElementById('lab-toggle') as HTMLButtonElement, container: document.body },
      page.lab,
    );
    // Guided tours (a lazy chunk): the toolbar button, and ?tour=<chapter>&step=<n>.
    installTourLauncher(
      {
        session: s,
        button: document.getElementById('tour-open') as HTMLButtonElement,
        container: document.body,
        warn: (text) => messages.show('warning', text, undefined, { group: 'url' }),
      },
      url.searchParams,
      ready,
    );
  }
  if (!page.embed) void ready.then(() => startUrlSync(s));
  if (window.parent !== window) {
    const bridge = new EmbedBridge(s, page.allowOrigins);
    bridge.announce(ready);
    window.patinaEmbed = bridge;
  }
}

const bootUrl = new URL(location.href);
if (bootUrl.searchParams.get('bench') === '1') {
  startBench(bootUrl);
} else void boot();
