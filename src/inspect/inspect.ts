// patina.inspect(x, y): the read-back (app.inspectPixels) turned into the inspector's answer.
// A lazy chunk with read-back.ts, inspection.ts and the CPU mirror.

import type { App } from '../app';
import type { Params } from '../params/schema';
import { buildInspection, type Inspection } from './inspection';
import { INSPECT_PAGES } from './layout';

export async function inspectAt(app: App, params: Readonly<Params>, x: number, y: number): Promise<Inspection> {
  if (!Number.isFinite(x) || !Number.isFinite(y)) throw new TypeError('inspect(x, y) takes two numbers: canvas CSS pixels');
  const got = await app.inspectPixels(x, y);
  if (!got) throw new Error('nothing to inspect: no model is drawn (or the WebGL context is lost)');
  if (got.read.shaderError) throw new Error(`the inspector's shader variant did not compile: ${got.read.shaderError}`);
  return buildInspection(got.read, params, { x, y }, got.top, INSPECT_PAGES);
}
