import { describe, expect, it } from 'vitest';
import { blankComments, checkHeightSource, decodeHeightParam, encodeHeightParam, HEIGHT_SOURCE_MAX_BYTES } from '../../../src/params/height-source';
import { FBM_AS_TEXT, HEIGHT_SNIPPETS } from '../../../src/ui/height-snippets';

const lines = (source: string): number[] => checkHeightSource(source).map((e) => e.line);

describe('checkHeightSource', () => {
  it('accepts one height function, with comments and any parameter name, and every snippet', () => {
    expect(checkHeightSource('float height(vec3 p) { return 0.0; }')).toEqual([]);
    expect(checkHeightSource('// a comment { \n/* block } */ highp float height ( in vec3 q )\n{\n  { return q.x; }\n}\n')).toEqual([]);
    for (const s of HEIGHT_SNIPPETS) expect(checkHeightSource(s.source), s.id).toEqual([]);
  });

  it('refuses what reaches out of the function, at the line where it does', () => {
    expect(lines('float height(vec3 p) {\n  return 0.0;\n}\nuniform float u_x;')).toEqual(expect.arrayContaining([4]));
    expect(lines('#define X 1\nfloat height(vec3 p) { return 0.0; }')).toEqual([1]);
    expect(lines('float height(vec3 p) {\n  return 0.0;\n  #if 1\n}')).toEqual([3]);
    expect(lines('float height(vec3 p) {\n  fragColor = vec4(1.0);\n  return 0.0;\n}')).toEqual([2]);
    expect(lines('float height(vec3 p) {\n  discard;\n}')).toEqual([2]);
    expect(lines('float height(vec3 p) {\n\n  return u_bumpStrength + gl_FragCoord.x;\n}')).toEqual([3, 3]);
    expect(lines('float height(vec3 p) {\n  return 0.0;\n}\nfloat other(vec3 p) { return 1.0; }')).toEqual([4]);
    expect(lines('float height(vec3 p) {\n  return 0.0;\n')).toEqual([3]);
    expect(lines('vec3 height(vec3 p) { return p; }')).toEqual([1]);
    expect(lines('float height(vec3 p) {\n  return 0.0; // caf\u00e9\n}')).toEqual([2]);
    expect(lines('float height(vec3 p) {\n  return 0.0; \\\n}')).toEqual([2]);
    expect(checkHeightSource(42)).toHaveLength(1);
  });

  it('allows # and forbidden names inside comments only', () => {
    expect(checkHeightSource('// #define is not read here, nor u_time\nfloat height(vec3 p) { /* gl_FragColor */ return 0.0; }')).toEqual([]);
  });

  it('limits the size', () => {
    const big = `float height(vec3 p) { return 0.0; }${' '.repeat(HEIGHT_SOURCE_MAX_BYTES)}`;
    expect(checkHeightSource(big)[0].message).toMatch(/at most 8192/);
  });

  it('blanks comments without moving lines', () => {
    const text = 'a // b\n/* c\nd */ e';
    expect(blankComments(text).split('\n').map((l) => l.trim())).toEqual(['a', '', 'e']);
    expect(blankComments(text)).toHaveLength(text.length);
  });
});

describe('the ?height= codec', () => {
  it('round-trips any text as base64url without padding', () => {
    for (const s of [FBM_AS_TEXT, '', 'a', 'ab', 'abc', '\u00e9\u6f22', ...HEIGHT_SNIPPETS.map((x) => x.source)]) {
      const encoded = encodeHeightParam(s);
      expect(encoded).toMatch(/^[A-Za-z0-9_-]*$/);
      expect(decodeHeightParam(encoded)).toBe(s);
    }
    expect(encodeHeightParam('\u00ff\u00fe?>')).not.toMatch(/[+/=]/);
  });

  it('refuses what is not base64url of UTF-8', () => {
    expect(decodeHeightParam('ab+c')).toBeNull();
    expect(decodeHeightParam('abcde')).toBeNull();
    expect(decodeHeightParam('_w')).toBeNull(); // 0xff alone is not UTF-8
  });
});
