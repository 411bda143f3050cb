import { describe, expect, it } from 'vitest';
import { PARAMS, defaults } from '../../../src/params/schema';
import { PRESETS } from '../../../src/params/presets';
import { MAX_SETTINGS_BYTES, SETTINGS_FORMAT, parseSettings, serializeSettings } from '../../../src/params/settings-file';
import { setValue } from '../helpers/params';

const num = PARAMS.find((p) => p.type === 'number')!;
const color = PARAMS.find((p) => p.type === 'color')!;
const file = (over: Record<string, unknown> = {}, params: Record<string, unknown> = {}) =>
  JSON.stringify({ format: SETTINGS_FORMAT, version: 1, params: { ...defaults(), ...params }, model: 'teapot', camera: null, preset: null, ...over });

describe('settings file', () => {
  it('round-trips every parameter, the model, the camera and the preset', () => {
    const params = defaults();
    if (num.type === 'number') setValue(params, num.id, num.min);
    setValue(params, color.id, '#abcdef');
    const settings = { params, model: 'models/vase.glb', camera: { yaw: 10, pitch: -20, distance: 4, target: [0.1, 0.2, 0.3] as [number, number, number], fovY: 45 }, preset: PRESETS[0].id, height: 'float height(vec3 p) {\n  return fbm(p);\n}' };
    const text = serializeSettings(settings);
    expect(JSON.parse(text).params).toHaveProperty(PARAMS[PARAMS.length - 1].id);
    const back = parseSettings(text);
    expect(back).toEqual({ ok: true, settings, clamped: [] });
  });

  it('carries the height function; one that reaches out of its function rejects the file', () => {
    const plain = parseSettings(file());
    expect(plain.ok && plain.settings.height).toBeNull();
    const bad = parseSettings(file({ height: 'float height(vec3 p) {\n  return 0.0;\n}\nuniform float u_x;' }));
    expect(bad.ok).toBe(false);
    expect(!bad.ok && bad.errors.join()).toMatch(/height, line 4/);
    expect(parseSettings(file({ height: 3 })).ok).toBe(false);
  });

  it('parameters the file does not mention take their defaults (older files)', () => {
    const r = parseSettings(JSON.stringify({ format: SETTINGS_FORMAT, version: 1, params: { [color.id]: '#010203' } }));
    expect(r.ok && r.settings.params).toEqual({ ...defaults(), [color.id]: '#010203' });
  });

  it('clamps out-of-range numbers and the camera, and says which', () => {
    if (num.type !== 'number') throw new Error('no number');
    const r = parseSettings(file({ camera: { yaw: 0, pitch: 300, distance: 1, target: [0, 0, 0] } }, { [num.id]: num.max * 10 + 100 }));
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    expect(r.settings.params[num.id]).toBe(num.max);
    expect(r.settings.camera?.pitch).toBe(89);
    expect(r.clamped).toEqual([num.id, 'camera']);
  });

  it('a camera within range is not reported as clamped; a far target is clamped to the camera limit', () => {
    const inRange = parseSettings(file({ camera: { yaw: 400, pitch: 10, distance: 3, target: [0, 0, 0] } }));
    expect(inRange.ok && inRange.clamped).toEqual([]);
    expect(inRange.ok && inRange.settings.camera?.yaw).toBe(40);
    const far = parseSettings(file({ camera: { yaw: 0, pitch: 0, distance: 3, target: [0, 5000, 0] } }));
    expect(far.ok && far.settings.camera?.target).toEqual([0, 1000, 0]);
    expect(far.ok && far.clamped).toEqual(['camera']);
  });

  const hostile: [string, string][] = [
    ['not JSON', '{"format": "patina-settings", '],
    ['an array', '[1,2,3]'],
    ['a string', '"hello"'],
    ['another format', JSON.stringify({ format: 'other', version: 1, params: {} })],
    ['a future version', file({ version: 2 })],
    ['an unknown top-level key', file({ script: 'alert(1)' })],
    ['no params', JSON.stringify({ format: SETTINGS_FORMAT, version: 1 })],
    ['params as an array', file({ params: [1, 2] })],
    ['an unknown parameter', file({}, { evil: 1 })],
    ['__proto__ pollution', `{"format":"${SETTINGS_FORMAT}","version":1,"params":{"__proto__":{"polluted":1}}}`],
    ['a wrong type', file({}, { [num.id]: '0.5' })],
    ['a colour that is not hex', file({}, { [color.id]: 'javascript:alert(1)' })],
    ['NaN-ish number', file({}, { [num.id]: null })],
    ['a javascript: model', file({ model: 'javascript:alert(1)' })],
    ['a data: model', file({ model: 'data:model/gltf-binary;base64,AAAA' })],
    ['a model that is not a string', file({ model: { url: 'x' } })],
    ['a camera with strings', file({ camera: { yaw: '1', pitch: 0, distance: 3, target: [0, 0, 0] } })],
    ['a camera with extra keys', file({ camera: { yaw: 1, pitch: 0, distance: 3, target: [0, 0, 0], eval: 'x' } })],
    ['a camera without a target', file({ camera: { yaw: 1, pitch: 0, distance: 3 } })],
    ['a camera with an infinite target', file({ camera: { yaw: 1, pitch: 0, distance: 3, target: [0, 0, 1e309] } })],
    ['an unknown preset', file({ preset: 'nope' })],
    ['a huge file', `${file()}${' '.repeat(MAX_SETTINGS_BYTES)}`],
  ];
  for (const [what, text] of hostile) {
    it(`rejects ${what} with a reason`, () => {
      const r = parseSettings(text);
      expect(r.ok).toBe(false);
      if (!r.ok) expect(r.errors.join(' ').length).toBeGreaterThan(5);
      expect(({} as Record<string, unknown>).polluted).toBeUndefined();
    });
  }
});
