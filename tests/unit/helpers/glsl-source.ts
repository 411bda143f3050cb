// Text helpers for tests that read GLSL chunks: comment stripping, whitespace-free comparison,
// extracting one function, and the shape every noise chunk must have.

import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { expect } from 'vitest';

/** A file of the npm package glsl-noise, the reference of the noise chunks ("classic/3d.glsl"). */
export const readGlslNoise = (file: string): string =>
  readFileSync(fileURLToPath(new URL(`../../../node_modules/glsl-noise/${file}`, import.meta.url)), 'utf8');

export const stripComments = (src: string): string => src.replace(/\/\*[\s\S]*?\*\//g, '').replace(/\/\/[^\n]*/g, '');
/** Comments and all whitespace removed: two bodies compare equal iff they are the same tokens. */
export const normalise = (src: string): string => stripComments(src).replace(/\s+/g, '');

/** The text of the function whose signature is `signature` (up to its closing brace). */
export function glslFunction(src: string, signature: string): string {
  const code = stripComments(src);
  const start = code.indexOf(signature);
  if (start < 0) throw new Error(`not found: ${signature}`);
  let i = code.indexOf('{', start);
  let depth = 0;
  for (; i < code.length; i++) {
    if (code[i] === '{') depth++;
    else if (code[i] === '}' && --depth === 0) return code.slice(start, i + 1);
  }
  throw new Error(`unbalanced braces: ${signature}`);
}

/** `src` declares each signature (whitespace-insensitive), as a definition. */
export function expectSignatures(src: string, signatures: readonly string[]): void {
  const flat = stripComments(src).replace(/\s+/g, ' ').replace(/\( /g, '(');
  for (const sig of signatures) expect(flat, sig).toContain(`${sig} {`);
}

/**
 * A noise chunk `noise/<name>.glsl`: starts with its path comment, include guard
 * NOISE_<NAME>_GLSL around everything, ASCII only, functions only (no #version, precision,
 * uniform, in/out), and every #include resolves in `sources` (the tests' shader table).
 */
export function expectNoiseChunk(name: string, src: string, sources: Readonly<Record<string, string>>): void {
  const guard = `NOISE_${name.toUpperCase().replace(/[^A-Z0-9]/g, '_')}_GLSL`;
  expect(src.startsWith(`// noise/${name}.glsl`), name).toBe(true);
  expect(src).toMatch(new RegExp(`#ifndef ${guard}\\n#define ${guard}\\n`));
  expect(src.trimEnd(), name).toMatch(new RegExp(`#endif( // ${guard})?$`));
  expect(/^[\x09\x0a\x20-\x7e]*$/.test(src), `${name}: ASCII only`).toBe(true);
  const code = stripComments(src);
  expect(code, name).not.toMatch(/#version|\bprecision\b|\buniform\b|^\s*(in|out)\s/m);
  for (const [, inc] of code.matchAll(/#include "([^"]+)"/g)) expect(sources[inc], `${name} includes ${inc}`).toBeDefined();
  // code before the guard: only comments
  expect(code.slice(0, code.indexOf('#ifndef')).trim(), name).toBe('');
}

const NOT_FUNCTIONS = new Set(['main', 'if', 'for', 'while', 'switch']);

/** Names of the functions `src` defines (return type, name, parameter list, body). */
export function definedFunctions(src: string): string[] {
  const code = stripComments(src);
  return [...code.matchAll(/^\s*(?:highp |mediump |lowp )?\w+\s+(\w+)\s*\([^)]*\)\s*\{/gm)].map((m) => m[1]).filter((n) => !NOT_FUNCTIONS.has(n));
}

/** Every function `chunk` defines is called (its name followed by "(" once more than it is defined) in `program`. */
export function expectEveryFunctionCalled(chunk: string, program: string, what: string): void {
  const code = stripComments(program);
  const names = definedFunctions(chunk);
  expect(names.length).toBeGreaterThan(0);
  for (const name of new Set(names)) {
    const definitions = definedFunctions(program).filter((n) => n === name).length;
    const uses = code.match(new RegExp(`\\b${name}\\s*\\(`, 'g'))?.length ?? 0;
    expect(uses, `${name} is defined but never called in ${what}`).toBeGreaterThan(definitions);
  }
}
