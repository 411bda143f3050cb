// Unit tests of src/tours/tours.ts: every step names a real preset and control, quotes the
// thesis verbatim, and its check is not met by the step itself but is met by its solution.
import { existsSync, readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { TOURS, tourByChapter } from '../../../src/tours/tours';
import { PRESET_BY_ID, presetParams } from '../../../src/params/presets';
import { PARAMS, type Params } from '../../../src/params/schema';
import { checkPartial } from '../../../src/params/validate';

const REFERENCE = '/work/shared/reference/000_b073d24bd68b0ab1.txt';
const steps = TOURS.flatMap((t) => t.steps.map((s, i) => ({ chapter: t.chapter, n: i + 1, s })));

describe('tours', () => {
  it('has one tour per thesis chapter 1–3, each with a few steps', () => {
    expect(TOURS.map((t) => t.chapter)).toEqual([1, 2, 3]);
    for (const t of TOURS) expect(t.steps.length).toBeGreaterThanOrEqual(3);
    expect(tourByChapter(2)?.title).toMatch(/rendering/i);
    expect(tourByChapter(4)).toBeUndefined();
  });

  it.each(steps)('chapter $chapter step $n names a preset, a control and valid parameters', ({ s }) => {
    expect(PRESET_BY_ID.has(s.preset), s.preset).toBe(true);
    expect(PARAMS.some((p) => p.id === s.focus), s.focus).toBe(true);
    for (const partial of [s.params ?? {}, s.solution]) {
      const checked = checkPartial(partial);
      expect(checked.errors).toEqual([]);
      expect(checked.clamped).toEqual([]);
    }
    expect(s.quote.en.length).toBeGreaterThan(20);
    expect(s.task.length).toBeGreaterThan(20);
  });

  it.each(steps)('chapter $chapter step $n: the check is open after the step and met by its solution', ({ s }) => {
    const start: Params = { ...presetParams(PRESET_BY_ID.get(s.preset)!), ...s.params };
    expect(s.done(start)).toBe(false);
    expect(s.done({ ...start, ...s.solution })).toBe(true);
  });

  it.runIf(existsSync(REFERENCE)).each(steps)('chapter $chapter step $n quotes the thesis verbatim', ({ s }) => {
    expect(readFileSync(REFERENCE, 'utf8')).toContain(s.quote.pt);
  });
});
