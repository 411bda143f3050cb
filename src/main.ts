// Boot: read the URL, build the store and the app, wire the UI, expose window.patina, and
// show any fatal problem (no WebGL2) in the page instead of the canvas.

import { App, type AppState } from './app';
import { createApi, type BundledModel, type PatinaApi } from './api';
import { ParamStore } from './params/store';
import { NoWebGL2Error } from './gl/context';
import { Messages, showFatal } from './ui/messages';
import { installDropZone } from './ui/drop-zone';
import { Panel } from './ui/panel';
import { filesFromFileList } from './gltf/load';
import { startBench } from './bench';

declare global {
  interface Window {
    patina: PatinaApi;
  }
}

const DEFAULT_MODEL = 'teapot';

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

async function boot(): Promise<void> {
  const url = new URL(location.href);
  const stage = document.getElementById('stage')!;
  const canvas = document.getElementById('view') as HTMLCanvasElement;
  const messages = new Messages(document.getElementById('messages')!, document.getElementById('progress')!);
  const store = new ParamStore();
  const models = await fetchModelList();
  const resolveModel = (idOrUrl: string): string => models.find((m) => m.id === idOrUrl)?.url ?? idOrUrl;

  let app: App;
  try {
    app = new App(canvas, store, {
      antialias: true,
      maxPixelRatio: 2,
      zoom: url.searchParams.get('zoom') !== '0',
      onState: (state, detail) => {
        setState(state);
        if (state === 'loading') messages.clear('error');
        if (state === 'error' && detail) messages.show('error', detail, 'load-error');
        if (state !== 'loading') messages.setProgress(null);
      },
      onProgress: (fraction, label) => messages.setProgress(fraction, label),
      onWarnings: (warnings) => {
        messages.clear('warning');
        for (const w of warnings) messages.show('warning', w);
      },
    });
  } catch (e) {
    setState('error');
    const text = e instanceof NoWebGL2Error ? e.message : `Patina could not start: ${e instanceof Error ? e.message : String(e)}`;
    showFatal(stage, text);
    document.getElementById('toolbar')?.remove();
    return;
  }

  // Model picker and file button.
  const select = document.getElementById('model-select') as HTMLSelectElement;
  for (const m of models) select.add(new Option(m.label, m.id));
  const requested = url.searchParams.get('model') ?? DEFAULT_MODEL;
  if (models.some((m) => m.id === requested)) select.value = requested;
  else select.add(new Option('(from URL)', ''), 0), (select.value = '');
  select.addEventListener('change', () => void app.load(resolveModel(select.value)).catch(() => {}));
  const fileInput = document.getElementById('file-input') as HTMLInputElement;
  document.getElementById('open-file')!.addEventListener('click', () => fileInput.click());
  fileInput.addEventListener('change', async () => {
    if (!fileInput.files?.length) return;
    const files = await filesFromFileList([...fileInput.files]);
    fileInput.value = '';
    await app.load(files).catch(() => {});
  });
  installDropZone(document.body, document.getElementById('drop-hint')!, (files) => void app.load(files).catch(() => {}));

  if (url.searchParams.get('controls') !== '0') new Panel(store);

  const ready = app
    .load(resolveModel(requested))
    .catch(() => app.nextFrame()) // a bad ?model= still gives a first frame and an explanation
    .then(() => undefined);
  window.patina = createApi(app, store, models, ready, resolveModel);
}

const bootUrl = new URL(location.href);
if (bootUrl.searchParams.get('bench') === '1') {
  startBench(bootUrl);
} else void boot();
