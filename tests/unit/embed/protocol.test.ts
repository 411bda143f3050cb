import { describe, expect, it } from 'vitest';
import { PARAMS } from '../../../src/params/schema';
import { PRESETS } from '../../../src/params/presets';
import { OriginPolicy, checkStrict, parseRequest } from '../../../src/embed/protocol';

const req = (o: Record<string, unknown>) => ({ api: 'patina', version: 1, id: 'r1', ...o });
const num = PARAMS.find((p) => p.type === 'number' && !p.integer)!;
const int = PARAMS.find((p) => p.type === 'number' && p.integer);
const bool = PARAMS.find((p) => p.type === 'boolean')!;

describe('postMessage protocol', () => {
  it('accepts each request type', () => {
    if (num.type !== 'number') throw new Error();
    expect(parseRequest(req({ type: 'set', params: { [num.id]: num.min, [bool.id]: true } }))).toEqual({
      ok: true, request: { id: 'r1', type: 'set', params: { [num.id]: num.min, [bool.id]: true } },
    });
    expect(parseRequest(req({ type: 'get' })).ok).toBe(true);
    expect(parseRequest(req({ type: 'preset', name: PRESETS[0].id })).ok).toBe(true);
    expect(parseRequest(req({ type: 'load', url: 'models/vase.glb' })).ok).toBe(true);
    expect(parseRequest(req({ type: 'load', url: 'https://example.com/a.glb' })).ok).toBe(true);
    expect(parseRequest(req({ type: 'camera' }))).toEqual({ ok: true, request: { id: 'r1', type: 'camera', camera: null } });
    expect(parseRequest(req({ type: 'camera', camera: 'home' })).ok).toBe(true);
    expect(parseRequest(req({ type: 'camera', camera: { yaw: 400, pitch: -10, target: [0, 1, 0] } })).ok).toBe(true);
    expect(parseRequest(req({ type: 'screenshot', scale: 2 }))).toEqual({ ok: true, request: { id: 'r1', type: 'screenshot', scale: 2 } });
    expect(parseRequest({ ...req({ type: 'get' }), id: 7 }).ok).toBe(true);
  });

  const bad: [string, unknown, RegExp][] = [
    ['a string', 'hello', /object/],
    ['null', null, /object/],
    ['an array', [1], /object/],
    ['no api marker', { version: 1, id: 'x', type: 'get' }, /api/],
    ['another version', req({ version: 2, type: 'get' }), /version/],
    ['no id', { api: 'patina', version: 1, type: 'get' }, /id/],
    ['an object id', req({ id: { a: 1 }, type: 'get' }), /id/],
    ['an unknown type', req({ type: 'eval', code: 'alert(1)' }), /unknown request type/],
    ['a prototype-named type', req({ type: 'constructor' }), /unknown request type/],
    ['an unknown key', req({ type: 'get', extra: 1 }), /unknown key "extra"/],
    ['an unknown parameter', req({ type: 'set', params: { nope: 1 } }), /unknown parameter "nope"/],
    ['a wrong type', req({ type: 'set', params: { [num.id]: 'high' } }), /number/],
    ['out of range (no clamping)', req({ type: 'set', params: { [num.id]: 1e9 } }), /out of range/],
    ['params not an object', req({ type: 'set', params: 'roughness=1' }), /object/],
    ['empty params', req({ type: 'set', params: {} }), /empty/],
    ['an unknown preset', req({ type: 'preset', name: 'nope' }), /unknown preset/],
    ['a javascript: URL', req({ type: 'load', url: 'javascript:alert(1)' }), /http/],
    ['a data: URL', req({ type: 'load', url: 'data:text/html,hi' }), /http/],
    ['a screenshot too big', req({ type: 'screenshot', scale: 16 }), /scale/],
    ['a screenshot scale string', req({ type: 'screenshot', scale: '2' }), /scale/],
    ['a camera out of range', req({ type: 'camera', camera: { pitch: 120 } }), /out of range/],
    ['a camera unknown key', req({ type: 'camera', camera: { zoom: 2 } }), /unknown camera key/],
    ['a camera bad target', req({ type: 'camera', camera: { target: [0, 0] } }), /target/],
    ['a camera target far away (no clamping)', req({ type: 'camera', camera: { target: [0, 0, 2000] } }), /between -1000 and 1000/],
    ['a camera yaw that is nonsense', req({ type: 'camera', camera: { yaw: 1e300 } }), /out of range/],
    ['a file: URL', req({ type: 'load', url: 'file:///etc/passwd' }), /http/],
  ];
  for (const [what, msg, error] of bad) {
    it(`refuses ${what}`, () => {
      const r = parseRequest(msg);
      expect(r.ok).toBe(false);
      if (!r.ok) expect(r.error).toMatch(error);
    });
  }

  it('echoes the id of a refused request when it has a valid one', () => {
    expect(parseRequest(req({ type: 'nope' }))).toMatchObject({ ok: false, id: 'r1' });
    expect(parseRequest('x')).toMatchObject({ ok: false, id: null });
  });

  it('integer parameters refuse fractions', () => {
    if (!int || int.type !== 'number') return;
    expect(checkStrict({ [int.id]: int.min + 0.5 })).toMatch(/integer/);
    expect(checkStrict({ [int.id]: int.min })).toBeNull();
  });
});

describe('origin policy', () => {
  it('by default accepts only the parent origin', () => {
    const p = new OriginPolicy('http://host.example:8080');
    expect(p.accepts('http://host.example:8080')).toBe(true);
    expect(p.accepts('http://evil.example')).toBe(false);
    expect(p.accepts('null')).toBe(false);
    expect(p.eventTargets()).toEqual(['http://host.example:8080']);
  });

  it('learns the parent origin from its first message when the browser did not tell', () => {
    const p = new OriginPolicy(null);
    expect(p.eventTargets()).toEqual([]);
    expect(p.accepts('https://a.example')).toBe(true);
    p.learn('https://a.example');
    expect(p.accepts('https://b.example')).toBe(false);
    expect(p.eventTargets()).toEqual(['https://a.example']);
  });

  it('allowOrigin narrows: a parent outside the list is refused', () => {
    const p = new OriginPolicy('https://a.example', ['https://b.example']);
    expect(p.accepts('https://a.example')).toBe(false);
    expect(p.accepts('https://b.example')).toBe(false);
    expect(p.eventTargets()).toEqual([]);
    const q = new OriginPolicy(null, ['https://b.example', 'https://c.example']);
    expect(q.accepts('https://c.example')).toBe(true);
    expect(q.accepts('https://d.example')).toBe(false);
    expect(q.eventTargets()).toEqual(['https://b.example', 'https://c.example']);
  });
});
