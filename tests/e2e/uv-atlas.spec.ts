// generateAtlas in the browser (src/export/uv-atlas/index.ts): xatlas' WebAssembly in its worker,
// driven over comlink, as the GLB export calls it. The page is the module alone
// (tests/e2e/uv-atlas-page), built here with Vite into test-results/, since nothing in the app
// imports the module until the export does. The atlas' geometry is tested in depth in Node
// (tests/unit/export/uv-atlas/atlas-core.test.ts); this checks the worker path: it loads lazily,
// answers with a sound atlas and progress, and an abort terminates it.

import { expect, test } from '@playwright/test';
import { join } from 'node:path';
import { build, preview, type PreviewServer } from 'vite';
import { repoRoot } from './gpu-eval';
import type { AtlasPage } from './uv-atlas-page/main';

let server: PreviewServer;
let url: string;

test.beforeAll(async () => {
  const config = {
    configFile: false as const,
    root: join(repoRoot, 'tests', 'e2e', 'uv-atlas-page'),
    base: './',
    logLevel: 'warn' as const,
    build: { outDir: join(repoRoot, 'test-results', 'uv-atlas-page'), emptyOutDir: true, target: 'es2022', assetsInlineLimit: 0 },
  };
  await build(config);
  server = await preview({ ...config, preview: { host: '127.0.0.1', port: 0, strictPort: false, open: false } });
  url = server.resolvedUrls!.local[0];
});

test.afterAll(() => server.close());

test('generateAtlas unwraps a cube and a 20k-triangle sphere in a worker, into one atlas', async ({ page }) => {
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(url);
  const workersBefore = page.workers().length;
  const r = await page.evaluate(async () => {
    const p = (window as unknown as { atlasPage: AtlasPage }).atlasPage;
    const { generateAtlas } = await p.load();
    const meshes = [p.cube(), p.sphere(100, 100)];
    const progress: [number, string][] = [];
    const atlas = await generateAtlas(meshes, { resolution: 1024, padding: 4, onProgress: (f, label) => progress.push([f, label]) });
    const uvs: number[] = [];
    const indices: number[] = [];
    let outside = 0;
    let moved = 0;
    atlas.meshes.forEach((m, i) => {
      const base = uvs.length / 2;
      for (const x of m.uvs) if (!(x >= 0 && x <= 1)) outside++;
      for (let k = 0; k < m.indices.length; k++) if (m.xref[m.indices[k]] !== meshes[i].indices[k]) moved++;
      uvs.push(...m.uvs);
      for (const j of m.indices) indices.push(base + j);
    });
    return {
      width: atlas.width,
      height: atlas.height,
      triangles: atlas.meshes.map((m) => m.indices.length / 3),
      outside,
      moved,
      overlap: p.uvOverlap(new Float32Array(uvs), new Uint32Array(indices), { gridSize: 1024 }).overlapFraction,
      progress: progress.map(([f]) => f),
      labels: [...new Set(progress.map(([, l]) => l))],
    };
  });
  expect(r.triangles).toEqual([12, 20000]);
  expect(r.width).toBeLessThanOrEqual(1024);
  expect(r.height).toBeLessThanOrEqual(1024);
  expect(r.outside).toBe(0);
  expect(r.moved).toBe(0);
  expect(r.overlap).toBeLessThan(0.001);
  expect(r.progress.length).toBeGreaterThan(3);
  expect(r.progress.at(-1)).toBeGreaterThan(0.9);
  expect(r.labels).toContain('Finding charts');
  expect(page.workers().length).toBe(workersBefore); // the worker is gone when the job is done
  expect(errors).toEqual([]);
});

test('aborting generateAtlas terminates its worker and rejects with an AbortError', async ({ page }) => {
  await page.goto(url);
  const started = page.waitForEvent('worker');
  const outcome = page.evaluate(async () => {
    const p = (window as unknown as { atlasPage: AtlasPage }).atlasPage;
    const { generateAtlas } = await p.load();
    const controller = new AbortController();
    const run = generateAtlas([p.sphere(100, 100)], {
      resolution: 1024,
      padding: 4,
      signal: controller.signal,
      // Abort once xatlas is at work (its first progress report), not before the worker exists.
      onProgress: () => controller.abort(),
    });
    try {
      await run;
      return 'resolved';
    } catch (e) {
      return (e as DOMException).name;
    }
  });
  const worker = await started;
  const closed = new Promise<void>((resolve) => worker.on('close', () => resolve()));
  expect(await outcome).toBe('AbortError');
  await closed;
  // An already aborted signal rejects at once, without a worker.
  const early = await page.evaluate(async () => {
    const p = (window as unknown as { atlasPage: AtlasPage }).atlasPage;
    const { generateAtlas } = await p.load();
    return generateAtlas([p.cube()], { resolution: 256, padding: 2, signal: AbortSignal.abort() }).then(() => 'resolved', (e: DOMException) => e.name);
  });
  expect(early).toBe('AbortError');
});
