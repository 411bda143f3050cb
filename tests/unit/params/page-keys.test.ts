import { describe, expect, it } from 'vitest';
import { PARAMS } from '../../../src/params/schema';
import { EMBED_ONLY_KEYS, PAGE_KEYS, RESERVED_KEYS, WRITTEN_KEYS } from '../../../src/params/page-keys';

describe('page keys', () => {
  it('no schema id takes a reserved query key', () => {
    for (const p of PARAMS) expect(RESERVED_KEYS, p.id).not.toContain(p.id);
  });

  it('keys are unique and explained', () => {
    expect(new Set(RESERVED_KEYS).size).toBe(RESERVED_KEYS.length);
    for (const k of PAGE_KEYS) expect(k.meaning.length, k.key).toBeGreaterThan(5);
  });

  it('the derived lists equal the hand-kept lists they replaced', () => {
    // url.ts RESERVED_KEYS (plus waterRes, which the bench read without listing it; compare and sweep, the comparisons; height, the live height function; lab, tour and step, the noise lab and the tours).
    expect([...RESERVED_KEYS].sort()).toEqual(['model', 'cam', 'preset', 'embed', 'controls', 'zoom', 'bg', 'allowOrigin', 'bench', 'w', 'h', 't', 'waterRes', 'compare', 'sweep', 'height', 'lab', 'tour', 'step'].sort());
    // session.ts EMBED_ONLY_KEYS.
    expect(EMBED_ONLY_KEYS).toEqual(['embed', 'controls', 'zoom', 'allowOrigin', 'bg']);
    // url.ts writeUrl's owned keys besides the parameter ids.
    expect(WRITTEN_KEYS).toEqual(['model', 'cam', 'preset', 'height']);
  });
});
