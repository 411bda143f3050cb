import { describe, expect, it } from 'vitest';
import { readTourLink, tourQuery } from '../../../src/tours/tour-link';

const read = (q: string) => readTourLink(new URLSearchParams(q));

describe('readTourLink', () => {
  it('reads ?tour=<chapter>&step=<n>, step 1 when absent', () => {
    expect(read('tour=3&step=2')).toEqual({ link: { chapter: 3, step: 2 }, warning: null });
    expect(read('tour=1')).toEqual({ link: { chapter: 1, step: 1 }, warning: null });
    expect(read('preset=fig17a')).toEqual({ link: null, warning: null });
  });

  it('warns about malformed keys', () => {
    expect(read('tour=x').link).toBeNull();
    expect(read('tour=x').warning).toMatch(/tour="x"/);
    expect(read('tour=2&step=0')).toEqual({ link: { chapter: 2, step: 1 }, warning: expect.stringMatching(/step="0"/) });
    expect(read('tour=-1').link).toBeNull();
  });

  it('round-trips through tourQuery', () => {
    expect(read(tourQuery({ chapter: 2, step: 3 }).slice(1)).link).toEqual({ chapter: 2, step: 3 });
  });
});
