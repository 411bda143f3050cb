/**
 * Runs the mask analysis off the main thread: one module worker per call, terminated when it finishes, fails or is
 * aborted. Where there is no Worker (Node tests) the same job runs in-line.
 */
import type { MaskGeometry, MaskInput, MaskOptions } from './mesh-analysis';
import { requestTransferables, type MaskReply, type MaskRequest } from './protocol';

export type MaskProgress = (fraction: number, label: string) => void;

function abortReason(signal: AbortSignal): unknown {
  return signal.reason ?? new DOMException('mask analysis aborted', 'AbortError');
}

/** copies, so that moving them to the worker leaves the caller's arrays usable */
function requestFor(primitives: MaskInput[], options: MaskOptions): MaskRequest {
  return {
    type: 'analyse',
    primitives: primitives.map((p) => ({ positions: p.positions.slice(), indices: p.indices.slice(), radius: p.radius })),
    options: { ...options },
  };
}

/** handles one reply; returns true when the job is over */
function settle(reply: MaskReply, resolve: (r: MaskGeometry[]) => void, reject: (e: unknown) => void, onProgress?: MaskProgress): boolean {
  if (reply.type === 'progress') {
    onProgress?.(reply.fraction, reply.label);
    return false;
  }
  if (reply.type === 'done') resolve(reply.results);
  else reject(new Error(reply.message));
  return true;
}

/** the fallback without Worker: the same job, on this thread (it blocks while it runs) */
export async function analyseInline(primitives: MaskInput[], options: MaskOptions, onProgress?: MaskProgress, signal?: AbortSignal): Promise<MaskGeometry[]> {
  // Loaded on demand: the app itself always has a Worker, so the analysis stays out of its first-paint bundle.
  const { runMaskJob } = await import('./mask-job');
  return new Promise((resolve, reject) => {
    if (signal?.aborted) return reject(abortReason(signal));
    let over = false;
    runMaskJob(requestFor(primitives, options), (reply) => {
      if (over) return;
      if (signal?.aborted) {
        over = true;
        reject(abortReason(signal));
        return;
      }
      over = settle(reply, resolve, reject, onProgress);
    });
  });
}

export function analyseInWorker(primitives: MaskInput[], options: MaskOptions, onProgress?: MaskProgress, signal?: AbortSignal): Promise<MaskGeometry[]> {
  if (typeof Worker === 'undefined') return analyseInline(primitives, options, onProgress, signal);
  return new Promise((resolve, reject) => {
    if (signal?.aborted) return reject(abortReason(signal));
    const worker = new Worker(new URL('./mask-worker.ts', import.meta.url), { type: 'module' });
    const finish = (): void => {
      worker.terminate();
      signal?.removeEventListener('abort', onAbort);
    };
    const onAbort = (): void => {
      finish();
      reject(abortReason(signal!));
    };
    signal?.addEventListener('abort', onAbort, { once: true });
    worker.onmessage = (event: MessageEvent<MaskReply>) => {
      if (settle(event.data, resolve, reject, onProgress)) finish();
    };
    worker.onerror = (event: ErrorEvent) => {
      finish();
      reject(new Error(`mask worker failed: ${event.message || 'unknown error'}`));
    };
    const request = requestFor(primitives, options);
    worker.postMessage(request, requestTransferables(request));
  });
}
