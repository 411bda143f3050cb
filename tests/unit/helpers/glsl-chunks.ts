// Structural checks shared by the GLSL chunk tests (tests/unit/shaders/): every chunk starts with
// a header naming it, has an include guard named after its path, holds functions only, defines
// the functions the renderer calls with exactly these signatures, and includes only files that exist.

import { existsSync, readFileSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { expect } from 'vitest';

export const SHADERS = resolve(dirname(fileURLToPath(import.meta.url)), '../../../src/shaders');

export const readChunk = (rel: string): string => readFileSync(resolve(SHADERS, rel), 'utf8');

/** All function definitions in a GLSL source, as "ret name(type, type)" (comments stripped). */
export function glslFunctions(src: string): string[] {
  const code = src.replace(/\/\*[\s\S]*?\*\//g, '').replace(/\/\/.*$/gm, '');
  const out: string[] = [];
  const re = /\b(void|float|int|bool|vec[234]|mat[234])\s+([A-Za-z_]\w*)\s*\(([^)]*)\)\s*\{/g;
  for (const m of code.matchAll(re)) {
    const params = m[3]!
      .split(',')
      .map((p) => p.trim())
      .filter((p) => p.length > 0 && p !== 'void')
      .map((p) => p.split(/\s+/).slice(-2, -1)[0] ?? p);
    out.push(`${m[1]} ${m[2]}(${params.join(', ')})`);
  }
  return out;
}

/** Asserts the chunk conventions (DESIGN.md) for `rel` and that it defines every signature in `functions`. */
export function expectChunk(rel: string, functions: readonly string[]): void {
  const src = readChunk(rel);
  // Starts with a comment header (several lines, names the chunk).
  const lines = src.split('\n');
  expect(lines[0]!.startsWith('//')).toBe(true);
  expect(lines[0]).toContain(rel);
  expect(lines.filter((l) => l.startsWith('//')).length).toBeGreaterThanOrEqual(4);

  // Include guard named after the path: brdf/cook-torrance.glsl → BRDF_COOK_TORRANCE_GLSL.
  const guard = rel.toUpperCase().replace(/[^A-Z0-9]/g, '_');
  const code = src.replace(/\/\/.*$/gm, '').trim();
  expect(code.startsWith(`#ifndef ${guard}\n#define ${guard}\n`)).toBe(true);
  expect(code.endsWith('#endif')).toBe(true);

  // Functions only: no #version, precision, or global in/out/uniform declarations.
  expect(code).not.toMatch(/^\s*#version\b/m);
  expect(code).not.toMatch(/^\s*precision\b/m);
  expect(code).not.toMatch(/^\s*(uniform|in|out|attribute|varying)\s/m);

  const defined = glslFunctions(src);
  for (const sig of functions) expect(defined).toContain(sig);
  // Every function is defined once per signature.
  expect(new Set(defined).size).toBe(defined.length);

  // Every #include resolves relative to src/shaders/.
  for (const m of src.matchAll(/^\s*#include\s+"([^"]+)"/gm)) {
    expect(existsSync(resolve(SHADERS, m[1]!)), `${rel} includes ${m[1]}`).toBe(true);
  }
}
