// The worn GLB (patina.exportGlb) opened by three.js' GLTFLoader — the loader most web viewers use
// — without a warning or an error, with its baked maps on the UV set the export chose, and drawn
// with the bake visible: the exported sphere's picture differs from the same sphere untextured.
// three.js comes from ../shared/bench's dependency cache (tests/interop/setup.ts), not from Patina's.

import { expect, test, type Page } from '@playwright/test';
import { readFileSync, existsSync } from 'node:fs';
import { join, normalize } from 'node:path';
import { boot, collectErrors, waitIdle } from '../e2e/util';

const THREE_ORIGIN = 'http://three.test';
const THREE_BUILD = process.env.PATINA_THREE_BUILD ?? '';
const THREE_JSM = join(THREE_BUILD, '..', 'examples', 'jsm');

async function exportBytes(page: Page, size: number): Promise<number[]> {
  return page.evaluate(async (s) => [...new Uint8Array(await (await window.patina.exportGlb({ size: s })).arrayBuffer())], size);
}

/** three.js' module build and its examples/jsm (GLTFLoader and what it imports), the GLB and a harness page. */
async function serveSite(page: Page, glb: Buffer): Promise<void> {
  await page.route(`${THREE_ORIGIN}/**`, (route) => {
    const path = new URL(route.request().url()).pathname;
    if (path === '/worn.glb') return route.fulfill({ body: glb, contentType: 'model/gltf-binary' });
    if (path === '/harness.html') return route.fulfill({ body: HTML, contentType: 'text/html' });
    if (path === '/harness.js') return route.fulfill({ body: HARNESS, contentType: 'text/javascript' });
    const file = path.startsWith('/jsm/') ? normalize(join(THREE_JSM, path.slice(5))) : normalize(join(THREE_BUILD, path.slice(1)));
    if (!file.startsWith(normalize(join(THREE_BUILD, '..'))) || !existsSync(file)) return route.fulfill({ status: 404, body: `${path}: not here` });
    return route.fulfill({ body: readFileSync(file, 'utf8'), contentType: 'text/javascript' });
  });
}

const HTML = `<!doctype html><html><body style="margin:0"><script type="importmap">{"imports":{"three":"./three.module.js","three/addons/":"./jsm/"}}</script><script type="module" src="./harness.js"></script></body></html>`;

const HARNESS = `
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
const warnings = [];
for (const level of ['warn', 'error']) {
  const original = console[level];
  console[level] = (...args) => { warnings.push(level + ': ' + args.map(String).join(' ')); original.apply(console, args); };
}
const gltf = await new GLTFLoader().loadAsync('./worn.glb');
const meshes = [];
gltf.scene.traverse((o) => { if (o.isMesh) meshes.push(o); });
const m = meshes[0].material;
const maps = { map: m.map?.channel, normalMap: m.normalMap?.channel, roughnessMap: m.roughnessMap?.channel, metalnessMap: m.metalnessMap?.channel, aoMap: m.aoMap?.channel };
const attributes = Object.keys(meshes[0].geometry.attributes).sort();
const renderer = new THREE.WebGLRenderer({ antialias: false, preserveDrawingBuffer: true });
renderer.setSize(160, 160, false);
document.body.append(renderer.domElement);
const scene = new THREE.Scene();
scene.add(new THREE.HemisphereLight(0xffffff, 0x303030, 1.5));
const sun = new THREE.DirectionalLight(0xffffff, 2);
sun.position.set(2, 3, 4);
scene.add(sun, gltf.scene);
const box = new THREE.Box3().setFromObject(gltf.scene);
const centre = box.getCenter(new THREE.Vector3());
const radius = box.getSize(new THREE.Vector3()).length() / 2;
const camera = new THREE.PerspectiveCamera(35, 1, radius / 100, radius * 100);
camera.position.copy(centre).add(new THREE.Vector3(0, 0, radius * 3.4));
camera.lookAt(centre);
const gl = renderer.getContext();
const picture = () => {
  renderer.render(scene, camera);
  const pixels = new Uint8Array(160 * 160 * 4);
  gl.readPixels(0, 0, 160, 160, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
  return Array.from(pixels);
};
const baked = picture();
for (const mesh of meshes) mesh.material = new THREE.MeshStandardMaterial({ color: 0xffffff, roughness: 0.5, metalness: 0 });
const plain = picture();
window.__result = { warnings, meshes: meshes.length, names: meshes.map((o) => o.name), maps, attributes, baked, plain, revision: THREE.REVISION };
`;

for (const { preset, channel } of [
  { preset: 'fig18d', channel: 0 }, // the sphere keeps its UVs
  { preset: 'dusty-vase', channel: 1 }, // the vase's overlapping UVs: an atlas as TEXCOORD_1
]) {
  test(`GLTFLoader opens the worn GLB of ${preset} without warnings, maps on UV set ${channel}`, async ({ page: app, browser }) => {
    await boot(app, `preset=${preset}`);
    await waitIdle(app);
    const glb = Buffer.from(await exportBytes(app, 512));
    const three = await browser.newPage();
    const errors = collectErrors(three);
    await serveSite(three, glb);
    await three.goto(`${THREE_ORIGIN}/harness.html`);
    const r = await three.waitForFunction(() => (window as any).__result, undefined, { timeout: 60_000 }).then((h) => h.jsonValue());
    console.log(`three.js r${r.revision}: ${r.meshes} mesh(es) ${r.names.join(', ')}; maps on channels ${JSON.stringify(r.maps)}; attributes ${r.attributes.join(' ')}`);
    expect(r.warnings).toEqual([]);
    expect(errors).toEqual([]);
    expect(r.maps).toEqual({ map: channel, normalMap: channel, roughnessMap: channel, metalnessMap: channel, aoMap: channel });
    expect(r.attributes).toContain('tangent');
    expect(r.attributes).toContain(channel === 0 ? 'uv' : 'uv1');
    let object = 0;
    let differs = 0;
    for (let i = 0; i < r.baked.length; i += 4) {
      const isObject = r.plain[i] + r.plain[i + 1] + r.plain[i + 2] > 0;
      if (!isObject) continue;
      object++;
      if (Math.max(...[0, 1, 2].map((c) => Math.abs(r.baked[i + c] - r.plain[i + c]))) > 8) differs++;
    }
    expect(object).toBeGreaterThan(1000);
    expect(differs / object).toBeGreaterThan(0.2);
  });
}
