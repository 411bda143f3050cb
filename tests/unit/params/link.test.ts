import { describe, expect, it } from 'vitest';
import { PARAMS, defaults, type Params } from '../../../src/params/schema';
import { PRESETS } from '../../../src/params/presets';
import { queryString, readUrl, writeUrl, type ShareState } from '../../../src/params/link';
import { otherValue, setValue, valueOf } from '../helpers/params';

const state = (params: Params, extra: Partial<ShareState> = {}): ShareState => ({ params, model: 'teapot', camera: null, preset: null, ...extra });

describe('link ↔ state', () => {
  it('the defaults give an empty query', () => {
    expect(queryString(writeUrl(new URLSearchParams(), state(defaults()), { defaultModel: 'teapot' }))).toBe('');
  });

  it('every parameter round-trips through the URL (one at a time and all at once)', () => {
    const all = defaults();
    PARAMS.forEach((def, k) => {
      const p = defaults();
      setValue(p, def.id, otherValue(def, k));
      setValue(all, def.id, p[def.id]);
      const q = writeUrl(new URLSearchParams(), state(p), { defaultModel: 'teapot' });
      expect([...q.keys()], def.id).toEqual([def.id]);
      expect(readUrl(new URLSearchParams(queryString(q))).params, def.id).toEqual(p);
    });
    const q = writeUrl(new URLSearchParams(), state(all), { defaultModel: 'teapot' });
    const back = readUrl(new URLSearchParams(queryString(q)));
    expect(back.warnings).toEqual([]);
    expect(back.params).toEqual(all);
  });

  it('keeps keys it does not own (embed, zoom, anything else) and drops the bg colour alias', () => {
    const q = writeUrl(new URLSearchParams('embed=1&zoom=0&utm=x&bg=ff0000&roughness=0.9'), state(defaults()), { defaultModel: 'teapot' });
    expect(q.get('embed')).toBe('1');
    expect(q.get('zoom')).toBe('0');
    expect(q.get('utm')).toBe('x');
    expect(q.has('bg')).toBe(false);
    expect(q.has('roughness')).toBe(false);
    expect(writeUrl(new URLSearchParams('bg=transparent'), state(defaults())).get('bg')).toBe('transparent');
  });

  it('model: the default is implied, others are written', () => {
    expect(writeUrl(new URLSearchParams(), state(defaults(), { model: 'teapot' }), { defaultModel: 'teapot' }).has('model')).toBe(false);
    const q = writeUrl(new URLSearchParams(), state(defaults(), { model: 'models/vase.glb' }), { defaultModel: 'teapot' });
    expect(readUrl(q).model).toBe('models/vase.glb');
    expect(readUrl(new URLSearchParams()).model).toBeNull();
  });

  it('camera round-trips to 1e-4', () => {
    const cam = { yaw: -33.123456, pitch: 12.5, distance: 2.75, target: [0.1, -0.2, 0.3] as [number, number, number] };
    const q = writeUrl(new URLSearchParams(), state(defaults(), { camera: cam }));
    expect(q.get('cam')).toBe('-33.1235,12.5,2.75,0.1,-0.2,0.3');
    const read = readUrl(q);
    const back = read.camera!;
    expect(back.yaw).toBeCloseTo(cam.yaw, 3);
    expect(back.target).toEqual(cam.target);
    expect(read.warnings).toEqual([]);
  });

  it('a camera out of range is clamped with a warning that names the fields', () => {
    const r = readUrl(new URLSearchParams('cam=0,200,0.01,0,0,5000'));
    expect(r.camera).toEqual({ yaw: 0, pitch: 89, distance: 0.3, target: [0, 0, 1000] });
    expect(r.warnings).toHaveLength(1);
    expect(r.warnings[0]).toMatch(/pitch, distance, target/);
  });

  it('?preset= applies the preset and explicit parameters override it', () => {
    const preset = PRESETS.find((p) => Object.keys(p.params).length > 0)!;
    const read = readUrl(new URLSearchParams(`preset=${preset.id}`));
    expect(read.preset).toBe(preset.id);
    for (const [id, value] of Object.entries(preset.params)) expect(valueOf(read.params, id), id).toEqual(value);
    expect(read.model).toBe(preset.model ?? null);
    // An explicit value for one of the preset's parameters wins.
    const [id, value] = Object.entries(preset.params)[0];
    const def = PARAMS.find((p) => p.id === id)!;
    const p = { ...read.params, [id]: otherValue(def, JSON.stringify(value) === JSON.stringify(otherValue(def, 0)) ? 1 : 0) } as Params;
    const q = writeUrl(new URLSearchParams(), { params: p, model: read.model, camera: null, preset: preset.id });
    expect(q.has(id)).toBe(true);
    expect(readUrl(q).params).toEqual(p);
    expect(readUrl(new URLSearchParams(`preset=${preset.id}&model=vase`)).model).toBe('vase');
  });

  it('with a preset, a parameter reset to its default survives the round trip', () => {
    const d = defaults();
    const differs = ([id, v]: [string, unknown]) => JSON.stringify(valueOf(d, id)) !== JSON.stringify(v);
    const preset = PRESETS.find((p) => Object.entries(p.params).some(differs))!;
    const [id] = Object.entries(preset.params).find(differs)!;
    const def = PARAMS.find((p) => p.id === id)!;
    const p = readUrl(new URLSearchParams(`preset=${preset.id}`)).params;
    setValue(p, def.id, d[def.id]);
    const q = writeUrl(new URLSearchParams(), state(p, { preset: preset.id, model: preset.model ?? 'teapot' }), { defaultModel: 'teapot' });
    expect(q.has(id)).toBe(true);
    expect(q.has('model')).toBe(false); // implied by the preset (or the default)
    expect(readUrl(q).params).toEqual(p);
  });

  it('bad values are ignored with a warning, out-of-range numbers clamped with a warning', () => {
    const num = PARAMS.find((p) => p.type === 'number')!;
    if (num.type !== 'number') throw new Error('no number');
    const bool = PARAMS.find((p) => p.type === 'boolean')!;
    const r = readUrl(new URLSearchParams(`${num.id}=abc&${bool.id}=maybe&preset=nope&cam=1,2`));
    expect(r.params).toEqual(defaults());
    expect(r.warnings).toHaveLength(4);
    const c = readUrl(new URLSearchParams(`${num.id}=${num.max + 1000}`));
    expect(c.params[num.id]).toBe(num.max);
    expect(c.warnings.join()).toMatch(/range/);
  });
});
