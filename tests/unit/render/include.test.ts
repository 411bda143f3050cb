import { describe, expect, it } from 'vitest';
import { loadShaderSources } from '../../shader-sources';
import { resolveIncludes, withDefines, variantKey, IncludeError } from '../../../src/render/include';
import { mapCompileLog } from '../../../src/gl/program';

const sources = {
  'main.glsl': '#version 300 es\n#include "a.glsl"\n#include "b.glsl"\nvoid main() {}\n',
  'a.glsl': '#include "common.glsl"\nfloat a() { return c(); }\n',
  'b.glsl': '#include "common.glsl"\nfloat b() { return c(); }\n',
  'common.glsl': 'float c() { return 1.0; }\n',
};

describe('include resolver', () => {
  it('splices each chunk once, in order', () => {
    const out = resolveIncludes('main.glsl', sources);
    expect(out.code.match(/float c\(\)/g)).toHaveLength(1);
    expect(out.code.indexOf('float c()')).toBeLessThan(out.code.indexOf('float a()'));
    expect(out.code.indexOf('float a()')).toBeLessThan(out.code.indexOf('float b()'));
    expect(out.code.startsWith('#version 300 es\n')).toBe(true);
  });

  it('maps every output line to its file and line', () => {
    const out = resolveIncludes('main.glsl', sources);
    const lines = out.code.split('\n');
    expect(out.lineMap).toHaveLength(lines.length);
    const bLine = lines.findIndex((l) => l.startsWith('float b()'));
    expect(out.lineMap[bLine]).toEqual({ file: 'b.glsl', line: 2 });
    const mainLine = lines.findIndex((l) => l.startsWith('void main'));
    expect(out.lineMap[mainLine]).toEqual({ file: 'main.glsl', line: 4 });
  });

  it('names a missing file and where it was included from', () => {
    expect(() => resolveIncludes('m.glsl', { 'm.glsl': 'x\n#include "nope.glsl"\n' })).toThrow(/nope\.glsl.*m\.glsl:2/);
  });

  it('terminates on include cycles, each file once (#pragma once semantics)', () => {
    const out = resolveIncludes('x.glsl', { 'x.glsl': '#include "y.glsl"\nX', 'y.glsl': '#include "x.glsl"\nY' });
    expect(out.code).toBe('Y\nX');
  });

  it('takes a // comment after an include, and refuses any other text there instead of passing it to the GLSL compiler', () => {
    const out = resolveIncludes('m.glsl', { 'm.glsl': '#include "common.glsl" // why it is here\nvoid main() {}\n', 'common.glsl': 'float c() { return 1.0; }\n' });
    expect(out.code).toContain('float c()');
    expect(out.code).not.toContain('#include');
    expect(() => resolveIncludes('m.glsl', { 'm.glsl': '#include "common.glsl" ; oops\n', 'common.glsl': '' })).toThrow(/malformed #include at m.glsl:1/);
    expect(() => resolveIncludes('m.glsl', { 'm.glsl': '#include <common.glsl>\n', 'common.glsl': '' })).toThrow(IncludeError);
  });

  it('reports a missing file as an IncludeError', () => {
    expect(() => resolveIncludes('x.glsl', {})).toThrow(IncludeError);
  });

  it('inserts defines after #version and keeps the line map aligned', () => {
    const out = withDefines(resolveIncludes('main.glsl', sources), { B: 2, A: true, OFF: false });
    const lines = out.code.split('\n');
    expect(lines.slice(0, 3)).toEqual(['#version 300 es', '#define A 1', '#define B 2']);
    expect(out.code).not.toContain('OFF');
    const mainLine = lines.findIndex((l) => l.startsWith('void main'));
    expect(out.lineMap[mainLine]).toEqual({ file: 'main.glsl', line: 4 });
  });

  it('turns driver compile logs into file:line messages', () => {
    const out = withDefines(resolveIncludes('main.glsl', sources), { A: 1 });
    const bLine = out.code.split('\n').findIndex((l) => l.startsWith('float b()')) + 1;
    const log = `ERROR: 0:${bLine}: 'c' : no matching overloaded function found\nERROR: 0:${bLine}: '' : compilation terminated\n`;
    expect(mapCompileLog(log, out.lineMap)).toBe(
      "b.glsl:2: 'c' : no matching overloaded function found\nb.glsl:2: '' : compilation terminated",
    );
  });

  it('variant keys ignore define order and false defines', () => {
    expect(variantKey('v', 'f', { A: 1, B: true, C: false })).toBe(variantKey('v', 'f', { B: true, A: 1 }));
    expect(variantKey('v', 'f', { A: 1 })).not.toBe(variantKey('v', 'f', { A: 2 }));
  });
});

describe('the real shader tree', () => {
  const all = loadShaderSources();

  it('every entry point resolves (no missing includes, no cycles)', () => {
    const entries = Object.keys(all).filter((f) => f.startsWith('entry/'));
    expect(entries.length).toBeGreaterThanOrEqual(2);
    for (const e of entries) expect(() => resolveIncludes(e, all)).not.toThrow();
  });

  it('chunks hold functions only: no in/out/uniform declarations outside entry points', () => {
    for (const [file, text] of Object.entries(all)) {
      if (file.startsWith('entry/')) continue;
      const code = text.replace(/\/\/.*$/gm, '').replace(/\/\*[\s\S]*?\*\//g, '');
      expect(code, file).not.toMatch(/^\s*(uniform|in|out|attribute|varying)\s+\w+\s+\w+\s*;/m);
      expect(code, file).not.toMatch(/#version/);
    }
  });
});
