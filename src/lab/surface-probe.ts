// The noise lab's line on the model: where a canvas row (the scanline under the pointer) or a
// segment drawn on the canvas crosses the model, the shader's own noise-space position and pixel
// footprint at each sample, read back from the GPU with the inspector's INSPECT pass
// (inspect/region-read.ts) over just that row, or the box around the segment. No CPU ray cast:
// the pixels are the ones on screen, occlusion, skinning and texture-space UVs included.
//
// The read-back gives the shader's p (noise scale, offset and flow applied, entry/mesh.frag.glsl),
// its footprint and its band-limited field, so the probe is redone whenever anything on screen
// changes (probeKey): a row costs two draws of one pixel row.

import type { App } from '../app';
import type { Params } from '../params/schema';
import { readInspectRegions, type InspectRegion, type RegionRect } from '../inspect/region-read';
import { SLOT, SLOTS_PER_PAGE } from '../inspect/layout';
import type { SurfaceLine } from './lab-line';

/** At most this many samples along a line (a 1280-px row is sampled every third pixel). */
export const MAX_SURFACE_SAMPLES = 512;

export interface SurfaceSample {
  /** canvas CSS px */
  pixel: [number, number];
  /** CSS px from the line's start */
  along: number;
  /** the shader's noise-space position p */
  point: [number, number, number];
  /** the pixel's size in noise space (0 when band-limiting is off) */
  footprint: number;
  /** the GPU's band-limited fBm, turbulence and marble there */
  field: [number, number, number];
}

export interface SurfaceProbe {
  /** the samples on the model, in order along the line */
  samples: SurfaceSample[];
  /** indices into `samples` that do not follow the one before (the line left the model between them) */
  breaks: number[];
  /** samples asked for along the line, on the model or not */
  asked: number;
  /** whether the shader computed a noise position: false when no layer reads the noise */
  procedural: boolean;
  /** GPU time of the read-back (ms) */
  ms: number;
  error: string | null;
}

interface Pick {
  /** device pixel, GL rows */
  dx: number;
  dy: number;
  pixel: [number, number];
  along: number;
}

const PAGE_OF = (slot: number): number => Math.floor(slot / SLOTS_PER_PAGE);

/** A drawn line is read in boxes about this many device px on their short side (the pass costs per pixel). */
const BOX_SIDE = 12;
const MAX_BOXES = 32;

/** The device pixels along the line (at most MAX_SURFACE_SAMPLES), in runs with the rectangle that holds each run. */
function picks(app: App, line: SurfaceLine): { picks: Pick[]; runs: { from: number; to: number; rect: RegionRect }[] } | null {
  const { width, height } = app.canvas;
  const cssW = app.canvas.clientWidth || width;
  const cssH = app.canvas.clientHeight || height;
  const sx = width / cssW;
  const sy = height / cssH;
  const toDevice = (x: number, y: number): [number, number] => [
    Math.min(width - 1, Math.max(0, Math.floor(x * sx))),
    Math.min(height - 1, Math.max(0, height - 1 - Math.floor(y * sy))),
  ];
  const toCss = (dx: number, dyTop: number): [number, number] => [(dx + 0.5) / sx, (dyTop + 0.5) / sy];
  const out: Pick[] = [];
  if (line.kind === 'scanline') {
    if (line.y < 0 || line.y >= cssH) return null;
    const [, dy] = toDevice(0, line.y);
    const step = Math.max(1, Math.ceil(width / MAX_SURFACE_SAMPLES));
    for (let dx = 0; dx < width; dx += step) {
      const pixel = toCss(dx, height - 1 - dy);
      out.push({ dx, dy, pixel, along: pixel[0] });
    }
    return { picks: out, runs: [{ from: 0, to: out.length, rect: { x: 0, y: dy, width, height: 1 } }] };
  }
  const [fx, fy] = line.from;
  const [tx, ty] = line.to;
  const cssLength = Math.hypot(tx - fx, ty - fy);
  const n = Math.max(2, Math.min(MAX_SURFACE_SAMPLES, Math.round(cssLength * Math.max(sx, sy)) + 1));
  for (let j = 0; j < n; j++) {
    const t = j / (n - 1);
    const x = fx + (tx - fx) * t;
    const y = fy + (ty - fy) * t;
    if (x < 0 || y < 0 || x >= cssW || y >= cssH) continue;
    const [dx, dy] = toDevice(x, y);
    out.push({ dx, dy, pixel: toCss(dx, height - 1 - dy), along: cssLength * t });
  }
  if (!out.length) return null;
  const whole = boundingRect(out);
  const count = Math.min(MAX_BOXES, Math.max(1, Math.ceil(Math.min(whole.width, whole.height) / BOX_SIDE)), out.length);
  const runs = Array.from({ length: count }, (_, i) => {
    const from = Math.floor((i * out.length) / count);
    const to = Math.floor(((i + 1) * out.length) / count);
    return { from, to, rect: boundingRect(out.slice(from, to)) };
  });
  return { picks: out, runs };
}

function boundingRect(picks: readonly Pick[]): RegionRect {
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  for (const { dx, dy } of picks) (x0 = Math.min(x0, dx)), (y0 = Math.min(y0, dy)), (x1 = Math.max(x1, dx)), (y1 = Math.max(y1, dy));
  return { x: x0, y: y0, width: x1 - x0 + 1, height: y1 - y0 + 1 };
}

/** Samples `line` on the model as drawn now; null while nothing is drawn (or the context is lost). */
export function probeSurface(app: App, line: SurfaceLine): SurfaceProbe | null {
  const chosen = picks(app, line);
  if (!chosen) return { samples: [], breaks: [], asked: 0, procedural: true, ms: 0, error: null };
  const pages = [...new Set([SLOT.COVER, SLOT.NOISE_P, SLOT.FIELD].map(PAGE_OF))];
  const regions = app.withCurrentFrame((gl, renderer, frame) => readInspectRegions(gl, renderer, frame, chosen.runs.map((r) => r.rect), pages));
  if (!regions) return null;
  // Each pick's slots: in the rectangle of its run.
  const regionOf = new Array<InspectRegion>(chosen.picks.length);
  chosen.runs.forEach((run, i) => regionOf.fill(regions[i], run.from, run.to));
  const at = (j: number, slot: number): { data: Float32Array; k: number } => {
    const region = regionOf[j];
    const pick = chosen.picks[j];
    return { data: region.slots.get(slot)!, k: 4 * ((pick.dy - region.y) * region.width + (pick.dx - region.x)) };
  };
  const samples: SurfaceSample[] = [];
  const breaks: number[] = [];
  let procedural = false;
  let coveredBefore = true;
  let anyCovered = false;
  chosen.picks.forEach((pick, j) => {
    const { data: cover, k } = at(j, SLOT.COVER);
    const noise = at(j, SLOT.NOISE_P).data;
    const field = at(j, SLOT.FIELD).data;
    const covered = cover[k] > 0.5;
    if (!covered) {
      coveredBefore = false;
      return;
    }
    anyCovered = true;
    if (cover[k + 1] <= 0.5) return; // no layer reads the noise on this primitive
    procedural = true;
    if (!coveredBefore && samples.length) breaks.push(samples.length);
    coveredBefore = true;
    samples.push({
      pixel: pick.pixel,
      along: pick.along,
      point: [noise[k], noise[k + 1], noise[k + 2]],
      footprint: noise[k + 3],
      field: [field[k], field[k + 1], field[k + 2]],
    });
  });
  return { samples, breaks, asked: chosen.picks.length, procedural: procedural || !anyCovered, ms: regions[0]?.ms ?? 0, error: regions[0]?.shaderError ?? null };
}

/** Everything on screen a probe depends on: when it changes, read again. */
export function probeKey(app: App, params: Readonly<Params>, line: SurfaceLine, camera: unknown, model: number): string {
  const { width, height, clientWidth, clientHeight } = app.canvas;
  return JSON.stringify([line, camera, model, width, height, clientWidth, clientHeight, app.insets, app.time, app.heightSource, params]);
}
