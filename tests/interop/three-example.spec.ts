// The README's three.js example (`npm run test:interop`, run by .ci/run when ../shared/bench exists):
// its onBeforeCompile code is read out of README.md and run on a MeshStandardMaterial sphere with
// the exported chunk, and its usage block runs as written. three.js is not Patina's dependency (the
// renderer is its own): its module build comes from the benchmark harness's dependency cache, where
// ../shared/bench installs the three.js it compares Patina with (tests/interop/setup.ts finds it).

import { expect, test, type Page } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import type { Params } from '../../src/params/schema';
import { boot, collectErrors, waitIdle } from '../e2e/util';
import { repoRoot } from '../e2e/gpu-eval';

/** The exported chunk of the boot's parameters with `changes` on top. */
async function setLook(page: Page, base: Readonly<Params>, changes: Partial<Params>): Promise<string> {
  const result = await page.evaluate((p) => window.patina.set(p), { ...base, ...changes });
  expect(result.errors).toEqual([]);
  await waitIdle(page);
  return page.evaluate(() => window.patina.exportShader());
}

/** The README's code block after `<!-- three-example: name -->`. */
function readmeBlock(name: string): string {
  const readme = readFileSync(join(repoRoot, 'README.md'), 'utf8');
  const m = new RegExp(`<!-- three-example: ${name} -->\\s*\`\`\`js\\n([\\s\\S]*?)\\n\`\`\``).exec(readme);
  if (!m) throw new Error(`README.md has no three-example block "${name}"`);
  return m[1];
}

const THREE_ORIGIN = 'http://three.test';
/** three's module build (set by tests/interop/setup.ts). */
const THREE_BUILD = process.env.PATINA_THREE_BUILD ?? '';

/** Serves a small site on THREE_ORIGIN: three.js' module build, the README blocks, the chunk and `pages`. */
async function serveThreeSite(page: Page, chunk: string, files: Record<string, string>): Promise<void> {
  const site: Record<string, [string, string]> = {
    '/three.module.js': [readFileSync(join(THREE_BUILD, 'three.module.js'), 'utf8'), 'text/javascript'],
    '/three.core.js': [readFileSync(join(THREE_BUILD, 'three.core.js'), 'utf8'), 'text/javascript'],
    '/patina-three.js': [readmeBlock('patina-three.js'), 'text/javascript'],
    '/patina-sphere.glsl': [chunk, 'text/plain'],
    ...Object.fromEntries(Object.entries(files).map(([path, text]) => [path, [text, path.endsWith('.html') ? 'text/html' : 'text/javascript']])),
  };
  await page.route(`${THREE_ORIGIN}/**`, (route) => {
    const path = new URL(route.request().url()).pathname;
    const file = site[path];
    return file ? route.fulfill({ body: file[0], contentType: file[1] }) : route.fulfill({ status: 404, body: `${path}: not here` });
  });
}

const htmlFor = (script: string): string =>
  `<!doctype html><html><body style="margin:0"><script type="importmap">{"imports":{"three":"./three.module.js"}}</script><script type="module" src="${script}"></script></body></html>`;

/** Runs the README's withPatina on a sphere beside the same material without it; reports what three.js compiled. */
const HARNESS = `
import * as THREE from 'three';
import { patinaBounds, withPatina } from './patina-three.js';

const chunk = await (await fetch('./patina-sphere.glsl')).text();
const renderer = new THREE.WebGLRenderer({ antialias: false, preserveDrawingBuffer: true });
renderer.setSize(160, 160, false);
document.body.append(renderer.domElement);
const shaderErrors = [];
renderer.debug.onShaderError = (gl, program, vertexShader, fragmentShader) => {
  shaderErrors.push([gl.getProgramInfoLog(program), gl.getShaderInfoLog(vertexShader), gl.getShaderInfoLog(fragmentShader)].join('\\n'));
};
const scene = new THREE.Scene();
scene.add(new THREE.HemisphereLight(0xffffff, 0x303030, 1.5));
const sun = new THREE.DirectionalLight(0xffffff, 2);
sun.position.set(2, 3, 4);
scene.add(sun);
const camera = new THREE.PerspectiveCamera(35, 1, 0.1, 100);
camera.position.set(0, 0, 4);
const geometry = new THREE.SphereGeometry(1, 96, 48);
const bounds = patinaBounds(geometry);
const plain = new THREE.MeshStandardMaterial({ color: 0xb8b8b8, roughness: 0.45, metalness: 0.1 });
const patched = withPatina(plain.clone(), chunk, bounds);
const mesh = new THREE.Mesh(geometry, plain);
scene.add(mesh);
const gl = renderer.getContext();
const picture = (material) => {
  mesh.material = material;
  renderer.render(scene, camera);
  const pixels = new Uint8Array(160 * 160 * 4);
  gl.readPixels(0, 0, 160, 160, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
  return Array.from(pixels);
};
const before = picture(plain);
const after = picture(patched);
const programs = renderer.info.programs.map((p) => ({
  linked: gl.getProgramParameter(p.program, gl.LINK_STATUS),
  patina: gl.getAttachedShaders(p.program).some((s) => gl.getShaderSource(s).includes('patinaSurface(vPatinaPosition')),
}));
window.__result = { shaderErrors, programs, before, after, bounds: { center: bounds.center.toArray(), radius: bounds.radius }, revision: THREE.REVISION };
`;

test("the README's three.js example compiles and changes the picture", async ({ page: app, browser }) => {
  await boot(app, 'model=sphere');
  const base = await app.evaluate(() => window.patina.get());
  const chunk = await setLook(app, base, { dirtOn: true, dirtAmount: 0.9, roughnessNoiseOn: true, bumpOn: true, bumpStrength: 0.2, reliefOn: true });
  expect(chunk).toContain('void patinaSurface(vec3 p, inout vec3 albedo');

  const three = await browser.newPage();
  const errors = collectErrors(three);
  await serveThreeSite(three, chunk, { '/harness.html': htmlFor('./harness.js'), '/harness.js': HARNESS });
  await three.goto(`${THREE_ORIGIN}/harness.html`);
  const result = await three.waitForFunction(() => (window as any).__result, undefined, { timeout: 60_000 }).then((h) => h.jsonValue());
  console.log(`three.js r${result.revision}: ${result.programs.length} programs, ${result.programs.filter((p: any) => p.patina).length} with the chunk`);
  expect(result.shaderErrors).toEqual([]);
  expect(errors).toEqual([]);
  expect(result.programs.length).toBe(2); // the plain and the patched MeshStandardMaterial
  expect(result.programs.every((p: any) => p.linked)).toBe(true);
  expect(result.programs.filter((p: any) => p.patina)).toHaveLength(1);
  expect(result.bounds.radius).toBeCloseTo(1, 5);

  // The patch changes the sphere, not the background.
  let sphere = 0;
  let changed = 0;
  let backgroundChanged = 0;
  for (let i = 0; i < result.before.length; i += 4) {
    const diff = Math.max(...[0, 1, 2].map((c) => Math.abs(result.before[i + c] - result.after[i + c])));
    const isSphere = result.before[i] + result.before[i + 1] + result.before[i + 2] > 0;
    if (isSphere) sphere++;
    if (isSphere && diff > 8) changed++;
    if (!isSphere && diff > 0) backgroundChanged++;
  }
  console.log(`three.js sphere: ${sphere} pixels, ${changed} changed by more than 8 levels with the patch`);
  expect(sphere).toBeGreaterThan(5000);
  expect(changed / sphere).toBeGreaterThan(0.3);
  expect(backgroundChanged).toBe(0);

  // The usage block, as written in the README, on its own page.
  const usage = await browser.newPage();
  const usageErrors = collectErrors(usage);
  await usage.addInitScript(() => {
    const links: boolean[] = [];
    (window as any).__links = links;
    const link = WebGL2RenderingContext.prototype.linkProgram;
    WebGL2RenderingContext.prototype.linkProgram = function (this: WebGL2RenderingContext, p: WebGLProgram) {
      link.call(this, p);
      links.push(this.getProgramParameter(p, this.LINK_STATUS) as boolean);
    };
  });
  await serveThreeSite(usage, chunk, { '/usage.html': htmlFor('./usage.js'), '/usage.js': readmeBlock('usage') });
  await usage.goto(`${THREE_ORIGIN}/usage.html`);
  await expect.poll(() => usage.evaluate(() => ((window as any).__links as boolean[]).length)).toBeGreaterThan(0);
  await expect.poll(() => usage.evaluate(() => document.querySelector('canvas') !== null)).toBe(true);
  expect(await usage.evaluate(() => (window as any).__links)).toEqual([true]);
  expect(usageErrors).toEqual([]);
  await three.close();
  await usage.close();
});
