// The progress reporter every loading step calls.

import { describe, expect, it } from 'vitest';
import { makeProgress } from '../../../src/gltf/types';

describe('makeProgress', () => {
  it('never goes backwards, stays within 0..1, and survives a throwing callback', () => {
    const seen: number[] = [];
    const progress = makeProgress((f) => {
      seen.push(f);
      if (seen.length === 2) throw new Error('broken progress bar');
    });
    for (const f of [0.2, 0.5, 0.3, Number.NaN, 7]) progress(f, 'step');
    expect(seen).toEqual([0.2, 0.5, 0.5, 0.5, 1]);
    expect(() => makeProgress()(0.5, 'no callback')).not.toThrow();
  });
});
