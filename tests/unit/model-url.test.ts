import { describe, expect, it } from 'vitest';
import { MAX_MODEL_URL_LENGTH, checkModelRef, modelRefProblem } from '../../src/model-url';

describe('model URL policy', () => {
  it('bundled ids, relative and http(s) URLs only', () => {
    for (const ok of ['teapot', 'models/vase.glb', '../x.gltf', 'https://example.com/a.glb', 'HTTP://example.com/a.glb', '//cdn.example/a.glb']) {
      expect(modelRefProblem(ok), ok).toBeNull();
    }
    for (const bad of ['javascript:alert(1)', 'data:model/gltf-binary;base64,AA', 'file:///etc/passwd', 'blob:x', '', ' ', 42, null, 'a\nb', 'x'.repeat(3000), 'C:\\models\\a.glb']) {
      expect(modelRefProblem(bad), String(bad)).not.toBeNull();
    }
  });

  it('classifies what it accepts', () => {
    expect(checkModelRef('teapot', ['teapot', 'vase'])).toEqual({ ok: true, kind: 'bundled' });
    expect(checkModelRef('teapot')).toEqual({ ok: true, kind: 'relative' });
    expect(checkModelRef('models/vase.glb', ['teapot'])).toEqual({ ok: true, kind: 'relative' });
    expect(checkModelRef('https://example.com/a.glb')).toEqual({ ok: true, kind: 'http' });
  });

  it('gives a reason a person can act on', () => {
    expect(modelRefProblem('javascript:alert(1)')).toBe('only http(s) and relative URLs are allowed, not "javascript:" URLs');
    expect(modelRefProblem('x'.repeat(MAX_MODEL_URL_LENGTH + 1))).toMatch(/longer than 2048/);
    expect(modelRefProblem('a\u0000b')).toMatch(/control characters/);
    expect(modelRefProblem(7)).toMatch(/bundled model id or a URL/);
  });
});
