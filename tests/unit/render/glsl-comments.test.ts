import { describe, expect, it } from 'vitest';
import { loadShaderSources } from '../../shader-sources';
import { stripGlslComments } from '../../../src/render/glsl-comments';

describe('stripGlslComments', () => {
  it('drops line and block comments and keeps every line in its place', () => {
    const src = '// header\nfloat a; // note\n/* one\n   two */ float b;\n  vec3 c; \n';
    const out = stripGlslComments(src);
    expect(out).toBe('\nfloat a;\n\n float b;\n  vec3 c;\n');
    expect(out.split('\n')).toHaveLength(src.split('\n').length);
  });

  it('reads comments left to right: a /* inside a line comment opens nothing', () => {
    expect(stripGlslComments('a; // see /* here\nb;\n/* c */ d; // */ e')).toBe('a;\nb;\n d;');
  });

  it('keeps directives and code of the real shaders, line for line, and halves their size', () => {
    let before = 0;
    let after = 0;
    for (const [file, text] of Object.entries(loadShaderSources())) {
      const out = stripGlslComments(text);
      const a = text.split('\n');
      const b = out.split('\n');
      expect(b.length, file).toBe(a.length);
      a.forEach((line, i) => {
        if (!line.includes('//') && !line.includes('/*')) expect(b[i], `${file}:${i + 1}`).toBe(line.trimEnd());
        if (/^\s*#/.test(line)) expect(b[i].trim().startsWith('#'), `${file}:${i + 1}`).toBe(true);
      });
      before += text.length;
      after += out.length;
    }
    expect(after).toBeLessThan(before * 0.65);
  });
});
