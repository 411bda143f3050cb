// The #include resolver: splices chunk files into an entry point once each, and keeps a line
// map so a compile error can name the chunk and line it came from. Pure: sources come in as a
// path → text table, so it runs in unit tests without a browser.

import type { ShaderSource, SourceLine } from '../gl/program';
import { LAZY_SHADER_FILES } from './lazy-shader-files';

export class IncludeError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'IncludeError';
  }
}

/** `#include "file"`, optionally followed by a // comment. */
const INCLUDE = /^\s*#include\s+"([^"]+)"\s*(?:\/\/.*)?$/;
/** Any other line starting with #include is a mistake, not GLSL to pass through. */
const INCLUDE_LIKE = /^\s*#\s*include\b/;

export function resolveIncludes(entry: string, sources: Readonly<Record<string, string>>): ShaderSource {
  const lines: string[] = [];
  const lineMap: SourceLine[] = [];
  const included = new Set<string>();

  const visit = (file: string, stack: string[]): void => {
    const text = sources[file];
    if (text === undefined && file in LAZY_SHADER_FILES) {
      // Not loaded yet: only a variant whose #if reaches this line fails, and it says why.
      lines.push(`#error ${file} is not loaded: ${LAZY_SHADER_FILES[file]} registers it`);
      lineMap.push({ file, line: 1 });
      return;
    }
    if (text === undefined) {
      const from = stack.length ? ` (included from ${stack[stack.length - 1]})` : '';
      throw new IncludeError(`shader file not found: ${file}${from}`);
    }
    included.add(file);
    text.split('\n').forEach((line, i) => {
      const m = INCLUDE.exec(line);
      if (!m && INCLUDE_LIKE.test(line)) throw new IncludeError(`malformed #include at ${file}:${i + 1}: ${line.trim()} (write #include "file", optionally followed by a // comment)`);
      if (!m) {
        lines.push(line);
        lineMap.push({ file, line: i + 1 });
        return;
      }
      const target = m[1];
      if (included.has(target)) return; // once per program, like #pragma once
      visit(target, [...stack, `${file}:${i + 1}`]);
    });
  };

  visit(entry, []);
  return { code: lines.join('\n'), lineMap };
}

/** Puts `#version` first and the variant's #defines after it; the line map follows. */
export function withDefines(src: ShaderSource, defines: Readonly<Record<string, string | number | boolean>>): ShaderSource {
  const lines = src.code.split('\n');
  const map = src.lineMap.slice();
  const versionAt = lines.findIndex((l) => /^\s*#version/.test(l));
  const head = Object.keys(defines)
    .sort()
    .filter((k) => defines[k] !== false)
    .map((k) => `#define ${k} ${defines[k] === true ? 1 : defines[k]}`);
  const insertAt = versionAt + 1; // 0 when there is no #version line
  lines.splice(insertAt, 0, ...head);
  map.splice(insertAt, 0, ...head.map((_, i) => ({ file: '<defines>', line: i + 1 })));
  return { code: lines.join('\n'), lineMap: map };
}

/** Stable cache key of a variant: entry points plus sorted defines. */
export function variantKey(vs: string, fs: string, defines: Readonly<Record<string, string | number | boolean>>): string {
  const parts = Object.keys(defines)
    .sort()
    .filter((k) => defines[k] !== false)
    .map((k) => `${k}=${defines[k]}`);
  return `${vs}|${fs}|${parts.join(',')}`;
}

/** 32-bit FNV-1a of a text: short, stable names for chunk texts in cache keys and defines. */
export function sourceHash(text: string): number {
  let h = 0x811c9dc5;
  for (let i = 0; i < text.length; i++) h = Math.imul(h ^ text.charCodeAt(i), 0x01000193);
  return h >>> 0;
}
