import { describe, expect, it } from 'vitest';
import { evaluateCondition, preprocess, PreprocessError } from '../../../src/render/glsl-preprocess';
import { resolveIncludes } from '../../../src/render/include';
import { activeLines } from '../helpers/glsl-preprocessor';

const src = (code: string, file = 'a.glsl') => ({ code, lineMap: code.split('\n').map((_, i) => ({ file, line: i + 1 })) });
const run = (code: string, defines: Record<string, string | number | boolean> = {}) => preprocess(src(code), defines).code.split('\n').filter((l) => l.trim());

describe('#if expressions', () => {
  const m = new Map([['A', '2'], ['B', 'A'], ['C', '0'], ['E', '']]);
  it('follow C precedence and associativity', () => {
    expect(evaluateCondition('1 + 2 * 3 == 7', m)).toBe(1);
    expect(evaluateCondition('10 - 4 - 3', m)).toBe(3);
    expect(evaluateCondition('7 / 2 + 7 % 2', m)).toBe(4);
    expect(evaluateCondition('0 || 1 && 0', m)).toBe(0);
    expect(evaluateCondition('!(A > 1) || -A < 0', m)).toBe(1);
  });
  it('expand macros recursively and answer defined in both forms', () => {
    expect(evaluateCondition('B == 2', m)).toBe(1);
    expect(evaluateCondition('defined(E) && defined A && !defined(Z)', m)).toBe(1);
  });
  it('refuse identifiers that are not macros, as GLSL ES does', () => {
    expect(() => evaluateCondition('A == STUDY_WATR', m, { file: 'x.glsl', line: 7 })).toThrow(/x\.glsl:7: "STUDY_WATR" is not defined/);
    expect(() => evaluateCondition('(1', m)).toThrow(PreprocessError);
    expect(() => evaluateCondition('1 2', m)).toThrow(PreprocessError);
    expect(() => evaluateCondition('1 / C', m)).toThrow(/division by zero/);
  });
});

describe('preprocess', () => {
  it('keeps the taken branch of if / elif / else chains, nested, and drops every directive', () => {
    const code = ['#if X == 1', 'one', '#elif X == 2', 'two', '#ifdef Y', 'two-y', '#else', 'two-no-y', '#endif', '#else', 'other', '#endif'].join('\n');
    expect(run(code, { X: 1 })).toEqual(['one']);
    expect(run(code, { X: 2, Y: true })).toEqual(['two', 'two-y']);
    expect(run(code, { X: 2, Y: false })).toEqual(['two', 'two-no-y']);
    expect(run(code, { X: 3 })).toEqual(['other']);
  });

  it('does not evaluate the conditions of branches it skips', () => {
    expect(run('#if 0\n#if UNDEFINED_NAME\nx\n#endif\n#elif 1\ny\n#endif')).toEqual(['y']);
    expect(run('#if 1\na\n#elif UNDEFINED_NAME\nb\n#endif')).toEqual(['a']);
  });

  it('replaces macros in code, whole identifiers only, its own #defines and #undefs included', () => {
    const code = ['#define N 4', '#define M N', 'for (int i = 0; i < M; ++i) x.N = NN + 1e5;', '#undef N', 'y = N;'].join('\n');
    expect(run(code)).toEqual(['for (int i = 0; i < 4; ++i) x.4 = NN + 1e5;', 'y = N;']);
    expect(run('#define SELF SELF + 1\nz = SELF;')).toEqual(['z = SELF + 1;']);
    expect(run('#define EMPTY\nf(a, EMPTY b);')).toEqual(['f(a,  b);']);
  });

  it('removes comments, line for line, and keeps every line mapped to its file', () => {
    const resolved = resolveIncludes('m.glsl', { 'm.glsl': '#include "c.glsl"\nmain // comment\n/* a\nb */ tail', 'c.glsl': '#ifdef X\nc\n#endif' });
    const out = preprocess(resolved, { X: true });
    expect(out.code.split('\n')).toEqual(['c', 'main', '', ' tail']);
    expect(out.lineMap).toEqual([{ file: 'c.glsl', line: 2 }, { file: 'm.glsl', line: 2 }, { file: 'm.glsl', line: 3 }, { file: 'm.glsl', line: 4 }]);
  });

  it('refuses what the export cannot flatten, naming file and line', () => {
    expect(() => run('#define F(x) (x)')).toThrow(/a\.glsl:1: function-like macro F/);
    expect(() => run('\n#extension GL_OES_foo : enable')).toThrow(/a\.glsl:2: #extension is not supported/);
    expect(() => run('#version 300 es')).toThrow(/#version/);
    expect(() => run('#if 1\n#error stop')).toThrow(/#error stop/);
    expect(() => run('#if 1\nx')).toThrow(/a\.glsl:1: #if without #endif/);
    expect(() => run('#endif')).toThrow(/#endif without #if/);
    expect(() => run('#if 1\n#else\n#else\n#endif')).toThrow(/#else without #if/);
    expect(run('#if 0\n#extension GL_OES_foo : enable\n#endif\nok')).toEqual(['ok']);
  });

  it('with expand: false keeps lines as written and passes other directives through (the tests\' model)', () => {
    const code = '#version 300 es\n#define F(x) (x)\n#ifdef F\nF(N)\n#endif';
    expect(activeLines(code, { N: 3 })).toEqual(['#version 300 es', 'F(N)']);
  });
});
