import { describe, expect, it } from 'vitest';
import { PARAMS, defaults, type ParamDef, type ParamValue, type Params } from '../../src/params/schema';
import { PRESETS } from '../../src/params/presets';
import {
  RESERVED_KEYS, checkModelRef, decodeCamera, encodeCamera, queryString, readPageOptions, readUrl, writeUrl,
  type ShareState,
} from '../../src/params/url';

/** A valid value different from the default, for every kind of parameter (schema-generic). */
function otherValue(def: ParamDef, k = 0): ParamValue {
  switch (def.type) {
    case 'number': {
      const span = def.max - def.min;
      let v = def.min + span * (k % 2 ? 0.3 : 0.7);
      if (def.integer) v = Math.round(v);
      if (v === def.default) v = def.default === def.max ? def.min : def.max;
      return v;
    }
    case 'boolean':
      return !def.default;
    case 'color':
      return def.default === '#123abc' ? '#456def' : '#123abc';
    case 'enum':
      return def.options.find((o) => o.value !== def.default)?.value ?? def.default;
    case 'vec3':
      return [def.min, def.max, (def.min + def.max) / 2 + def.step] as [number, number, number];
  }
}

const state = (params: Params, extra: Partial<ShareState> = {}): ShareState => ({ params, model: 'teapot', camera: null, preset: null, ...extra });

describe('URL state', () => {
  it('the defaults give an empty query', () => {
    expect(queryString(writeUrl(new URLSearchParams(), state(defaults()), { defaultModel: 'teapot' }))).toBe('');
  });

  it('every parameter round-trips through the URL (one at a time and all at once)', () => {
    const all = defaults();
    PARAMS.forEach((def, k) => {
      const p = defaults();
      p[def.id] = otherValue(def, k);
      all[def.id] = p[def.id];
      const q = writeUrl(new URLSearchParams(), state(p), { defaultModel: 'teapot' });
      expect([...q.keys()], def.id).toEqual([def.id]);
      expect(readUrl(new URLSearchParams(queryString(q))).params, def.id).toEqual(p);
    });
    const q = writeUrl(new URLSearchParams(), state(all), { defaultModel: 'teapot' });
    const back = readUrl(new URLSearchParams(queryString(q)));
    expect(back.warnings).toEqual([]);
    expect(back.params).toEqual(all);
  });

  it('encodes booleans as 1/0, colours without #, vec3 as x,y,z', () => {
    const bool = PARAMS.find((p) => p.type === 'boolean')!;
    const color = PARAMS.find((p) => p.type === 'color')!;
    const vec = PARAMS.find((p) => p.type === 'vec3')!;
    const p = defaults();
    p[bool.id] = !bool.default;
    p[color.id] = '#a1b2c3';
    p[vec.id] = [1, -2.5, 3];
    const q = queryString(writeUrl(new URLSearchParams(), state(p), { defaultModel: 'teapot' }));
    expect(q).toContain(`${bool.id}=${bool.default ? 0 : 1}`);
    expect(q).toContain(`${color.id}=a1b2c3`);
    expect(q).toContain(`${vec.id}=1,-2.5,3`);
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
    const back = readUrl(q).camera!;
    expect(back.yaw).toBeCloseTo(cam.yaw, 3);
    expect(back.target).toEqual(cam.target);
    expect(decodeCamera('1,2,3').ok).toBe(false);
    expect(decodeCamera('0,200,0.01,0,0,0')).toEqual({ ok: true, camera: { yaw: 0, pitch: 89, distance: 0.3, target: [0, 0, 0] } });
    expect(encodeCamera({ yaw: -0.00001, pitch: 0, distance: 3, target: [0, 0, 0] })).toBe('0,0,3,0,0,0');
  });

  it('?preset= applies the preset and explicit parameters override it', () => {
    const preset = PRESETS.find((p) => Object.keys(p.params).length > 0)!;
    const read = readUrl(new URLSearchParams(`preset=${preset.id}`));
    expect(read.preset).toBe(preset.id);
    for (const [id, value] of Object.entries(preset.params)) expect(read.params[id], id).toEqual(value);
    expect(read.model).toBe(preset.model ?? null);
    // An explicit value for one of the preset's parameters wins.
    const [id, value] = Object.entries(preset.params)[0];
    const def = PARAMS.find((p) => p.id === id)!;
    const p = { ...read.params, [id]: otherValue(def, JSON.stringify(value) === JSON.stringify(otherValue(def, 0)) ? 1 : 0) };
    const q = writeUrl(new URLSearchParams(), { params: p, model: read.model, camera: null, preset: preset.id });
    expect(q.has(id)).toBe(true);
    expect(readUrl(q).params).toEqual(p);
    expect(readUrl(new URLSearchParams(`preset=${preset.id}&model=vase`)).model).toBe('vase');
  });

  it('with a preset, a parameter reset to its default survives the round trip', () => {
    const preset = PRESETS.find((p) => Object.entries(p.params).some(([id, v]) => JSON.stringify(defaults()[id]) !== JSON.stringify(v)))!;
    const [id] = Object.entries(preset.params).find(([pid, v]) => JSON.stringify(defaults()[pid]) !== JSON.stringify(v))!;
    const p = readUrl(new URLSearchParams(`preset=${preset.id}`)).params;
    p[id] = defaults()[id];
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
    expect(readUrl(new URLSearchParams(`${num.id}=0x10`)).params[num.id]).toBe(num.default);
    expect(readUrl(new URLSearchParams(`${num.id}=`)).params[num.id]).toBe(num.default);
  });

  it('bg=<hex> sets the background colour, bg=transparent is a page option', () => {
    expect(readUrl(new URLSearchParams('bg=204060')).params.background).toBe('#204060');
    expect(readUrl(new URLSearchParams('bg=fff')).params.background).toBe('#ffffff');
    expect(readUrl(new URLSearchParams('bg=transparent')).params.background).toBe(defaults().background);
    expect(readUrl(new URLSearchParams('bg=zzz')).warnings).toHaveLength(1);
    expect(readPageOptions(new URLSearchParams('bg=transparent')).transparent).toBe(true);
  });

  it('page options: embed, controls, zoom, allowOrigin', () => {
    const o = readPageOptions(new URLSearchParams('embed=1&controls=0&zoom=0&allowOrigin=https://a.example:443/x,http://b.example:8080&allowOrigin=javascript:alert(1)'));
    expect(o).toMatchObject({ embed: true, controls: false, zoom: false, allowOrigins: ['https://a.example', 'http://b.example:8080'] });
    expect(o.warnings).toHaveLength(1);
    expect(readPageOptions(new URLSearchParams())).toMatchObject({ embed: false, controls: true, zoom: true, transparent: false, allowOrigins: [] });
  });

  it('no schema id takes a reserved query key', () => {
    for (const p of PARAMS) expect(RESERVED_KEYS, p.id).not.toContain(p.id);
  });

  it('model references: bundled ids, relative and http(s) URLs only', () => {
    for (const ok of ['teapot', 'models/vase.glb', '../x.gltf', 'https://example.com/a.glb', '//cdn.example/a.glb']) expect(checkModelRef(ok), ok).toBeNull();
    for (const bad of ['javascript:alert(1)', 'data:model/gltf-binary;base64,AA', 'file:///etc/passwd', 'blob:x', '', 42, 'a\nb', 'x'.repeat(3000)]) {
      expect(checkModelRef(bad), String(bad)).not.toBeNull();
    }
  });
});
