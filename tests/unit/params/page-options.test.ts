import { describe, expect, it } from 'vitest';
import { normaliseOrigin, readPageOptions } from '../../../src/params/page-options';

describe('page options', () => {
  it('embed, controls, zoom, allowOrigin', () => {
    const o = readPageOptions(new URLSearchParams('embed=1&controls=0&zoom=0&allowOrigin=https://a.example:443/x,http://b.example:8080&allowOrigin=javascript:alert(1)'));
    expect(o).toMatchObject({ embed: true, controls: false, zoom: false, allowOrigins: ['https://a.example', 'http://b.example:8080'] });
    expect(o.warnings).toHaveLength(1);
    expect(readPageOptions(new URLSearchParams())).toMatchObject({ embed: false, controls: true, zoom: true, transparent: false, allowOrigins: [], time: null });
  });

  it('bg=transparent is a page option', () => {
    expect(readPageOptions(new URLSearchParams('bg=transparent')).transparent).toBe(true);
    expect(readPageOptions(new URLSearchParams('bg=ffffff')).transparent).toBe(false);
  });

  it('t=<seconds> freezes the clock; anything else is ignored with a warning', () => {
    expect(readPageOptions(new URLSearchParams('t=2.5')).time).toBe(2.5);
    for (const bad of ['-1', 'abc', '']) {
      const o = readPageOptions(new URLSearchParams(`t=${bad}`));
      expect(o.time, bad).toBeNull();
      expect(o.warnings, bad).toHaveLength(1);
    }
  });

  it('origins: http(s) with a host, normalised', () => {
    expect(normaliseOrigin('https://Example.com:443/')).toBe('https://example.com');
    expect(normaliseOrigin('file:///x')).toBeNull();
    expect(normaliseOrigin('nope')).toBeNull();
  });
});
