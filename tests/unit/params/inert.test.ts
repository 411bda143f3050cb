import { describe, expect, it } from 'vitest';
import { inertReason, proceduralActive, sweepWarnings, switchesOf } from '../../../src/params/inert';
import { parseSweepSpec } from '../../../src/params/compare-spec';
import { defaults, PARAMS, type ParamId, type Params } from '../../../src/params/schema';

const look = (p: Partial<Params> = {}): Params => ({ ...defaults(), ...p });

describe('switchesOf', () => {
  it("finds a parameter's own switch and its group's", () => {
    expect(switchesOf('bumpThreshold').map((s) => s.id)).toEqual(['bumpThresholdOn', 'bumpOn']);
    expect(switchesOf('dirtAmount').map((s) => s.id)).toEqual(['dirtOn']);
    expect(switchesOf('light2Intensity').map((s) => s.id)).toEqual(['light2On']);
    expect(switchesOf('bumpOn')).toEqual([]); // a switch is not its own
    expect(switchesOf('roughness')).toEqual([]); // Material has no …On switch
  });

  it('every switch it names is a boolean parameter', () => {
    for (const p of PARAMS) for (const s of switchesOf(p.id)) expect(s.type, `${p.id} → ${s.id}`).toBe('boolean');
  });
});

describe('inertReason', () => {
  it('names the switch that is off', () => {
    expect(inertReason('bumpThreshold', look({ bumpOn: true, bumpThresholdOn: false }))).toBe('bumpThresholdOn (Bump › Clamp with threshold) is off');
    expect(inertReason('bumpThreshold', look({ bumpOn: true, bumpThresholdOn: true }))).toBeNull();
    expect(inertReason('dirtAmount', look({ dirtOn: false }))).toMatch(/^dirtOn \(Dirt › .+\) is off$/);
    expect(inertReason('bumpThreshold', look({ bumpOn: false, bumpThresholdOn: false }))).toMatch(/^bumpThresholdOn .* and bumpOn .* are off$/);
  });

  it('the noise matters only with the procedural block', () => {
    const none = look({ dirtOn: false, roughnessNoiseOn: false, albedoNoiseOn: false, metallicNoiseOn: false, bumpOn: false, reliefOn: false, debugView: 'final', study: 'none' });
    expect(proceduralActive(none)).toBe(false);
    expect(inertReason('octaves', none)).toMatch(/no procedural layer is on \(dirtOn, .*bumpOn.*\)/);
    expect(inertReason('octaves', { ...none, bumpOn: true })).toBeNull();
    expect(inertReason('octaves', { ...none, debugView: 'fbm' })).toBeNull();
    expect(inertReason('roughness' as ParamId, none)).toBeNull();
  });
});

describe('sweepWarnings', () => {
  const spec = (text: string) => {
    const p = parseSweepSpec(text);
    if (!p.ok) throw new Error(p.error);
    return p.spec;
  };

  it('warns of an axis whose switch is off in every tile, naming the switch', () => {
    const w = sweepWarnings(spec('bumpThreshold:0.3,0.2,0.1'), look({ bumpOn: true, bumpThresholdOn: false }));
    expect(w).toHaveLength(1);
    expect(w[0]).toMatch(/^bumpThreshold changes nothing here: bumpThresholdOn \(Bump › Clamp with threshold\) is off/);
  });

  it('says nothing when the parameter matters, or when the sweep turns its switch on in some tiles', () => {
    expect(sweepWarnings(spec('bumpThreshold:0.3,0.2,0.1'), look({ bumpOn: true, bumpThresholdOn: true }))).toEqual([]);
    expect(sweepWarnings(spec('bumpThreshold:0.3,0.1;bumpThresholdOn:0,1'), look({ bumpOn: true, bumpThresholdOn: false }))).toEqual([]);
    expect(sweepWarnings(spec('metallic:0,0.5,1;roughness:0.1,0.9'), look())).toEqual([]);
  });

  it('warns of each inert axis of a two-axis sheet', () => {
    const w = sweepWarnings(spec('dirtAmount:0.2,0.8;reliefAmount:0,1'), look({ dirtOn: false, reliefOn: false, bumpOn: true }));
    expect(w.map((x) => x.split(' ')[0])).toEqual(['dirtAmount', 'reliefAmount']);
  });
});
