// patina.lab() and the lab panel's series: the current parameters along the lab's line, at the
// animation clock. The plane line is computed on the CPU alone, with the band-limit weights of a
// pixel at the camera's target; a line on the model (the scanline under the pointer, a line drawn
// on it) is first read from the GPU (surface-probe.ts), with the weights at the pointer's pixel.
// Loaded after first paint (api.ts imports it lazily, and patina.ready waits for it).

import type { App } from '../app';
import type { ParamStore } from '../params/store';
import type { Session } from '../session';
import { DEFAULT_LAB_LINE, isSurfaceLine, type LabLineState, type SurfaceLine } from './lab-line';
import { describeLabLine } from './lab-line-spec';
import { probeKey, probeSurface, type SurfaceProbe } from './surface-probe';
import { centreFootprint, labSeries, seriesFromSamples, type LabSeries } from './series';

export { describeLabLine, parseLabLine } from './lab-line-spec';

/** lab(): the series, the line it was taken along (as setLabLine takes it) and the cost of its GPU read-back (ms; 0 for the plane line). */
export type CurrentLabSeries = LabSeries & { line: Record<string, unknown>; probeMs: number };

let lastProbe: { key: string; probe: SurfaceProbe | null } | null = null;
const modelIds = new WeakMap<object, number>();
let nextModelId = 1;

function modelId(app: App): number {
  const bounds = app.modelBounds;
  if (!bounds) return 0;
  if (!modelIds.has(bounds)) modelIds.set(bounds, nextModelId++);
  return modelIds.get(bounds)!;
}

/** The probe of `line`, read again only when something on screen changed since the last one. */
function surfaceProbe(app: App, store: ParamStore, session: Session, line: SurfaceLine): SurfaceProbe | null {
  const key = probeKey(app, store.peek(), line, session.camera(), modelId(app));
  if (lastProbe?.key === key) return lastProbe.probe;
  const probe = probeSurface(app, line);
  lastProbe = { key, probe };
  return probe;
}

/** The centre (CSS px) of the device pixel holding CSS coordinate `v`, at `scale` device px per CSS px. */
const pixelCentre = (v: number, scale: number): number => (Math.floor(v * scale) + 0.5) / scale;

/** The pointer's pixel on `line`: the scanline's x, or where a drawn line ends. */
function pointerOf(line: SurfaceLine): [number, number] | null {
  if (line.kind === 'scanline') return line.x === undefined ? null : [line.x, line.y];
  return [line.to[0], line.to[1]];
}

export function currentLabSeries(app: App, store: ParamStore, session: Session, state: LabLineState): CurrentLabSeries {
  const params = store.peek();
  const line = state.line;
  const cam = session.camera();
  const bounds = app.modelBounds;
  const centre = centreFootprint(cam.distance, cam.fovY ?? 45, app.canvas.height, params, bounds?.radius ?? 1);
  if (!isSurfaceLine(line)) {
    return { ...labSeries(params, line, { time: app.time, footprint: centre, bounds }), line: describeLabLine(line), probeMs: 0 };
  }
  const probe = surfaceProbe(app, store, session, line);
  const samples = probe?.samples ?? [];
  if (!samples.length) {
    // Nothing on the model to sample: the plane line stands in, and the note says why.
    const note = !probe
      ? 'Nothing is drawn, so there is no model to sample'
      : probe.error
        ? `The shader variant that reads the model back did not compile (${probe.error})`
        : !probe.procedural
          ? 'No layer reads the noise on the model now, so the shader computes no noise position: switch a layer on (Dirt, Worn roughness, Bump…) to sample the model'
          : 'The line does not cross the model';
    const plane = labSeries(params, DEFAULT_LAB_LINE, { time: app.time, footprint: centre, bounds });
    return { ...plane, note: `${note}; the plots show the line through the model centre along x meanwhile.`, line: describeLabLine(line), probeMs: probe?.ms ?? 0 };
  }
  // The weights at the pointer's pixel: the sample nearest to it on the line.
  const pointer = pointerOf(line)?.map((v, k) => pixelCentre(v, k === 0 ? app.canvas.width / (app.canvas.clientWidth || app.canvas.width) : app.canvas.height / (app.canvas.clientHeight || app.canvas.height)));
  let at: (typeof samples)[number] | null = null;
  if (pointer) {
    let best = Infinity;
    for (const s of samples) {
      const d = Math.hypot(s.pixel[0] - pointer[0], s.pixel[1] - pointer[1]);
      if (d < best) (best = d), (at = s);
    }
  }
  let length = 0;
  const breaks = new Set(probe!.breaks);
  for (let j = 1; j < samples.length; j++) {
    if (breaks.has(j)) continue;
    const [a, b] = [samples[j - 1].point, samples[j].point];
    length += Math.hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
  }
  const series = seriesFromSamples(
    params,
    samples.map((s) => ({ point: s.point, x: s.along, footprint: s.footprint, pixel: s.pixel, gpu: { fbm: s.field[0], turbulence: s.field[1], marble: s.field[2] } })),
    {
      xUnit: 'px', source: 'surface', breaks: probe!.breaks, length,
      footprint: at ? at.footprint : centre,
      footprintAt: at ? 'pointer' : 'centre',
      footprintPixel: at ? at.pixel : null,
    },
  );
  return { ...series, line: describeLabLine(line), probeMs: probe!.ms };
}
