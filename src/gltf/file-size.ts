// The file-size limit and how sizes are written in messages. Its own module because the
// downloader (first paint) needs it and the container checks (the lazy reader) do too.

import { LIMITS, ModelError } from './asset';

export function formatBytes(n: number): string {
  if (n < 1024) return `${n} bytes`;
  if (n < 1024 * 1024) return `${(n / 1024).toFixed(1)} KB`;
  return `${(n / (1024 * 1024)).toFixed(1)} MB`;
}

/** Refuses files over LIMITS.maxFileBytes before they are read any further. */
export function checkFileSize(file: string, byteLength: number, what = 'is'): void {
  if (byteLength > LIMITS.maxFileBytes) {
    throw new ModelError(
      file,
      `${what} ${formatBytes(byteLength)}; Patina loads files up to ${formatBytes(LIMITS.maxFileBytes)}`,
      'TOO_LARGE',
    );
  }
}
