import { describe, expect, it } from 'vitest';
import { compileDiagnostics, ShaderError } from '../../../src/gl/program';
import { resolveIncludes, withDefines } from '../../../src/render/include';
import { USER_HEIGHT_CHUNK, userHeightChunks, userHeightDefines, userHeightErrors } from '../../../src/render/user-height';

const USER = 'float height(vec3 p) {\n  float x = 1.0;\n  return x + y;\n}';

// A small library shaped like the real one: the entry includes a scope chunk that includes the user's.
const LIBRARY = {
  'entry/a.glsl': '#version 300 es\nprecision highp float;\n#include "scope.glsl"\nvoid main() {}',
  'scope.glsl': 'float frequency;\n#include "user/height.glsl"\nfloat after() { return height(vec3(0.0)); }',
  [USER_HEIGHT_CHUNK]: 'float height(vec3 p) { return 0.0; }',
};

describe('the live height function in the renderer', () => {
  it('names its source in the define and replaces the placeholder chunk', () => {
    expect(userHeightDefines(null)).toEqual({});
    expect(userHeightDefines(USER).USER_HEIGHT).toBe(userHeightDefines(USER).USER_HEIGHT);
    expect(userHeightDefines(USER).USER_HEIGHT).not.toBe(userHeightDefines(`${USER} `).USER_HEIGHT);
    expect(userHeightChunks(null)).toBeUndefined();
    const resolved = resolveIncludes('entry/a.glsl', { ...LIBRARY, ...userHeightChunks(USER) });
    expect(resolved.code).toContain('return x + y;');
  });

  it("maps a driver's ERROR: 0:<line> back to the user's own line through the defines and includes", () => {
    const src = withDefines(resolveIncludes('entry/a.glsl', { ...LIBRARY, ...userHeightChunks(USER) }), { A: 1, B: true, USER_HEIGHT: 7 });
    const at = src.code.split('\n').findIndex((l) => l.includes('return x + y;')) + 1;
    expect(at).toBeGreaterThan(3);
    const log = `ERROR: 0:${at}: 'y' : undeclared identifier\nWARNING: 0:1: something\nERROR: 0:${at + 2}: 'after' : elsewhere\nERROR: 2 compilation errors.\n\0`;
    const diagnostics = compileDiagnostics(log, src.lineMap);
    expect(diagnostics).toEqual([
      { file: USER_HEIGHT_CHUNK, line: 3, message: "'y' : undeclared identifier" },
      { file: 'scope.glsl', line: 3, message: "'after' : elsewhere" },
    ]);
    expect(userHeightErrors(new ShaderError('x', diagnostics))).toEqual([
      { line: 3, message: "'y' : undeclared identifier" },
      { line: 1, message: "scope.glsl:3: 'after' : elsewhere" },
    ]);
  });

  it('an error without diagnostics still comes back, at line 1', () => {
    expect(userHeightErrors(new ShaderError('link failed'))).toEqual([{ line: 1, message: 'link failed' }]);
  });
});
