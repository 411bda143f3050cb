// Shader variants: one program per (entry points, sorted defines), compiled once and cached.
// A variant that fails to compile is remembered with its error, so it is not retried each frame.
// Every program also gets the named enum constants (STUDY_WATER …, see enum-defines.ts); they
// are the same for every variant, so they are not part of the cache key. A variant may replace
// chunks of the library with its own text (the live height function, render/user-height.ts); its
// defines must then name that text (USER_HEIGHT = its hash), so the key tells the variants apart.

import { linkProgram, ShaderError, type ShaderSource } from '../gl/program';
import { ENUM_CONSTANTS } from './enum-defines';
import { resolveIncludes, sourceHash, variantKey, withDefines } from './include';

export type Defines = Record<string, string | number | boolean>;

export class Program {
  private locations = new Map<string, WebGLUniformLocation | null>();
  /** Set once the cache has deleted the GL program (evictUserHeights): it must not be drawn with again. */
  deleted = false;
  constructor(
    private gl: WebGL2RenderingContext,
    readonly handle: WebGLProgram,
    readonly activeUniforms: ReadonlySet<string>,
  ) {}

  /** Location by exact GLSL name ("u_lightColor[2]"); null when the variant does not use it. */
  location(name: string): WebGLUniformLocation | null {
    let loc = this.locations.get(name);
    if (loc === undefined) {
      loc = this.gl.getUniformLocation(this.handle, name);
      this.locations.set(name, loc);
    }
    return loc;
  }
}

export class ProgramCache {
  private programs = new Map<string, Program | ShaderError>();
  /** The USER_HEIGHT value of each variant compiled for a live height function (render/user-height.ts). */
  private userHeightOf = new Map<string, string | number | boolean>();
  private sourceCache = new Map<string, ShaderSource>();
  /** How many library files the cached sources were resolved with: lazy chunks add files (registerShaderSources). */
  private libraryFiles: number;

  constructor(
    private gl: WebGL2RenderingContext,
    private sources: Readonly<Record<string, string>>,
  ) {
    this.libraryFiles = Object.keys(sources).length;
  }

  /** The program for a variant, or the ShaderError that stops it from compiling; `chunks` replace library files (path → text). */
  get(vs: string, fs: string, defines: Defines, chunks?: Readonly<Record<string, string>>): Program | ShaderError {
    const key = variantKey(vs, fs, defines);
    let p = this.programs.get(key);
    if (p instanceof ShaderError && this.libraryGrew()) p = undefined; // it may have missed a lazy chunk
    if (!p) {
      this.libraryGrew();
      p = this.build(vs, fs, defines, chunks);
      this.programs.set(key, p);
      if (defines.USER_HEIGHT !== undefined && defines.USER_HEIGHT !== false) this.userHeightOf.set(key, defines.USER_HEIGHT);
    }
    return p;
  }

  /** Forgets the resolved sources once a lazy chunk has added library files; true if it did. */
  private libraryGrew(): boolean {
    const files = Object.keys(this.sources).length;
    if (files === this.libraryFiles) return false;
    this.libraryFiles = files;
    this.sourceCache.clear();
    for (const [key, p] of this.programs) if (p instanceof ShaderError) this.programs.delete(key);
    return true;
  }

  /**
   * Deletes every variant compiled for a live height function other than the one whose USER_HEIGHT
   * value is `keep` (null: keeps only the built-in height's variants), with their resolved
   * sources: a source that is no longer live is not drawn again, and each edit would otherwise
   * leave a program set behind. Returns how many variants went.
   */
  evictUserHeights(keep: Defines[string] | null): number {
    let evicted = 0;
    for (const [key, value] of this.userHeightOf) {
      if (value === keep) continue;
      const p = this.programs.get(key);
      if (p instanceof Program) {
        this.gl.deleteProgram(p.handle);
        p.deleted = true;
      }
      this.programs.delete(key);
      this.userHeightOf.delete(key);
      evicted++;
    }
    const kept = keep === null ? null : `:${keep}`;
    for (const key of this.sourceCache.keys()) if (key.includes('|') && (kept === null || !key.endsWith(kept))) this.sourceCache.delete(key);
    return evicted;
  }

  get size(): number {
    return this.programs.size;
  }

  private resolved(entry: string, chunks?: Readonly<Record<string, string>>): ShaderSource {
    const chunkKey = chunks ? Object.entries(chunks).map(([path, text]) => `|${path}:${sourceHash(text)}`).join('') : '';
    let s = this.sourceCache.get(entry + chunkKey);
    if (!s) {
      s = resolveIncludes(entry, chunks ? { ...this.sources, ...chunks } : this.sources);
      this.sourceCache.set(entry + chunkKey, s);
    }
    return s;
  }

  private build(vs: string, fs: string, defines: Defines, chunks?: Readonly<Record<string, string>>): Program | ShaderError {
    const all = { ...ENUM_CONSTANTS, ...defines };
    try {
      const linked = linkProgram(this.gl, withDefines(this.resolved(vs, chunks), all), withDefines(this.resolved(fs, chunks), all));
      return new Program(this.gl, linked.program, new Set(linked.uniforms.keys()));
    } catch (e) {
      return e instanceof ShaderError ? e : new ShaderError(e instanceof Error ? e.message : String(e));
    }
  }

  dispose(): void {
    for (const p of this.programs.values()) if (p instanceof Program) this.gl.deleteProgram(p.handle);
    this.programs.clear();
    this.userHeightOf.clear();
  }
}
