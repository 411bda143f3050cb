import { describe, expect, it } from 'vitest';
import { LAYER_PARAMS, defaults, type Params } from '../../../src/params/schema';
import { isAnimated } from '../../../src/params/animation';

const flowing = (over: Partial<Params> = {}): Params => ({ ...defaults(), noiseFlow: [0.1, 0, 0], ...over });

describe('isAnimated', () => {
  it('flowing noise animates only where the noise is shown: each layer switch, a study, a pipeline view', () => {
    expect(isAnimated(flowing())).toBe(false);
    for (const id of LAYER_PARAMS) expect(isAnimated(flowing({ [id]: true })), id).toBe(true);
    expect(isAnimated(flowing({ study: 'clouds' }))).toBe(true);
    expect(isAnimated(flowing({ debugView: 'fbm' }))).toBe(true);
    expect(isAnimated({ ...defaults(), dirtOn: true })).toBe(false); // still noise
  });

  it('water animates with flow or churn; nothing animates paused or at speed 0', () => {
    expect(isAnimated({ ...defaults(), study: 'water' })).toBe(true);
    expect(isAnimated({ ...defaults(), study: 'water', waterFlow: 0, waterSpeed: 0 })).toBe(false);
    expect(isAnimated(flowing({ dirtOn: true, play: false }))).toBe(false);
    expect(isAnimated(flowing({ dirtOn: true, timeSpeed: 0 }))).toBe(false);
  });
});
