// Downloading models for ?model= URLs: scheme allow-list, streamed progress, size limit,
// and HTTP failures turned into readable ModelErrors.

import { LIMITS, ModelError } from './asset';
import type { ModelErrorCode } from './asset';
import { checkFileSize, formatBytes } from './file-size';
import { modelRefProblem } from '../model-url';

/**
 * Only relative and http(s) URLs: a ?model= parameter is attacker-controlled, and
 * javascript:, data:, file: or blob: URLs have no business being fetched from it.
 */
export function checkUrl(file: string, url: string): void {
  const problem = modelRefProblem(url);
  if (problem) throw new ModelError(file, `cannot be loaded: ${problem}`, 'FETCH');
}

export interface FetchOptions {
  fetch: typeof fetch;
  /** Name used in errors (file name or URL tail). */
  file: string;
  /** Error code for HTTP failures: FETCH for the model itself, MISSING_RESOURCE for its .bin/images. */
  httpErrorCode?: ModelErrorCode;
  /** Prefix for error messages, e.g. `buffer 0 "Box0.bin"`. Empty for the model itself. */
  what?: string;
  onBytes?: (received: number, total: number | null) => void;
}

export async function fetchBytes(url: string, opts: FetchOptions): Promise<Uint8Array> {
  const prefix = opts.what ? `${opts.what} ` : '';
  let response: Response;
  try {
    response = await opts.fetch(url);
  } catch (e) {
    // Browsers report CORS refusals and offline networks alike as a bare TypeError.
    const detail = (e as Error)?.message || String(e);
    throw new ModelError(
      opts.file,
      `${prefix}could not be downloaded from ${url}: ${detail} (network error, or the server does not allow cross-origin requests)`,
      'FETCH',
    );
  }
  if (!response.ok) {
    const status = `HTTP ${response.status}${response.statusText ? ` ${response.statusText}` : ''}`;
    throw new ModelError(opts.file, `${prefix}could not be downloaded from ${url}: ${status}`, opts.httpErrorCode ?? 'FETCH');
  }
  const header = response.headers.get('content-length');
  const total = header !== null && /^\d+$/.test(header) ? Number(header) : null;
  if (total !== null) checkFileSize(opts.file, total, opts.what ? `${opts.what} is` : 'is');
  opts.onBytes?.(0, total);

  if (!response.body) {
    // No streaming (old engines, some fetch mocks): one read, no intermediate progress.
    const bytes = new Uint8Array(await response.arrayBuffer());
    checkFileSize(opts.file, bytes.length, opts.what ? `${opts.what} is` : 'is');
    opts.onBytes?.(bytes.length, total);
    return bytes;
  }

  const reader = response.body.getReader();
  const chunks: Uint8Array[] = [];
  let received = 0;
  try {
    for (;;) {
      const { done, value } = await reader.read();
      if (done) break;
      chunks.push(value);
      received += value.length;
      // Content-Length can be missing or wrong (compression), so enforce the limit while streaming.
      if (received > LIMITS.maxFileBytes) {
        await reader.cancel().catch(() => undefined);
        throw new ModelError(
          opts.file,
          `${prefix}is over ${formatBytes(LIMITS.maxFileBytes)}; Patina loads files up to ${formatBytes(LIMITS.maxFileBytes)}`,
          'TOO_LARGE',
        );
      }
      opts.onBytes?.(received, total);
    }
  } catch (e) {
    if (e instanceof ModelError) throw e;
    throw new ModelError(opts.file, `${prefix}download from ${url} broke off: ${(e as Error)?.message ?? e}`, 'FETCH');
  }
  if (chunks.length === 1) return chunks[0];
  const bytes = new Uint8Array(received);
  let offset = 0;
  for (const c of chunks) {
    bytes.set(c, offset);
    offset += c.length;
  }
  return bytes;
}
