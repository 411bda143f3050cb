import { describe, expect, it } from 'vitest';
import { resolveIncludes } from '../../../src/render/include';
import { SHADER_SOURCES } from '../../../src/render/shader-sources';
// The lazy chunks' GLSL (registered on import) is shipped too: checked here with the rest.
import '../../../src/export/bake/bake-shaders';
import '../../../src/inspect/inspect-shaders';
import '../../../src/render/light-view-shaders';
import '../../../src/render/user-height-shaders';

// What the bundle ships is exactly what the app's entry points can reach: no chunk that no
// entry point includes, no function that no entry point calls. Test-only GLSL lives in tests/glsl.

const ENTRIES = Object.keys(SHADER_SOURCES).filter((f) => f.startsWith('entry/'));
const stripComments = (text: string): string => text.replace(/\/\*[\s\S]*?\*\//g, '').replace(/\/\/.*$/gm, '');

/** Function definitions at the top level: name → body, overloads joined. */
function functionBodies(code: string): Map<string, string> {
  const out = new Map<string, string>();
  const head = /^[A-Za-z_]\w*\s+([A-Za-z_]\w*)\s*\([^;{)]*\)\s*\{/gm;
  for (const m of code.matchAll(head)) {
    let depth = 0;
    let end = m.index! + m[0].length - 1;
    for (; end < code.length; end++) {
      if (code[end] === '{') depth++;
      else if (code[end] === '}' && --depth === 0) break;
    }
    out.set(m[1], (out.get(m[1]) ?? '') + code.slice(m.index! + m[0].length, end));
  }
  return out;
}

/** Names of the functions main() reaches, directly or through other functions. */
function reachedFunctions(code: string): Set<string> {
  const bodies = functionBodies(code);
  const seen = new Set<string>(['main']);
  const todo = ['main'];
  while (todo.length) {
    const body = bodies.get(todo.pop()!) ?? '';
    for (const m of body.matchAll(/\b([A-Za-z_]\w*)\s*\(/g)) {
      if (bodies.has(m[1]) && !seen.has(m[1])) {
        seen.add(m[1]);
        todo.push(m[1]);
      }
    }
  }
  return seen;
}

describe('the shipped shader sources', () => {
  it('are keyed by their path under src/shaders and include the entry points', () => {
    expect(ENTRIES).toEqual(expect.arrayContaining(['entry/mesh.vert.glsl', 'entry/mesh.frag.glsl', 'entry/water-height.frag.glsl']));
    for (const key of Object.keys(SHADER_SOURCES)) expect(key).toMatch(/^[a-z-]+\/[a-z0-9.-]+\.glsl$/);
  });

  it('every shipped file is included by some entry point', () => {
    const reached = new Set(ENTRIES.flatMap((e) => resolveIncludes(e, SHADER_SOURCES).lineMap.map((l) => l.file)));
    const unreached = Object.keys(SHADER_SOURCES).filter((f) => !reached.has(f));
    expect(unreached).toEqual([]);
  });

  it('every function of a shipped chunk is called from some entry point', () => {
    const called = new Set(ENTRIES.flatMap((e) => [...reachedFunctions(stripComments(resolveIncludes(e, SHADER_SOURCES).code))]));
    const dead: string[] = [];
    for (const [file, text] of Object.entries(SHADER_SOURCES)) {
      for (const name of functionBodies(stripComments(text)).keys()) if (!called.has(name)) dead.push(`${file}: ${name}`);
    }
    expect(dead).toEqual([]);
  });

  it('every assembled program defines each struct and each function signature once', () => {
    for (const e of ENTRIES) {
      const code = stripComments(resolveIncludes(e, SHADER_SOURCES).code);
      const structs = [...code.matchAll(/^\s*struct\s+(\w+)/gm)].map((m) => m[1]);
      expect(structs.filter((n, i) => structs.indexOf(n) !== i), e).toEqual([]);
      const signatures = [...code.matchAll(/^[A-Za-z_]\w*\s+([A-Za-z_]\w*)\s*\(([^;{)]*)\)\s*\{/gm)].map((m) => `${m[1]}(${m[2].replace(/\s+/g, ' ').trim()})`);
      expect(signatures.filter((n, i) => signatures.indexOf(n) !== i), e).toEqual([]);
    }
  });

  it('the reachability check sees a dead function and a dead chunk', () => {
    const code = 'float used(float x) {\n  return x;\n}\nfloat unused(float x) {\n  return used(x);\n}\nvoid main() {\n  float y = used(1.0);\n}\n';
    expect([...reachedFunctions(code)].sort()).toEqual(['main', 'used']);
    const lineFiles = resolveIncludes('entry/a.glsl', { 'entry/a.glsl': '#include "b.glsl"\nvoid main() {}', 'b.glsl': 'x', 'c.glsl': 'y' }).lineMap.map((l) => l.file);
    expect(new Set(lineFiles)).toEqual(new Set(['entry/a.glsl', 'b.glsl']));
  });
});
