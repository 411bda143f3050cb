// The exported shader (src/export/shader-export.ts) in a browser:
//   1. the chunk compiles in WebGL2 in a minimal fragment shader, for the variants that change
//      its code (layers, uv noise space, world space, band-limiting off);
//   2. evaluated at the noise-space points of the pixels of a flat quad, it reproduces the app's
//      own pipeline views of that quad (fBm, bump height, albedo, roughness and normal after the
//      layers) within a grey level or two, and another seed does not;
//   (the README's three.js example is run by the interop suite, tests/interop/three-example.spec.ts).

import { expect, test, type Page } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import type { PNG } from 'pngjs';
import type { Params } from '../../src/params/schema';
import { boot, collectErrors, screenshotPng, waitIdle } from './util';
import { glb, quadDocument } from './fixtures';
import { evaluateOnGpu, repoRoot, type GpuProgram } from './gpu-eval';

// ---- the flat quad: which noise-space point each pixel shows -----------------------------------

type Homography = readonly number[]; // h0..h7, h8 = 1: (x, y) → ((h0 x + h1 y + h2) / w, (h3 x + h4 y + h5) / w), w = h6 x + h7 y + 1

/** The projective map taking the four screen points `from` to the four plane points `to` (Gaussian elimination). */
function homography(from: readonly (readonly number[])[], to: readonly (readonly number[])[]): Homography {
  const rows: number[][] = [];
  from.forEach(([x, y], i) => {
    const [u, v] = to[i];
    rows.push([x, y, 1, 0, 0, 0, -u * x, -u * y, u], [0, 0, 0, x, y, 1, -v * x, -v * y, v]);
  });
  for (let c = 0; c < 8; c++) {
    const pivot = rows.slice(c).reduce((best, r, i) => (Math.abs(r[c]) > Math.abs(rows[best][c]) ? c + i : best), c);
    [rows[c], rows[pivot]] = [rows[pivot], rows[c]];
    for (let r = 0; r < 8; r++) {
      if (r === c) continue;
      const k = rows[r][c] / rows[c][c];
      for (let j = c; j < 9; j++) rows[r][j] -= k * rows[c][j];
    }
  }
  return rows.map((r, i) => r[8] / r[i]);
}

function mapPoint(h: Homography, x: number, y: number): [number, number] {
  const w = h[6] * x + h[7] * y + 1;
  return [(h[0] * x + h[1] * y + h[2]) / w, (h[3] * x + h[4] * y + h[5]) / w];
}

interface QuadView {
  /** canvas pixels */
  readonly width: number;
  readonly height: number;
  /** the noise-space point (normalised model space) at each pixel centre, row-major from the top */
  readonly points: readonly (readonly [number, number, number])[];
  /** pixel indices well inside the quad (away from its edges and their anti-aliasing) */
  readonly inside: readonly number[];
}

async function loadQuad(page: Page): Promise<QuadView> {
  const bytes = [...(await glb(quadDocument(false)))];
  await page.evaluate((b) => window.patina.load([{ name: 'quad.glb', bytes: new Uint8Array(b) }]), bytes);
  // Slightly off axis, so the pixel → point map is a true perspective one.
  await page.evaluate(() => window.patina.camera({ yaw: 14, pitch: -9 }));
  await waitIdle(page);
  const { corners, width, height, cssWidth } = await page.evaluate(() => {
    const info = window.patina.info();
    const canvas = document.getElementById('view') as HTMLCanvasElement;
    return { corners: [0, 1, 2, 3].map((v) => window.patina.locateVertex(0, v)!), width: info.width, height: info.height, cssWidth: canvas.clientWidth };
  });
  const px = width / cssWidth; // canvas pixels per CSS pixel
  for (const c of corners) expect(Math.abs(c.rest[2])).toBeLessThan(1e-6); // the quad lies in z = 0
  const h = homography(corners.map((c) => [c.x * px, c.y * px]), corners.map((c) => c.rest));
  const half = Math.max(...corners.map((c) => Math.abs(c.rest[0])));
  const points: [number, number, number][] = [];
  const inside: number[] = [];
  for (let j = 0; j < height; j++) {
    for (let i = 0; i < width; i++) {
      const [u, v] = mapPoint(h, i + 0.5, j + 0.5);
      points.push([u, v, 0]);
      if (Math.abs(u) < half - 0.03 && Math.abs(v) < half - 0.03) inside.push(j * width + i);
    }
  }
  expect(inside.length, 'quad pixels to compare').toBeGreaterThan(0.15 * width * height);
  return { width, height, points, inside };
}

/** Fresh parameters for each case: the boot's values with `changes` on top. */
async function setLook(page: Page, base: Readonly<Params>, changes: Partial<Params>): Promise<string> {
  const result = await page.evaluate((p) => window.patina.set(p), { ...base, ...changes });
  expect(result.errors).toEqual([]);
  await waitIdle(page);
  return page.evaluate(() => window.patina.exportShader());
}

// ---- the exported chunk on the GPU --------------------------------------------------------------

/**
 * A fragment shader around the chunk: `surface` (a statement, by default patinaSurface on a white,
 * 0.6-rough dielectric facing +z) runs first, then mode `u_mode` of `modes` (vec3 expressions of
 * p, albedo, roughness, metallic, normal) is written as vec4(…, 1).
 */
function chunkFragment(chunk: string, modes: readonly string[], options: { prelude?: string; surface?: string } = {}): string {
  const { prelude = '', surface = 'patinaSurface(p, albedo, roughness, metallic, normal);' } = options;
  return [
    '#version 300 es',
    'precision highp float;',
    'precision highp int;',
    chunk,
    prelude,
    'uniform highp sampler2D u_points;',
    'uniform int u_mode;',
    'out vec4 o_value;',
    'void main() {',
    '  vec3 p = texelFetch(u_points, ivec2(gl_FragCoord.xy), 0).xyz;',
    '  vec3 albedo = vec3(1.0);',
    '  float roughness = 0.6;',
    '  float metallic = 0.0;',
    '  vec3 normal = vec3(0.0, 0.0, 1.0);',
    `  ${surface}`,
    '  switch (u_mode) {',
    ...modes.map((m, i) => `    case ${i}: o_value = vec4(${m}, 1.0); break;`),
    '    default: o_value = vec4(0.0);',
    '  }',
    '}',
  ].join('\n');
}

/**
 * The quad's points laid out as the app's framebuffer holds its pixels (window y up), in a square
 * texture of side `width`, so neighbouring texels are neighbouring pixels: the band-limit
 * footprint (dFdx, dFdy of p) is the app's.
 */
function pointTexture(view: QuadView): number[] {
  const out = new Array<number>(view.width * view.width * 4).fill(0);
  view.points.forEach(([x, y, z], k) => {
    const i = k % view.width;
    const j = Math.floor(k / view.width);
    const t = (view.height - 1 - j) * view.width + i;
    out[4 * t] = Math.fround(x);
    out[4 * t + 1] = Math.fround(y);
    out[4 * t + 2] = Math.fround(z);
  });
  return out;
}

/** A float written to an 8-bit channel, as the GPU does it: float32 arithmetic, round half up. */
function unorm8(v: number): number {
  const c = Math.min(1, Math.max(0, Math.fround(v)));
  return Math.floor(Math.fround(Math.fround(c * 255) + 0.5));
}

interface Difference {
  /** mean |app − export| */
  readonly mean: number;
  /** mean app − export (a systematic offset) */
  readonly bias: number;
  /** share of the compared channels that differ by more than 2 levels */
  readonly over2: number;
  readonly p99: number;
  readonly max: number;
}

/** |app − export| in grey levels over the quad's inside pixels, RGB channels. */
function difference(png: PNG, gpu: Float32Array, view: QuadView): Difference {
  const d: number[] = [];
  for (const k of view.inside) {
    const i = k % view.width;
    const j = Math.floor(k / view.width);
    const t = (view.height - 1 - j) * view.width + i;
    for (let c = 0; c < 3; c++) d.push(png.data[4 * k + c] - unorm8(gpu[4 * t + c]));
  }
  const bias = d.reduce((s, x) => s + x, 0) / d.length;
  const abs = d.map(Math.abs).sort((a, b) => a - b);
  return {
    mean: abs.reduce((s, x) => s + x, 0) / abs.length,
    bias,
    p99: abs[Math.floor(0.99 * (abs.length - 1))],
    max: abs[abs.length - 1],
    over2: abs.filter((x) => x > 2).length / abs.length,
  };
}

const LINEAR_TO_SRGB = readFileSync(join(repoRoot, 'src/shaders/common/color.glsl'), 'utf8');

/** A live height function (patina.setHeight) that uses the scope: cnoise, turbulence, a Noise parameter. */
const USER_HEIGHT_SOURCE = 'float height(vec3 p) {\n  return 0.4 * abs(cnoise(p * 2.0)) - 0.25 * turbulence(p * lacunarity);\n}';

/** No kink and no octave above the built-in's: the bumped normal is not thrown by the rasteriser's sub-pixel offsets (see below). */
const SMOOTH_USER_HEIGHT_SOURCE = 'float height(vec3 p) {\n  return 0.3 * cnoise(p * 2.0) + 0.5 * fbm(p) - 0.2 * persistence;\n}';

test('the exported chunk compiles in WebGL2 for the variants that change its code', async ({ page }) => {
  await boot(page);
  const variants: Partial<Params>[] = [
    { dirtOn: true, roughnessNoiseOn: true, albedoNoiseOn: true, metallicNoiseOn: true, bumpOn: true, reliefOn: true, noiseFlow: [0.1, 0, 0], play: false },
    { noiseSpace: 'uv', bumpOn: true, reliefOn: true, bumpInvert: true, bumpThresholdOn: false },
    { noiseSpace: 'world', bandLimit: false, octaves: 8, bumpOn: true, bumpFractal: 'marble', marbleAxis: 'y', noiseSeed: 999 },
    { noiseQuality: 'fast', bumpMethod: 'thesis', bumpOn: true, dirtOn: true, dirtMask: 'cavity' },
    {},
    { bumpOn: true, reliefOn: true, bumpThreshold: 0.3 }, // with the live height function (USER_HEIGHT_SOURCE)
  ];
  const base = await page.evaluate(() => window.patina.get());
  const programs: GpuProgram[] = [];
  for (const [n, v] of variants.entries()) {
    const userHeight = n === variants.length - 1 ? USER_HEIGHT_SOURCE : null;
    expect((await page.evaluate((s) => window.patina.setHeight(s), userHeight)).errors).toEqual([]);
    const chunk = await setLook(page, base, v);
    if (userHeight) expect(chunk).toContain('abs(cnoise(p * 2.0))');
    const uv = v.noiseSpace === 'uv';
    const surface = `patinaSurface(p, 0.5, ${uv ? 'p * 3.0, ' : ''}albedo, roughness, metallic, normal);`;
    programs.push({
      name: `variant ${n}`,
      fragment: chunkFragment(chunk, ['vec3(patinaHeight(p), patinaHeight(p, 2.0), 0.0)', 'albedo', 'vec3(roughness, metallic, length(normal))'], { surface }),
      jobs: [[0, 0], [1, 0], [2, 0]],
    });
  }
  const size = 16;
  const pts = Array.from({ length: size * size }, (_, k) => [(k % size) / size - 0.5, Math.floor(k / size) / size - 0.5, 0.25, 0]).flat();
  const { results } = await evaluateOnGpu(page, { programs, pointSets: [pts], size }); // throws with the info log if one fails
  for (const [n, jobs] of results.entries()) {
    for (const r of jobs) expect(r.every(Number.isFinite), `variant ${n}: finite results`).toBe(true);
    const unit = jobs[2].filter((_, i) => i % 4 === 2);
    for (const l of unit) expect(Math.abs(l - 1), `variant ${n}: the normal stays unit`).toBeLessThan(1e-5);
  }
});

test("the exported chunk reproduces the app's pipeline views of a flat quad", async ({ page }) => {
  const errors = collectErrors(page);
  await boot(page);
  const view = await loadQuad(page);
  const base = await page.evaluate(() => window.patina.get());

  // Each case: the look, the app's pipeline views, and the same views from the chunk.
  const cases: { name: string; look: Partial<Params>; views: [Params['debugView'], string][]; height?: string }[] = [
    {
      name: 'fBm (defaults, band-limited)',
      look: { bumpFractal: 'fbm', bumpThresholdOn: false },
      views: [['fbm', 'vec3(patinaHeight(p) * 0.5 + 0.5)']],
    },
    {
      name: 'height: turbulence with threshold, seed, scale, offset, 6 octaves at frequency 9',
      look: { bumpFractal: 'turbulence', bumpThreshold: 0.2, noiseSeed: 7, frequency: 9, octaves: 6, noiseScale: 1.3, noiseOffset: [0.4, -0.2, 1.1] },
      views: [['height', 'vec3(clamp(patinaHeight(p) * 2.0 + 0.5, 0.0, 1.0))']],
    },
    {
      name: 'layers: dirt, worn roughness, bump and relief colour',
      look: {
        dirtOn: true, dirtFractal: 'turbulence', dirtAmount: 0.8, dirtContrast: 2, roughnessNoiseOn: true, roughnessFractal: 'marble',
        bumpOn: true, bumpFractal: 'fbm', bumpThreshold: 0.05, bumpStrength: 0.3, reliefOn: true, noiseSeed: 3,
      },
      views: [
        ['albedo', 'linearToSrgb(albedo)'],
        ['roughness', 'vec3(roughness)'],
        ['normal', 'normal * 0.5 + 0.5'],
      ],
    },
    {
      name: 'the live height function (patina.setHeight), thresholded, with the bump',
      look: { bumpOn: true, bumpThreshold: 0.2, bumpStrength: 0.3 },
      height: SMOOTH_USER_HEIGHT_SOURCE,
      views: [
        ['height', 'vec3(clamp(patinaHeight(p) * 2.0 + 0.5, 0.0, 1.0))'],
        ['normal', 'normal * 0.5 + 0.5'],
      ],
    },
  ];

  const shots: PNG[][] = [];
  const programs: GpuProgram[] = [];
  let control = '';
  for (const [n, c] of cases.entries()) {
    expect((await page.evaluate((s) => window.patina.setHeight(s), c.height ?? null)).errors).toEqual([]);
    const chunk = await setLook(page, base, c.look);
    const pngs: PNG[] = [];
    for (const [debugView] of c.views) {
      await page.evaluate((v) => window.patina.set({ debugView: v }), debugView);
      await waitIdle(page);
      pngs.push(await screenshotPng(page));
    }
    shots.push(pngs);
    programs.push({ name: c.name, fragment: chunkFragment(chunk, c.views.map(([, e]) => e), { prelude: LINEAR_TO_SRGB.replace(/#.*$/gm, '') }), jobs: c.views.map((_, i) => [i, 0] as const) });
    if (n === 0) control = await setLook(page, base, { ...c.look, noiseSeed: 1 });
  }
  programs.push({ name: 'control: seed 1', fragment: chunkFragment(control, [cases[0].views[0][1]]), jobs: [[0, 0]] });

  const { results, renderer } = await evaluateOnGpu(page, { programs, pointSets: [pointTexture(view)], size: view.width });
  console.log(`renderer: ${renderer}; ${view.inside.length} quad pixels compared per view`);
  cases.forEach((c, n) => {
    c.views.forEach(([debugView], i) => {
      const d = difference(shots[n][i], results[n][i], view);
      console.log(`${c.name} — ${debugView} view: |app − export| mean ${d.mean.toFixed(3)} (bias ${d.bias.toFixed(3)}), p99 ${d.p99}, max ${d.max}, ${(d.over2 * 100).toFixed(3)} % over 2 levels`);
      // Measured on SwiftShader: mean 0.02-0.18, p99 1-2, and at most 0.34 % of the channels more
      // than 2 levels apart (where the clamp at the threshold switches the gradient off, at the kinks
      // of turbulence and on the relief's steep edge, a point 1e-5 away gives another value: the
      // rasteriser's sub-pixel snapping puts the app's points that far from the exact ones used here).
      expect(d.mean, `${debugView}: mean difference`).toBeLessThan(0.3);
      expect(d.p99, `${debugView}: 99th percentile`).toBeLessThanOrEqual(2);
      expect(d.over2, `${debugView}: share over 2 levels`).toBeLessThan(0.005);
      expect(Math.abs(d.bias), `${debugView}: no offset`).toBeLessThan(0.05);
    });
  });
  // The comparison can fail: the chunk of another seed is another picture.
  const other = difference(shots[0][0], results[cases.length][0], view);
  console.log(`control (seed 1 against seed 0): mean ${other.mean.toFixed(2)}, max ${other.max} grey levels`);
  expect(other.mean).toBeGreaterThan(10);
  expect(errors).toEqual([]);
});

// ---- the button --------------------------------------------------------------------------------

test.describe('Share & save › Export shader', () => {
  test.use({ viewport: { width: 900, height: 640 } });

  const openShareFolder = async (page: Page): Promise<void> => {
    const title = page.locator('#controls button.lil-title').filter({ hasText: /^Share & save$/ });
    if ((await title.getAttribute('aria-expanded')) !== 'true') await title.click();
    await expect(title).toHaveAttribute('aria-expanded', 'true');
  };

  test('downloads patina-<model>-<preset>.glsl, says so, and explains itself', async ({ page }) => {
    const errors = collectErrors(page);
    await boot(page, 'preset=fig13-heavy-dirt');
    await waitIdle(page);
    await openShareFolder(page);
    const button = page.getByRole('button', { name: 'Export shader' });
    const help = await button.getAttribute('aria-describedby');
    await expect(page.locator(`[id="${help}"]`)).toContainText('one GLSL file');
    const [download] = await Promise.all([page.waitForEvent('download'), button.click()]);
    expect(download.suggestedFilename()).toBe('patina-robot-fig13-heavy-dirt.glsl');
    const text = readFileSync((await download.path())!, 'utf8');
    expect(text).toBe(await page.evaluate(() => window.patina.exportShader()));
    expect(text).toContain('from model robot, preset fig13-heavy-dirt');
    expect(text).toMatch(/^const float PATINA_DIRT_AMOUNT = /m);
    await expect(page.locator('.message.info')).toContainText('Saved patina-robot-fig13-heavy-dirt.glsl');
    const bounds = await page.evaluate(() => window.patina.info().bounds);
    expect(bounds?.radius).toBeGreaterThan(0);
    expect(errors).toEqual([]);
  });

  test('a failed export is a visible message', async ({ page }) => {
    await page.route('**/assets/shader-export-*.js', (route) => route.abort());
    await boot(page);
    await openShareFolder(page);
    await page.getByRole('button', { name: 'Export shader' }).click();
    await expect(page.locator('.message.error')).toContainText('Could not export the shader');
  });
});
