/**
 * Module worker for the mask analysis: one MaskRequest in, progress replies, then one 'done' (results moved, not copied)
 * or one 'error'. Created by mask-client.ts; Vite bundles it as its own chunk.
 */
import { runMaskJob } from './mask-job';
import type { MaskReply, MaskRequest } from './protocol';

// typed by hand: the DOM lib's `self` is a Window, and adding the webworker lib would clash with it
const scope = self as unknown as {
  onmessage: ((event: MessageEvent<MaskRequest>) => void) | null;
  postMessage(message: MaskReply, transfer: ArrayBuffer[]): void;
};

scope.onmessage = (event) => runMaskJob(event.data, (reply, transfer) => scope.postMessage(reply, transfer ?? []));
