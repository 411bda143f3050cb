import { test, expect, type Page } from '@playwright/test';
import type { Document, Node } from '@gltf-transform/core';
import type { PNG } from 'pngjs';
import { boot, coverage, diffFraction, loseAndRestoreContext, objectDiff, screenshotPng, waitIdle } from './util';
import { PNG as PNGImage } from 'pngjs';
import { cubeDocument, glb, quadDocument } from './fixtures';
import {
  animatedBoxDocument,
  manyJointsDocument,
  manyTargetsDocument,
  pointsLinesDocument,
  skinnedTubeDocument,
} from './anim-fixtures';

// Points and lines, glTF animation (node TRS, morph weights), skins and morph targets, and the
// noise that stays on a moving surface. The GPU's deformation is checked against the CPU's
// bake of the same pose (a file whose animation holds the rest pose normalises exactly like the
// same file without it), and the vertex stage against the CPU mirror (patina.locateVertex).

async function loadDocument(page: Page, doc: Document, name: string): Promise<void> {
  const b64 = (await glb(doc)).toString('base64');
  await page.evaluate(
    async ([n, data]) => {
      const bin = atob(data);
      const bytes = new Uint8Array(bin.length);
      for (let i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
      await window.patina.load([{ name: n, bytes }]);
    },
    [name, b64] as const,
  );
}

/** Freezes the clock at t (pauses) and returns the picture drawn then. */
async function shotAt(page: Page, t: number): Promise<PNG> {
  await page.evaluate((s) => window.patina.time(s), t);
  await waitIdle(page);
  return screenshotPng(page);
}

/** Adds an animation with one LINEAR key per second on `path` of `node`, the values given per key. */
function keyAnimation(doc: Document, node: Node, path: 'weights' | 'rotation' | 'scale', keys: number[][]): void {
  const buffer = doc.getRoot().listBuffers()[0];
  const input = doc.createAccessor().setType('SCALAR').setBuffer(buffer).setArray(Float32Array.from(keys, (_, i) => i));
  const type = path === 'rotation' ? 'VEC4' : path === 'scale' ? 'VEC3' : 'SCALAR';
  const output = doc.createAccessor().setType(type).setBuffer(buffer).setArray(new Float32Array(keys.flat()));
  const sampler = doc.createAnimationSampler().setInput(input).setOutput(output).setInterpolation('LINEAR');
  const channel = doc.createAnimationChannel().setTargetNode(node).setTargetPath(path).setSampler(sampler);
  doc.createAnimation(path).addSampler(sampler).addChannel(channel);
}

/** An animation whose two keys hold `values`: the model's rest pose, played on the GPU. */
function holdAnimation(doc: Document, node: Node, path: 'weights' | 'rotation', values: number[]): void {
  keyAnimation(doc, node, path, [values, values]);
}

function dropAnimations(doc: Document): Document {
  for (const a of doc.getRoot().listAnimations()) a.dispose();
  return doc;
}

/** The unit cube with one morph target that raises its upper half by 1 (a box twice as tall at weight 1). */
function stretchedCubeDocument(): Document {
  const doc = cubeDocument(1);
  const prim = doc.getRoot().listMeshes()[0].listPrimitives()[0];
  const p = prim.getAttribute('POSITION')!.getArray()!;
  const delta = Float32Array.from({ length: p.length }, (_, i) => (i % 3 === 1 && p[i] > 0 ? 1 : 0));
  const buffer = doc.getRoot().listBuffers()[0];
  prim.addTarget(doc.createPrimitiveTarget('stretch').setAttribute('POSITION', doc.createAccessor().setType('VEC3').setBuffer(buffer).setArray(delta)));
  doc.getRoot().listMeshes()[0].setWeights([0]);
  return doc;
}

/** The mean grey of the 3 × 3 pixels around (x, y). */
function greyAt(png: PNG, x: number, y: number): number {
  let sum = 0;
  for (let dy = -1; dy <= 1; dy++)
    for (let dx = -1; dx <= 1; dx++) sum += png.data[((Math.round(y) + dy) * png.width + Math.round(x) + dx) * 4];
  return sum / 9;
}

test.describe('points and lines', () => {
  test('are drawn beside the triangles, in their materials and vertex colours', async ({ page }) => {
    await boot(page);
    await loadDocument(page, pointsLinesDocument({ withTriangles: true }), 'mixed.glb');
    const info = await page.evaluate(() => window.patina.info());
    expect(info.lineSets).toBe(4);
    expect(info.triangles).toBe(2);
    const withLines = await screenshotPng(page);
    // The same file with its points and lines made fully transparent (same extent, same framing).
    const doc = pointsLinesDocument({ withTriangles: true });
    for (const p of doc.getRoot().listMeshes()[0].listPrimitives()) {
      if (p.getMode() !== 4) p.setMaterial(doc.createMaterial('hidden').setAlphaMode('BLEND').setBaseColorFactor([1, 1, 1, 0]));
    }
    await loadDocument(page, doc, 'hidden-lines.glb');
    const hidden = await screenshotPng(page);
    // The lines and points add pixels of their own colours (over the quad and beside it).
    expect(diffFraction(withLines, hidden) * withLines.width * withLines.height).toBeGreaterThan(150);
    expect(coverage(withLines)).toBeGreaterThan(coverage(hidden));
  });

  test('line sets follow their alpha mode: opaque ignores alpha, blended ones cut no holes in the floor', async ({ page }) => {
    await boot(page, 'floor=1');
    const shot = async (mode: 'OPAQUE' | 'BLEND' | 'MASK', alpha: number) => {
      const doc = pointsLinesDocument({ withTriangles: true });
      for (const p of doc.getRoot().listMeshes()[0].listPrimitives()) {
        if (p.getMode() !== 4) p.setMaterial(doc.createMaterial(mode).setAlphaMode(mode).setBaseColorFactor([1, 0.2, 0.1, alpha]));
      }
      await loadDocument(page, doc, `lines-${mode}.glb`);
      return screenshotPng(page);
    };
    const opaqueSolid = await shot('OPAQUE', 1);
    // OPAQUE ignores alpha: an alpha of 0 draws the same lines.
    expect(diffFraction(await shot('OPAQUE', 0), opaqueSolid, 0)).toBe(0);
    // A fully transparent blended line and one a mask discards leave the same picture: nothing,
    // not even a hole in the floor behind them.
    const masked = await shot('MASK', 0);
    expect(diffFraction(await shot('BLEND', 0), masked, 0)).toBe(0);
    expect(diffFraction(opaqueSolid, masked) * masked.width * masked.height).toBeGreaterThan(150);
  });

  test('a file of points and lines only is shown, and the page says the layers need triangles', async ({ page }) => {
    await boot(page, 'dirtOn=1');
    await loadDocument(page, pointsLinesDocument(), 'lines.glb');
    await expect(page.locator('body')).toHaveAttribute('data-state', 'ready');
    await expect(page.locator('.message.warning .message-text').filter({ hasText: 'only points and lines' })).toBeVisible();
    const png = await screenshotPng(page);
    expect(coverage(png)).toBeGreaterThan(0.002);
    // The points carry vertex colours: some object pixel is far from grey.
    let coloured = 0;
    for (let i = 0; i < png.data.length; i += 4) {
      const [r, g, b] = [png.data[i], png.data[i + 1], png.data[i + 2]];
      if (Math.max(r, g, b) - Math.min(r, g, b) > 60) coloured++;
    }
    expect(coloured).toBeGreaterThan(0);
  });
});

test.describe('animation', () => {
  test('two times give two pictures, the same time twice the same picture; STEP holds its key', async ({ page }) => {
    await boot(page);
    await loadDocument(page, animatedBoxDocument('LINEAR'), 'box.glb');
    const info = await page.evaluate(() => window.patina.info().animation);
    expect(info?.clips.map((c) => c.name)).toEqual(['spin-and-slide', 'bounce']);
    expect(info?.clips[0].duration).toBe(2);
    const a = await shotAt(page, 0.5);
    const b = await shotAt(page, 1.5);
    expect(diffFraction(a, b)).toBeGreaterThan(0.01);
    const again = await shotAt(page, 0.5);
    expect(diffFraction(a, again, 0)).toBe(0);
    // A lost and restored context poses the rebuilt model the same way.
    await loseAndRestoreContext(page);
    expect(diffFraction(a, await shotAt(page, 0.5), 0)).toBe(0);

    // STEP: the key at t = 0 holds until t = 1 (a quarter turn, which leaves the uniform cube's
    // picture alike, so its corner is followed instead).
    await loadDocument(page, animatedBoxDocument('STEP'), 'step.glb');
    const corner = async (t: number) => {
      await page.evaluate((s) => window.patina.time(s), t);
      return page.evaluate(() => window.patina.locateVertex(0, 0)!.position);
    };
    const [k0, held, k1] = [await corner(0.2), await corner(0.9), await corner(1.1)];
    expect(held).toEqual(k0);
    expect(Math.hypot(k1[0] - k0[0], k1[2] - k0[2])).toBeGreaterThan(0.2);
    await page.evaluate(() => window.patina.set({ animationClip: 1 })); // bounce, LINEAR
    expect(diffFraction(await shotAt(page, 0.1), await shotAt(page, 0.5))).toBeGreaterThan(0.01);

    await page.evaluate(() => window.patina.set({ animationClip: 0 }));
    await loadDocument(page, animatedBoxDocument('CUBICSPLINE'), 'cubic.glb');
    expect(diffFraction(await shotAt(page, 0.5), await shotAt(page, 1.5))).toBeGreaterThan(0.01);
  });

  test('the timeline picks a clip, scrubs, and plays only while there is something to play', async ({ page }) => {
    await boot(page);
    await loadDocument(page, animatedBoxDocument('LINEAR'), 'box.glb');
    const timeline = page.locator('#timeline');
    await expect(timeline).toBeVisible();
    await expect(page.locator('#timeline-clip option')).toHaveText(['spin-and-slide (2.00 s)', 'bounce (1.00 s)', 'Rest pose']);
    await page.locator('#timeline-clip').selectOption({ label: 'bounce (1.00 s)' });
    expect(await page.evaluate(() => window.patina.get().animationClip)).toBe(1);
    // Scrubbing pauses and moves the clock.
    await page.evaluate(() => window.patina.set({ play: true }));
    const scrub = page.locator('#timeline-scrub');
    await scrub.focus();
    await page.keyboard.press('End');
    expect(await page.evaluate(() => window.patina.get().play)).toBe(false);
    expect(await page.evaluate(() => window.patina.info().animation?.clipTime)).toBeCloseTo(1, 5);
    await expect(page.locator('#timeline-time')).toHaveText('1.00 / 1.00 s');
    // Playing a clip that does not loop: frames until its end, then nothing more is drawn.
    await page.evaluate(() => {
      window.patina.time(0);
      window.patina.set({ animationClip: 0, animationLoop: false, timeSpeed: 5, play: true });
    });
    await waitIdle(page);
    const info = await page.evaluate(() => window.patina.info());
    expect(info.animation?.playing).toBe(false);
    expect(info.animation?.clipTime).toBe(2);
    expect(info.pending).toBe(false); // no frame scheduled
    // Three animation frames later, still none drawn.
    const frames = info.framesDrawn;
    await page.evaluate(() => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(() => requestAnimationFrame(done)))));
    expect(await page.evaluate(() => window.patina.info().framesDrawn)).toBe(frames);
    // Another animated model without that clip plays its own first one.
    await page.evaluate(() => window.patina.set({ animationClip: 1 }));
    await loadDocument(page, skinnedTubeDocument(), 'tube.glb');
    expect(await page.evaluate(() => window.patina.get().animationClip)).toBe(0);
    // The finished clip's button offers Play, and Play starts it again (slowly, so the clock
    // cannot reach the end again before it is read, however busy the machine).
    await expect(page.locator('#timeline-play')).toHaveText('Play');
    await page.evaluate(() => window.patina.set({ timeSpeed: 0.05 }));
    await page.locator('#timeline-play').click();
    expect(await page.evaluate(() => window.patina.info().animation?.playing)).toBe(true);
    expect(await page.evaluate(() => window.patina.time())).toBeLessThan(1);
    await page.evaluate(() => window.patina.time(2));
    // A model without animations hides the timeline.
    await loadDocument(page, dropAnimations(animatedBoxDocument()), 'still.glb');
    await expect(timeline).toBeHidden();
    expect(await page.evaluate(() => window.patina.info().animation)).toBeNull();
  });

  test("the floor's contact shadow follows the pose", async ({ page }) => {
    // From under the floor (it is seen from below too): the whole shadow, not only its rim.
    await boot(page, 'cam=0,-85,3.4,0,0,0&background=808080');
    await loadDocument(page, animatedBoxDocument('LINEAR'), 'box.glb');
    /** Mean x of the pixels the floor darkens (floor on against off, same pose). */
    const shadowX = async (t: number) => {
      await page.evaluate(() => window.patina.set({ floor: false }));
      const bare = await shotAt(page, t);
      await page.evaluate(() => window.patina.set({ floor: true }));
      const floored = await shotAt(page, t);
      let sum = 0;
      let n = 0;
      for (let i = 0; i < bare.data.length; i += 4) {
        if (bare.data[i] - floored.data[i] > 8) {
          sum += (i / 4) % bare.width;
          n++;
        }
      }
      expect(n).toBeGreaterThan(100);
      return [sum / n, n];
    };
    // The cube slides 1 unit along +x between t = 0 and t = 2; its shadow goes with it, whole (the
    // floor spans the animation's extent, not only the rest pose's).
    const [x0, n0] = await shadowX(0);
    const [x2, n2] = await shadowX(2);
    expect(x2 - x0).toBeGreaterThan(20);
    expect(n2).toBeGreaterThan(0.8 * n0);
    expect(await page.evaluate(() => window.patina.info().floorBakeMs)).not.toBeNull();
  });

  test('the animated extent is framed: the sliding box stays in view at both ends', async ({ page }) => {
    await boot(page);
    await loadDocument(page, animatedBoxDocument('LINEAR'), 'box.glb');
    for (const t of [0, 2]) {
      const png = await shotAt(page, t);
      // No object pixel on the picture's border.
      let border = 0;
      for (let x = 0; x < png.width; x++) for (const y of [0, png.height - 1]) if (png.data[(y * png.width + x) * 4] !== 13) border++;
      for (let y = 0; y < png.height; y++) for (const x of [0, png.width - 1]) if (png.data[(y * png.width + x) * 4] !== 13) border++;
      expect(border).toBe(0);
    }
  });
});

test.describe('morph targets and skins on the GPU', () => {
  test('a morph at weight 0 and 1 matches the base and the target shape', async ({ page }) => {
    await boot(page, 'cam=30,25,3.2,0,0,0');
    for (const w of [0, 1]) {
      // The GPU path: an animation holding the weight w.
      const moving = stretchedCubeDocument();
      holdAnimation(moving, moving.getRoot().listNodes()[0], 'weights', [w]);
      await loadDocument(page, moving, `morph-${w}.glb`);
      expect(await page.evaluate(() => window.patina.info().animation?.movingPrimitives)).toBe(1);
      const gpu = await shotAt(page, 0.5);
      // The shape itself: the target added w times on the CPU, no targets left.
      const still = stretchedCubeDocument();
      const prim = still.getRoot().listMeshes()[0].listPrimitives()[0];
      const position = prim.getAttribute('POSITION')!;
      const delta = prim.listTargets()[0].getAttribute('POSITION')!.getArray()!;
      position.setArray(Float32Array.from(position.getArray()! as Float32Array, (v: number, i: number) => v + w * delta[i]));
      for (const t of prim.listTargets()) prim.removeTarget(t);
      still.getRoot().listMeshes()[0].setWeights([]);
      await loadDocument(page, still, `shape-${w}.glb`);
      const cpu = await screenshotPng(page);
      const d = objectDiff(gpu, cpu);
      expect(d.objectPixels).toBeGreaterThan(2000);
      expect(d.fraction).toBeLessThan(0.005);
    }
  });

  test('12 morph targets (a texture) and an 80-joint skin (a joint texture) draw their rest pose as the CPU bakes it', async ({ page }) => {
    await boot(page, 'cam=20,20,3.2,0,0,0');
    const cases: { name: string; make: () => Document; hold: (doc: Document) => void }[] = [
      { name: 'targets', make: manyTargetsDocument, hold: (doc) => holdAnimation(doc, doc.getRoot().listNodes()[0], 'weights', new Array(12).fill(0.5)) },
      {
        name: 'joints',
        make: () => dropAnimations(manyJointsDocument()),
        hold: (doc) => {
          const joint = doc.getRoot().listNodes()[2];
          holdAnimation(doc, joint, 'rotation', [...joint.getRotation()]);
        },
      },
    ];
    for (const c of cases) {
      await loadDocument(page, c.make(), `${c.name}-cpu.glb`);
      const cpu = await screenshotPng(page);
      const doc = c.make();
      c.hold(doc);
      await loadDocument(page, doc, `${c.name}-gpu.glb`);
      const info = await page.evaluate(() => window.patina.info().animation);
      expect(info?.movingPrimitives).toBe(1);
      if (c.name === 'targets') expect(info?.morphTargets).toBe(12);
      else expect(info?.skins).toBe(1);
      const gpu = await shotAt(page, 0.5);
      const d = objectDiff(gpu, cpu);
      expect(d.objectPixels).toBeGreaterThan(1000);
      expect(d.fraction).toBeLessThan(0.005);
    }
    // And the 80-joint tube does bend when its own animation plays.
    await loadDocument(page, manyJointsDocument(), 'joints80.glb');
    expect(diffFraction(await shotAt(page, 0), await shotAt(page, 2))).toBeGreaterThan(0.01);
  });

  test('a node animated into its mirror image keeps its outside faces', async ({ page }) => {
    await boot(page, 'cam=30,20,3.2,0,0,0');
    // The cube's x scale runs from 1 through 0 to −1; mirrored, the symmetric cube looks as before.
    const doc = cubeDocument(1);
    keyAnimation(doc, doc.getRoot().listNodes()[0], 'scale', [[1, 1, 1], [-1, 1, 1]]);
    await loadDocument(page, doc, 'flip.glb');
    const d = objectDiff(await shotAt(page, 0), await shotAt(page, 1));
    expect(d.objectPixels).toBeGreaterThan(2000);
    expect(d.fraction).toBeLessThan(0.005);
  });

  test("a node animated into its mirror image keeps its normal map's bitangent (the handedness flips with it)", async ({ page }) => {
    await boot(page, 'cam=0,0,3,0,0,0');
    /** A quad with tangents and a normal map tilted along v, the bitangent (which the handedness w sets). */
    const tiltedQuad = (withMap = true): Document => {
      const doc = quadDocument(false);
      const buffer = doc.getRoot().listBuffers()[0];
      const prim = doc.getRoot().listMeshes()[0].listPrimitives()[0];
      prim.setAttribute('TANGENT', doc.createAccessor().setType('VEC4').setBuffer(buffer).setArray(new Float32Array([1, 0, 0, -1, 1, 0, 0, -1, 1, 0, 0, -1, 1, 0, 0, -1])));
      const png = new PNGImage({ width: 4, height: 4 });
      for (let i = 0; i < 16; i++) png.data.set([128, 230, 180, 255], i * 4); // (0, 0.8, 0.4) in tangent space
      const tex = doc.createTexture('tilt').setImage(new Uint8Array(PNGImage.sync.write(png))).setMimeType('image/png');
      if (withMap) prim.getMaterial()!.setNormalTexture(tex);
      return doc;
    };
    // Mirrored by an animation (x scale 1 → −1) on the GPU, and mirrored in the file (baked, tangent
    // sign flipped on the CPU): a mirror in x leaves a tilt along y as it was.
    const animated = tiltedQuad();
    keyAnimation(animated, animated.getRoot().listNodes()[0], 'scale', [[1, 1, 1], [-1, 1, 1]]);
    await loadDocument(page, animated, 'flip.glb');
    const gpu = await shotAt(page, 1);
    const baked = tiltedQuad();
    baked.getRoot().listNodes()[0].setScale([-1, 1, 1]);
    await loadDocument(page, baked, 'mirrored.glb');
    const cpu = await screenshotPng(page);
    expect(objectDiff(gpu, cpu).fraction).toBeLessThan(0.005);
    // The tilt is visible at all: without the normal map the picture differs.
    await loadDocument(page, tiltedQuad(false), 'flat.glb');
    expect(objectDiff(await screenshotPng(page), cpu).fraction).toBeGreaterThan(0.05);
  });

  test('the vertex stage puts a skinned vertex where the CPU mirror does', async ({ page }) => {
    await boot(page, 'cam=0,0,3.4,0,0,0');
    // 80 joints: each vertex reads its own rows of the joint texture.
    await loadDocument(page, manyJointsDocument(), 'joints80.glb');
    const ring = await page.evaluate(() => {
      window.patina.time(1.8);
      return Array.from({ length: 25 }, (_, s) => window.patina.locateVertex(0, 120 * 25 + s)!);
    });
    const bent = await shotAt(page, 1.8);
    const lit = (png: PNG, x: number, y: number) => {
      for (let dy = -1; dy <= 1; dy++) for (let dx = -1; dx <= 1; dx++) if (png.data[((Math.round(y) + dy) * png.width + Math.round(x) + dx) * 4] > 13) return true;
      return false;
    };
    expect(ring.every((v) => lit(bent, v.x, v.y))).toBe(true);
    expect(Math.hypot(ring[0].position[0] - ring[0].rest[0], ring[0].position[1] - ring[0].rest[1])).toBeGreaterThan(0.2);
    await loadDocument(page, skinnedTubeDocument(), 'tube.glb');
    const png = await shotAt(page, 1.8);
    // The tube's top ring (ring 16 of 25 vertices each), where the bend moves it furthest.
    const top = await page.evaluate(() => Array.from({ length: 25 }, (_, s) => window.patina.locateVertex(0, 16 * 25 + s)!));
    const rest = top.map((v) => v.rest);
    expect(Math.hypot(top[0].position[0] - rest[0][0], top[0].position[1] - rest[0][1])).toBeGreaterThan(0.3);
    // Every projected top vertex lies on the object (within a pixel), and the rest pose's would not.
    const onObject = (x: number, y: number) => {
      for (let dy = -1; dy <= 1; dy++)
        for (let dx = -1; dx <= 1; dx++) if (png.data[((Math.round(y) + dy) * png.width + Math.round(x) + dx) * 4] > 13) return true;
      return false;
    };
    expect(top.every((v) => onObject(v.x, v.y))).toBe(true);
    const restOnScreen = await page.evaluate(async () => {
      window.patina.set({ animationClip: -1 });
      return window.patina.locateVertex(0, 16 * 25)!;
    });
    expect(onObject(restOnScreen.x, restOnScreen.y)).toBe(false);
  });
});

test('the noise stays on a skinned surface (rest pose) unless it is fixed in space', async ({ page }) => {
  await boot(page, 'debugView=fbm&octaves=3&frequency=3&bandLimit=0&cam=0,0,3.4,0,0,0');
  await loadDocument(page, skinnedTubeDocument(), 'tube.glb');
  // Front-facing vertices of the upper rings (largest rest z), which the bend moves the most.
  const vertices: number[] = [];
  for (let ring = 6; ring <= 15; ring++) for (let s = 0; s < 24; s++) vertices.push(ring * 25 + s); // s = 24 repeats s = 0 (the seam)
  const front = await page.evaluate((vs) => vs.filter((v) => window.patina.locateVertex(0, v)!.rest[2] > 0.1), vertices);
  expect(front.length).toBeGreaterThan(40);

  const sample = async (t: number) => {
    const png = await shotAt(page, t);
    const at = await page.evaluate((vs) => vs.map((v) => window.patina.locateVertex(0, v)!), front);
    return at.map((v) => greyAt(png, v.x, v.y));
  };
  const diffs = async () => {
    const a = await sample(0);
    const b = await sample(1.8);
    return a.map((v, i) => Math.abs(v - b[i]));
  };
  const surface = await diffs();
  await page.evaluate(() => window.patina.set({ noiseAnchor: 'space' }));
  const space = await diffs();
  const median = (xs: number[]) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
  // On the surface the grey under a vertex is the same in both poses (up to where a pixel falls);
  // fixed in space it is not.
  expect(median(surface)).toBeLessThan(3);
  expect(median(space)).toBeGreaterThan(Math.max(6, 3 * median(surface)));
});
