// Shader variants: one program per (entry points, sorted defines), compiled once and cached.
// A variant that fails to compile is remembered with its error, so it is not retried each frame.
// Every program also gets the named enum constants (STUDY_WATER …, see enum-defines.ts); they
// are the same for every variant, so they are not part of the cache key.

import { linkProgram, ShaderError, type ShaderSource } from '../gl/program';
import { ENUM_CONSTANTS } from './enum-defines';
import { resolveIncludes, variantKey, withDefines } from './include';

export type Defines = Record<string, string | number | boolean>;

export class Program {
  private locations = new Map<string, WebGLUniformLocation | null>();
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
  private sourceCache = new Map<string, ShaderSource>();

  constructor(
    private gl: WebGL2RenderingContext,
    private sources: Readonly<Record<string, string>>,
  ) {}

  /** The program for a variant, or the ShaderError that stops it from compiling. */
  get(vs: string, fs: string, defines: Defines): Program | ShaderError {
    const key = variantKey(vs, fs, defines);
    let p = this.programs.get(key);
    if (!p) {
      p = this.build(vs, fs, defines);
      this.programs.set(key, p);
    }
    return p;
  }

  get size(): number {
    return this.programs.size;
  }

  private resolved(entry: string): ShaderSource {
    let s = this.sourceCache.get(entry);
    if (!s) {
      s = resolveIncludes(entry, this.sources);
      this.sourceCache.set(entry, s);
    }
    return s;
  }

  private build(vs: string, fs: string, defines: Defines): Program | ShaderError {
    const all = { ...ENUM_CONSTANTS, ...defines };
    try {
      const linked = linkProgram(this.gl, withDefines(this.resolved(vs), all), withDefines(this.resolved(fs), all));
      return new Program(this.gl, linked.program, new Set(linked.uniforms.keys()));
    } catch (e) {
      return e instanceof ShaderError ? e : new ShaderError(e instanceof Error ? e.message : String(e));
    }
  }

  dispose(): void {
    for (const p of this.programs.values()) if (p instanceof Program) this.gl.deleteProgram(p.handle);
    this.programs.clear();
  }
}
