// Benchmark mode (?bench=1), the contract of ../shared/bench/CONTRACT.md: fixed scene, camera,
// lights and preset, no UI, and window.bench = { ready, renderFrames, info }.

import { App } from './app';
import { ParamStore } from './params/store';
import { benchPresetParams, benchPresetDefines, type BenchPreset } from './bench-presets';

interface BenchApi {
  ready: Promise<void>;
  renderFrames(n: number): number;
  info(): object;
}

declare global {
  interface Window {
    bench: BenchApi;
  }
}

export function startBench(url: URL): void {
  const w = Number(url.searchParams.get('w') ?? 960);
  const h = Number(url.searchParams.get('h') ?? 540);
  const preset = (url.searchParams.get('preset') ?? 'pbr') as BenchPreset;
  const model = url.searchParams.get('model') ?? 'models/sphere.glb';
  document.body.className = 'bench';
  document.getElementById('toolbar')?.remove();
  const canvas = document.getElementById('view') as HTMLCanvasElement;
  Object.assign(canvas.style, { position: 'fixed', left: '0', top: '0', width: `${w}px`, height: `${h}px` });

  let app: App | null = null;
  const pixel = new Uint8Array(4);
  const ready = (async () => {
    const store = new ParamStore();
    const checked = store.set(benchPresetParams(preset));
    if (checked.errors.length) throw new Error(`bench preset ${preset}: ${checked.errors.join('; ')}`);
    app = new App(canvas, store, {
      antialias: false,
      maxPixelRatio: 1,
      zoom: false,
      fixedSize: { width: w, height: h },
      extraDefines: benchPresetDefines(preset),
    });
    await app.load(model);
    app.drawNow(); // asks for the mask data the preset draws (masks): wait until it is there
    while (app.info().pending) await new Promise((resolve) => setTimeout(resolve, 20));
    app.drawNow();
    app.gl.readPixels(0, 0, 1, 1, app.gl.RGBA, app.gl.UNSIGNED_BYTE, pixel);
  })();

  window.bench = {
    ready,
    renderFrames(n: number): number {
      if (!app) throw new Error('bench not ready');
      const gl = app.gl;
      const t0 = performance.now();
      for (let i = 0; i < n; i++) {
        app.time += 1 / 60; // CONTRACT.md §3: frame k has t = k/60 (only the water preset moves)
        app.drawNow();
        gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
      }
      return (performance.now() - t0) / n;
    },
    info() {
      return app ? { ...app.info(), preset } : { preset };
    },
  };
}
