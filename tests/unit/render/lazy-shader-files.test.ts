import { readdirSync } from 'node:fs';
import { join, relative } from 'node:path';
import { describe, expect, it } from 'vitest';
import { resolveIncludes } from '../../../src/render/include';
import { LAZY_SHADER_FILES } from '../../../src/render/lazy-shader-files';
import { registerShaderSources, SHADER_SOURCES } from '../../../src/render/shader-sources';
import { SHADERS } from '../helpers/glsl-chunks';

// The first-paint shader library leaves out what only lazy features compile; each lazy chunk
// registers its files. Every file under src/shaders is in exactly one of the two (the export's own
// entry excepted: src/export/shader-export.ts imports it).

const onDisk = (dir: string): string[] =>
  readdirSync(dir, { withFileTypes: true }).flatMap((e) => (e.isDirectory() ? onDisk(join(dir, e.name)) : e.name.endsWith('.glsl') ? [relative(SHADERS, join(dir, e.name))] : []));

describe('the lazy shader files', () => {
  it('are not in the first-paint library, and every other shipped file is', () => {
    const eager = Object.keys(SHADER_SOURCES);
    expect(eager.filter((f) => f in LAZY_SHADER_FILES)).toEqual([]);
    const shipped = onDisk(SHADERS).filter((f) => !f.startsWith('export/'));
    expect([...eager, ...Object.keys(LAZY_SHADER_FILES)].sort()).toEqual(shipped.sort());
  });

  it('resolve to an #error naming their module until it is loaded, then to their text', async () => {
    const before = resolveIncludes('entry/mesh.frag.glsl', SHADER_SOURCES).code;
    expect(before).toContain('#error inspect/inspect-pass.glsl is not loaded: src/inspect/inspect-shaders.ts registers it');
    expect(before).toContain('#error lighting/light-views.glsl is not loaded');
    expect(before).not.toContain('void inspectEnd()');
    // Each #error sits inside the #if of the variants that need it.
    const lines = before.split('\n');
    const at = lines.findIndex((l) => l.startsWith('#error inspect/'));
    expect(lines.slice(at - 2, at)).toEqual(['#ifdef INSPECT', '// A lazy chunk: src/inspect/inspect-shaders.ts registers it.']);
    await import('../../../src/inspect/inspect-shaders');
    await import('../../../src/render/light-view-shaders');
    await import('../../../src/export/bake/bake-shaders');
    await import('../../../src/render/user-height-shaders');
    expect(Object.keys(SHADER_SOURCES)).toEqual(expect.arrayContaining(Object.keys(LAZY_SHADER_FILES)));
    const after = resolveIncludes('entry/mesh.frag.glsl', SHADER_SOURCES).code;
    expect(after).not.toContain('#error');
    expect(after).toContain('void inspectEnd()');
    expect(after).toContain('vec3 lightViewColor(');
  });

  it('a missing file that is not lazy is still an error, and only lazy files can be registered', () => {
    expect(() => resolveIncludes('entry/a.glsl', { 'entry/a.glsl': '#include "nope/missing.glsl"' })).toThrow(/not found: nope\/missing\.glsl/);
    expect(() => registerShaderSources({ 'noise/perlin.glsl': 'x' })).toThrow(/not a lazy shader file/);
  });
});
