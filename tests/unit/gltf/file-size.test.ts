// The file-size limit and its wording.

import { describe, expect, it } from 'vitest';
import { LIMITS, ModelError } from '../../../src/gltf/asset';
import { checkFileSize, formatBytes } from '../../../src/gltf/file-size';

describe('file sizes', () => {
  it('writes sizes in bytes, KB or MB', () => {
    expect([formatBytes(1000), formatBytes(1536), formatBytes(3 * 1024 * 1024)]).toEqual(['1000 bytes', '1.5 KB', '3.0 MB']);
  });

  it('refuses one byte over the limit with TOO_LARGE, and accepts the limit itself', () => {
    expect(() => checkFileSize('big.glb', LIMITS.maxFileBytes)).not.toThrow();
    let err: unknown;
    try {
      checkFileSize('big.glb', LIMITS.maxFileBytes + 1, 'buffer 0 is');
    } catch (e) {
      err = e;
    }
    expect(err).toBeInstanceOf(ModelError);
    expect((err as ModelError).code).toBe('TOO_LARGE');
    expect((err as ModelError).message).toBe('big.glb: buffer 0 is 512.0 MB; Patina loads files up to 512.0 MB');
  });
});
