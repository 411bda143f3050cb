// patina.lab() and the lab panel's series: the current parameters along the lab's line, at the
// animation clock, with the band-limit weights of a pixel at the camera's target. Loaded after
// first paint (api.ts imports it lazily, and patina.ready waits for it).

import type { App } from '../app';
import type { ParamStore } from '../params/store';
import type { Session } from '../session';
import type { LabLineState } from './lab-line';
import { centreFootprint, labSeries, type LabSeries } from './series';

export function currentLabSeries(app: App, store: ParamStore, session: Session, line: LabLineState): LabSeries {
  const params = store.peek();
  const cam = session.camera();
  const bounds = app.modelBounds;
  const footprint = centreFootprint(cam.distance, cam.fovY ?? 45, app.canvas.height, params, bounds?.radius ?? 1);
  return labSeries(params, line.line, { time: app.time, footprint, bounds });
}
