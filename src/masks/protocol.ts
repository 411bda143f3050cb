/** Messages between the page and the mask worker (mask-worker.ts); the in-line fallback speaks the same ones. */
import type { MaskGeometry, MaskInput, MaskOptions } from './mesh-analysis';

export interface MaskRequest {
  type: 'analyse';
  primitives: MaskInput[];
  options: MaskOptions;
}

export interface MaskProgressReply {
  type: 'progress';
  /** 0..1 over the whole request */
  fraction: number;
  label: string;
}

export interface MaskDoneReply {
  type: 'done';
  /** one per primitive, in request order */
  results: MaskGeometry[];
}

export interface MaskErrorReply {
  type: 'error';
  message: string;
}

export type MaskReply = MaskProgressReply | MaskDoneReply | MaskErrorReply;

export type PostReply = (reply: MaskReply, transfer?: ArrayBuffer[]) => void;

/** the buffers of the results, moved (not copied) to the page */
export function resultTransferables(results: MaskGeometry[]): ArrayBuffer[] {
  const buffers = new Set<ArrayBuffer>();
  for (const r of results) {
    for (const a of [r.source, r.indices, r.vertexMasks, r.convexEdges, r.concaveEdges]) buffers.add(a.buffer as ArrayBuffer);
  }
  return [...buffers];
}

/** the buffers of the request's primitives (the client sends copies, so moving them leaves the caller's arrays alone) */
export function requestTransferables(request: MaskRequest): ArrayBuffer[] {
  const buffers = new Set<ArrayBuffer>();
  for (const p of request.primitives) {
    buffers.add(p.positions.buffer as ArrayBuffer);
    buffers.add(p.indices.buffer as ArrayBuffer);
  }
  return [...buffers];
}
