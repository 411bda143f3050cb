import { describe, expect, it } from 'vitest';
import { coveredLeft, coveredRight, coveredTop, type Rect } from '../../../src/ui/view-insets';

const rect = (left: number, top: number, width: number, height: number): Rect => ({ left, top, width, height, right: left + width, bottom: top + height });

describe('coveredLeft', () => {
  const canvas = rect(0, 0, 1100, 640);
  it('counts a panel in the left half from the canvas edge to its right edge', () => {
    expect(coveredLeft(rect(8, 84, 440, 500), canvas)).toBe(448);
  });
  it('ignores a panel reaching past the middle, a hidden one and one beside the canvas', () => {
    expect(coveredLeft(rect(8, 84, 600, 500), canvas)).toBe(0);
    expect(coveredLeft(null, canvas)).toBe(0);
    expect(coveredLeft(rect(8, 700, 440, 100), canvas)).toBe(0);
  });
});

describe('coveredRight', () => {
  const canvas = rect(0, 0, 1100, 640);

  it('a desktop panel on the right covers from its left edge to the canvas edge', () => {
    expect(coveredRight(rect(792, 8, 300, 600), canvas)).toBe(308);
  });

  it('hidden, collapsed (null), empty, or a bottom sheet covers nothing', () => {
    expect(coveredRight(null, canvas)).toBe(0);
    expect(coveredRight(rect(0, 0, 0, 0), canvas)).toBe(0);
    expect(coveredRight(rect(8, 400, 1084, 232), canvas)).toBe(0); // phone layout: spans the width
  });

  it('a panel outside the canvas covers nothing', () => {
    expect(coveredRight(rect(792, 700, 300, 100), canvas)).toBe(0);
    expect(coveredRight(rect(1200, 8, 300, 600), canvas)).toBe(0);
  });
});

describe('coveredTop', () => {
  const canvas = rect(0, 0, 960, 600);
  it('counts the toolbar beside a side panel, not on a phone layout', () => {
    expect(coveredTop(rect(8, 8, 628, 100), canvas, 308)).toBe(108);
    expect(coveredTop(rect(8, 8, 628, 100), canvas, 0)).toBe(0);
    expect(coveredTop(null, canvas, 308)).toBe(0);
  });
  it('never more than half the canvas', () => {
    expect(coveredTop(rect(0, 0, 900, 500), canvas, 300)).toBe(300);
  });
});
