// Placement masks through their debug views (0 black … 1 white, no tone mapping) at known
// cameras: a 12-triangle cube gets clean edges (the per-corner exact distances), a 16 × 16
// subdivided cube the same mask, the bowl's cavity is inside, not outside; the up mask follows
// the model's own orientation; the masks do not depend on the camera; a layer's amount follows
// its mask. The analysis itself (curvature, distances, welding): tests/unit/masks/.
import { expect, test, type Page } from '@playwright/test';
import type { PNG } from 'pngjs';
import { NodeIO } from '@gltf-transform/core';
import { join } from 'node:path';
import { boot, isObjectPixel, screenshotPng, waitIdle } from './util';
import { cubeDocument, glb } from './fixtures';
import { repoRoot } from './gpu-eval';
import { mat4, vec3, vec4 } from 'gl-matrix';
import { OrbitCamera } from '../../src/scene/camera';

test.use({ viewport: { width: 480, height: 360 } });

const SMOOTH = 'maskBreakup=0&maskContrast=1';

async function loadBytes(page: Page, name: string, bytes: Uint8Array | Buffer): Promise<void> {
  await page.evaluate(([n, b]) => window.patina.load([{ name: n as string, bytes: new Uint8Array(b as number[]) }]), [name, [...bytes]] as const);
  await waitIdle(page);
}

async function maskShot(page: Page, params: Record<string, unknown>): Promise<PNG> {
  await page.evaluate((p) => window.patina.set(p as never), params);
  await waitIdle(page);
  const info = await page.evaluate(() => window.patina.info());
  expect(info.lastError).toBeNull();
  expect(info.masks.state).toBe('ready');
  return screenshotPng(page);
}

/** Grey value 0..1 at (x, y). */
const grey = (png: PNG, x: number, y: number): number => png.data[(Math.round(y) * png.width + Math.round(x)) * 4 + 1] / 255;

/** Bounding box of the object's pixels. */
function box(png: PNG): { x0: number; x1: number; y0: number; y1: number } {
  const b = { x0: png.width, x1: -1, y0: png.height, y1: -1 };
  for (let y = 0; y < png.height; y++)
    for (let x = 0; x < png.width; x++)
      if (isObjectPixel(png.data, (y * png.width + x) * 4)) Object.assign(b, { x0: Math.min(b.x0, x), x1: Math.max(b.x1, x), y0: Math.min(b.y0, y), y1: Math.max(b.y1, y) });
  return b;
}

/** Fraction of the object's pixels above 0.5. */
function maskedShare(png: PNG): number {
  let n = 0;
  let on = 0;
  for (let i = 0; i < png.data.length; i += 4) {
    if (!isObjectPixel(png.data, i)) continue; // a black mask pixel (0) still differs from the background (13)
    n++;
    if (png.data[i + 1] > 127) on++;
  }
  return on / Math.max(1, n);
}

/** Edge-band and face-centre values of the cube's front face, seen head on. */
function cubeFace(png: PNG, widthInFace: number): { band: number; centre: number; side: number } {
  const b = box(png);
  const side = b.x1 - b.x0 + 1;
  const band = widthInFace * side;
  let worst = 1;
  // Samples inside the band along the four edges (clear of the 2 outermost pixels: the silhouette).
  for (let t = 0.2; t <= 0.8; t += 0.05) {
    for (const inset of [2, Math.max(2, band * 0.8)]) {
      worst = Math.min(worst, grey(png, b.x0 + inset, b.y0 + t * side), grey(png, b.x1 - inset, b.y0 + t * side));
      worst = Math.min(worst, grey(png, b.x0 + t * side, b.y0 + inset), grey(png, b.x0 + t * side, b.y1 - inset));
    }
  }
  return { band: worst, centre: grey(png, (b.x0 + b.x1) / 2, (b.y0 + b.y1) / 2), side };
}

test.describe('placement masks', () => {
  test('a 12-triangle cube has clean edges: within the wear width ≥ 0.9, face centres ≤ 0.05; 16×16 subdivided, the same', async ({ page }) => {
    // Head on (yaw 0, pitch 0): only the front face shows, an axis-aligned square.
    await boot(page, `${SMOOTH}&cam=0,0,3.2,0,0,0&light1On=0`);
    const w = 0.05; // maskEdgeWidth in units of R; R = √3/2 of the unit cube
    const widthInFace = w / (1 / (Math.sqrt(3) / 2)); // the face is 1/R wide in normalised units
    const shares: number[] = [];
    for (const n of [1, 16]) {
      await loadBytes(page, `cube-${n}.glb`, await glb(cubeDocument(n)));
      await page.evaluate(() => window.patina.camera({ yaw: 0, pitch: 0, distance: 3.2 }));
      const info = await page.evaluate(() => window.patina.info());
      const png = await maskShot(page, { debugView: 'mask-edge', maskEdgeWidth: w });
      const face = cubeFace(png, widthInFace);
      console.log(`cube ${n}×${n} (${info.triangles} triangles): band ≥ ${face.band.toFixed(3)}, centre ${face.centre.toFixed(3)}, face ${face.side} px`);
      expect(face.band, `${n}×${n}: within the wear width of an edge`).toBeGreaterThanOrEqual(0.9);
      expect(face.centre, `${n}×${n}: the face centre`).toBeLessThanOrEqual(0.05);
      shares.push(maskedShare(png));
    }
    console.log(`masked share of the face: ${shares.map((s) => s.toFixed(4)).join(' vs ')}`);
    expect(Math.abs(shares[0] - shares[1]), 'the subdivided cube gives the same mask').toBeLessThan(0.02);
  });

  test("the bowl's cavity mask is inside (> 0.3), not outside (≤ 0.1)", async ({ page }) => {
    await boot(page, `model=bowl&${SMOOTH}&debugView=mask-cavity&cam=0,60,3,0,0,0`);
    await waitIdle(page);
    const top = await maskShot(page, {});
    const b = box(top);
    // The inner wall seen from above: a ring around the centre of the bowl's opening.
    const cx = (b.x0 + b.x1) / 2, cy = (b.y0 + b.y1) / 2, rx = (b.x1 - b.x0) / 2, ry = (b.y1 - b.y0) / 2;
    let inside = 0, n = 0;
    for (let a = 0; a < 2 * Math.PI; a += Math.PI / 16)
      for (const f of [0.3, 0.5, 0.7]) {
        inside += grey(top, cx + f * rx * Math.cos(a), cy + f * ry * Math.sin(a));
        n++;
      }
    inside /= n;
    await page.evaluate(() => window.patina.camera({ yaw: 0, pitch: -30, distance: 3 }));
    const below = await maskShot(page, {});
    const bb = box(below);
    let outside = 0, m = 0;
    for (let y = bb.y0 + 3; y < bb.y1 - 3; y += 2)
      for (let x = bb.x0 + 3; x < bb.x1 - 3; x += 2)
        if (isObjectPixel(below.data, (y * below.width + x) * 4)) {
          outside += grey(below, x, y);
          m++;
        }
    outside /= m;
    console.log(`bowl cavity: inside ${inside.toFixed(3)}, outside ${outside.toFixed(3)}`);
    expect(inside).toBeGreaterThan(0.3);
    expect(outside).toBeLessThanOrEqual(0.1);
  });

  test("dust (the up mask) follows the model's own orientation: a bowl turned upside down in its file gets it on its base", async ({ page }) => {
    const io = new NodeIO();
    const doc = await io.read(join(repoRoot, 'public/models/bowl.glb')); // written by `npm run models` before the tests
    const upright = Buffer.from(await io.writeBinary(doc));
    for (const node of doc.getRoot().listScenes()[0].listChildren()) node.setRotation([1, 0, 0, 0]); // 180° about x
    const flipped = Buffer.from(await io.writeBinary(doc));
    await boot(page, `${SMOOTH}&debugView=mask-up`);
    const centreOf = async (bytes: Buffer): Promise<number> => {
      await loadBytes(page, 'bowl.glb', bytes);
      await page.evaluate(() => window.patina.camera({ yaw: 0, pitch: 60, distance: 3 })); // a load frames the new model: look from above after it
      const png = await maskShot(page, {});
      const b = box(png);
      return grey(png, (b.x0 + b.x1) / 2, (b.y0 + b.y1) / 2); // seen from above: the inner bottom, or the flipped base
    };
    const up = await centreOf(upright);
    const down = await centreOf(flipped);
    console.log(`up mask seen from above: upright bowl's inner bottom ${up.toFixed(3)}, flipped bowl's base ${down.toFixed(3)}`);
    expect(up, 'the inside bottom of the upright bowl faces up').toBeGreaterThan(0.8);
    expect(down, 'flipped, its base faces up and gets the dust').toBeGreaterThan(0.8);
    // Seen from below, the flipped bowl's inside faces down: no dust.
    await page.evaluate(() => window.patina.camera({ yaw: 0, pitch: -60, distance: 3 }));
    const below = await maskShot(page, {});
    const b = box(below);
    expect(grey(below, (b.x0 + b.x1) / 2, (b.y0 + b.y1) / 2), 'the flipped bowl’s inside faces down').toBeLessThan(0.1);
  });

  test('the masks do not depend on the camera: the same value at the same surface points from three cameras', async ({ page }) => {
    // The rounded cube's vertices in normalised model space, as the loader makes them.
    const doc = await new NodeIO().read(join(repoRoot, 'public/models/rounded-cube.glb'));
    const prim = doc.getRoot().listMeshes()[0].listPrimitives()[0];
    const pos = prim.getAttribute('POSITION')!.getArray()!;
    const nor = prim.getAttribute('NORMAL')!.getArray()!;
    const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
    for (let i = 0; i < pos.length; i += 3) for (let k = 0; k < 3; k++) [lo[k], hi[k]] = [Math.min(lo[k], pos[i + k]), Math.max(hi[k], pos[i + k])];
    const c = lo.map((l, k) => (l + hi[k]) / 2);
    let r = 0;
    for (let i = 0; i < pos.length; i += 3) r = Math.max(r, Math.hypot(pos[i] - c[0], pos[i + 1] - c[1], pos[i + 2] - c[2]));
    const cameras = [{ yaw: 25, pitch: 20, distance: 3 }, { yaw: 40, pitch: 30, distance: 4 }, { yaw: 55, pitch: 15, distance: 5 }];
    const eyes = cameras.map((cam) => new OrbitCamera(cam).eye());
    // Vertices every camera sees head-on enough (the cube is convex: facing means visible).
    const points: vec3[] = [];
    for (let i = 0; i < pos.length; i += 3) {
      const p = vec3.fromValues((pos[i] - c[0]) / r, (pos[i + 1] - c[1]) / r, (pos[i + 2] - c[2]) / r);
      const n = vec3.fromValues(nor[i], nor[i + 1], nor[i + 2]);
      if (eyes.every((e) => vec3.dot(n, vec3.normalize(vec3.create(), vec3.sub(vec3.create(), e, p))) > 0.3)) points.push(p);
    }
    // And points in the flat middle of the three faces they all see (+x, +y, +z): few vertices lie there.
    for (const k of [0, 1, 2])
      for (const [a, b] of [[0, 0], [0.15, 0], [0, 0.15], [-0.15, 0], [0, -0.15], [0.1, 0.1], [-0.1, -0.1]]) {
        const p = vec3.create();
        p[k] = (hi[k] - c[k]) / r;
        p[(k + 1) % 3] = a;
        p[(k + 2) % 3] = b;
        points.push(p);
      }
    expect(points.length, 'surface points seen by all three cameras').toBeGreaterThan(40);

    await boot(page, `controls=0&model=rounded-cube&${SMOOTH}&debugView=mask-edge`);
    const samples: number[][] = [];
    for (const cam of cameras) {
      await page.evaluate((p) => window.patina.camera(p), cam);
      const png = await maskShot(page, {});
      const orbit = new OrbitCamera(cam);
      const vp = mat4.multiply(mat4.create(), orbit.projection(png.width / png.height), orbit.view());
      samples.push(points.map((p) => {
        const q = vec4.transformMat4(vec4.create(), vec4.fromValues(p[0], p[1], p[2], 1), vp);
        return grey(png, ((q[0] / q[3]) * 0.5 + 0.5) * png.width - 0.5, (0.5 - (q[1] / q[3]) * 0.5) * png.height - 0.5);
      }));
    }
    const masked = samples[0].filter((v) => v > 0.5).length;
    const diffs = samples.slice(1).flatMap((s) => s.map((v, i) => Math.abs(v - samples[0][i]))).sort((a, b) => a - b);
    const median = diffs[Math.floor(diffs.length / 2)];
    const p90 = diffs[Math.floor(diffs.length * 0.9)];
    console.log(`${points.length} points (${masked} on the edge mask): |difference| median ${median.toFixed(3)}, 90th percentile ${p90.toFixed(3)}`);
    expect(masked, 'some points are on the fillets').toBeGreaterThan(5);
    expect(masked, 'some are on the flat faces').toBeLessThan(points.length - 5);
    expect(median).toBeLessThan(0.02);
    expect(p90, 'a point near a mask border may land a pixel off').toBeLessThan(0.15);
  });

  test("a layer's amount follows its mask: dirt on the edges leaves the faces clean, and everywhere brings it back", async ({ page }) => {
    await boot(page, `model=rounded-cube&materialOverride=1&albedo=ffffff&metallic=0&dirtOn=1&dirtColor=ff0000&dirtContrast=0&dirtBias=1&${SMOOTH}&cam=0,0,3.2,0,0,0&floor=0`);
    const redness = (png: PNG, x: number, y: number): number => {
      const i = (Math.round(y) * png.width + Math.round(x)) * 4;
      return png.data[i] - png.data[i + 1];
    };
    await page.evaluate(() => window.patina.set({ dirtMask: 'everywhere' }));
    await waitIdle(page);
    const all = await screenshotPng(page);
    await page.evaluate(() => window.patina.set({ dirtMask: 'edge' }));
    await waitIdle(page);
    const edges = await screenshotPng(page);
    const b = box(edges);
    const cx = (b.x0 + b.x1) / 2, cy = (b.y0 + b.y1) / 2;
    expect(redness(all, cx, cy), 'everywhere: the face is dirt red').toBeGreaterThan(100);
    expect(redness(edges, cx, cy), 'edges only: the face centre is clean').toBeLessThan(20);
    expect(redness(edges, b.x0 + 4, cy), 'edges only: the fillet is red').toBeGreaterThan(100);
    const mask = await maskShot(page, { debugView: 'mask-dirt' });
    await expect(page.locator('#view-legend'), 'a legend says how to read the view').toContainText('Final mask: dirt');
    await expect(page.locator('#view-legend')).toContainText('1 applies');
    await expect(page.locator('#mask-status'), 'the mask work is done: its status is gone').toBeHidden();
    expect(grey(mask, b.x0 + 4, cy), 'the final dirt mask is white on the fillet').toBeGreaterThan(0.9);
    expect(grey(mask, cx, cy)).toBeLessThan(0.05);
  });

  test('the height mask runs from the bottom (or the top) over its band; the up direction is a parameter', async ({ page }) => {
    await boot(page, `controls=0&model=sphere&${SMOOTH}&debugView=mask-height&maskHeightRange=0.3`);
    const column = async (params: Record<string, unknown>): Promise<{ top: number; middle: number; bottom: number }> => {
      const png = await maskShot(page, params);
      const b = box(png);
      const x = (b.x0 + b.x1) / 2;
      return { top: grey(png, x, b.y0 + 3), middle: grey(png, x, (b.y0 + b.y1) / 2), bottom: grey(png, x, b.y1 - 3) };
    };
    const fromBottom = await column({});
    expect(fromBottom.bottom, 'the bottom is in the band').toBeGreaterThan(0.8);
    expect(fromBottom.middle, 'the middle is above a band of 0.3 of the height').toBeLessThan(0.05);
    expect(fromBottom.top).toBeLessThan(0.05);
    const fromTop = await column({ maskHeightFrom: 'top' });
    expect(fromTop.top).toBeGreaterThan(0.8);
    expect(fromTop.bottom).toBeLessThan(0.05);
    // The up mask with the up direction turned over: the underside gets the dust.
    const up = await column({ debugView: 'mask-up' });
    const down = await column({ debugView: 'mask-up', maskUp: [0, -1, 0] });
    expect(up.top).toBeGreaterThan(0.9);
    expect(up.bottom).toBeLessThan(0.05);
    expect(down.bottom).toBeGreaterThan(0.9);
    expect(down.top).toBeLessThan(0.05);
  });

  test('break-up makes a mask border ragged; 0 leaves it smooth', async ({ page }) => {
    await boot(page, `controls=0&model=rounded-cube&debugView=mask-edge&maskContrast=2&cam=0,0,3.2,0,0,0&floor=0`);
    /** Mean absolute difference between vertically neighbouring pixels inside the object: how ragged the mask is. */
    const roughness = (png: PNG): number => {
      let sum = 0, n = 0;
      for (let y = 1; y < png.height; y++)
        for (let x = 0; x < png.width; x++) {
          const i = (y * png.width + x) * 4, j = i - png.width * 4;
          if (!isObjectPixel(png.data, i) || !isObjectPixel(png.data, j)) continue;
          sum += Math.abs(png.data[i + 1] - png.data[j + 1]);
          n++;
        }
      return sum / Math.max(1, n);
    };
    const smooth = roughness(await maskShot(page, { maskBreakup: 0 }));
    const ragged = roughness(await maskShot(page, { maskBreakup: 2 }));
    console.log(`edge mask, mean |vertical step| (0–255): break-up 0 → ${smooth.toFixed(2)}, 2 → ${ragged.toFixed(2)}`);
    expect(ragged).toBeGreaterThan(smooth * 1.5);
  });
});
