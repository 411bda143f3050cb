// Compile and link a program; compile errors are mapped back to "file:line: message"
// through the line map the shader library produces.

export interface SourceLine {
  file: string;
  line: number;
}

export interface ShaderSource {
  code: string;
  /** lineMap[i] is where line i + 1 of `code` came from. */
  lineMap: SourceLine[];
}

/** One diagnostic of a compile log, at the chunk file and line it came from. */
export interface CompileDiagnostic {
  file: string;
  line: number;
  message: string;
}

export class ShaderError extends Error {
  constructor(
    message: string,
    /** The compile log's errors by chunk and line (empty for errors that are not the compiler's). */
    readonly diagnostics: readonly CompileDiagnostic[] = [],
  ) {
    super(message);
    this.name = 'ShaderError';
  }
}

const LOG_LINE = /^(?:ERROR|WARNING):\s*\d+:(\d+):\s*(.*)$/;
const logLines = (log: string): string[] => log.split('\n').map((l) => l.trim()).filter((l) => l !== '' && !/^\x00?$/.test(l));

/** Rewrites ANGLE/driver logs ("ERROR: 0:42: 'x' : undeclared") to "perlin.glsl:12: 'x' : undeclared". */
export function mapCompileLog(log: string, lineMap: SourceLine[]): string {
  return logLines(log)
    .map((l) => {
      const m = LOG_LINE.exec(l);
      const where = m ? lineMap[Number(m[1]) - 1] : undefined;
      return where ? `${where.file}:${where.line}: ${m![2]}` : l;
    })
    .join('\n');
}

/** The ERROR lines of a driver log, each at its chunk file and line (lines the map does not know are left out). */
export function compileDiagnostics(log: string, lineMap: SourceLine[]): CompileDiagnostic[] {
  return logLines(log).flatMap((l) => {
    const m = /^ERROR:/.test(l) ? LOG_LINE.exec(l) : null;
    const where = m ? lineMap[Number(m[1]) - 1] : undefined;
    return where ? [{ file: where.file, line: where.line, message: m![2] }] : [];
  });
}

function compile(gl: WebGL2RenderingContext, type: number, src: ShaderSource): WebGLShader {
  const shader = gl.createShader(type);
  if (!shader) throw new ShaderError('could not create a shader (is the WebGL context lost?)');
  gl.shaderSource(shader, src.code);
  gl.compileShader(shader);
  return shader;
}

export interface LinkedProgram {
  program: WebGLProgram;
  uniforms: Map<string, WebGLUniformLocation>;
}

/**
 * Compiles both stages and links. Status is queried only after linking so that drivers with
 * KHR_parallel_shader_compile can work in parallel.
 */
export function linkProgram(gl: WebGL2RenderingContext, vs: ShaderSource, fs: ShaderSource): LinkedProgram {
  const v = compile(gl, gl.VERTEX_SHADER, vs);
  const f = compile(gl, gl.FRAGMENT_SHADER, fs);
  const program = gl.createProgram();
  if (!program) throw new ShaderError('could not create a program (is the WebGL context lost?)');
  gl.attachShader(program, v);
  gl.attachShader(program, f);
  gl.bindAttribLocation(program, 0, 'a_position');
  gl.bindAttribLocation(program, 1, 'a_normal');
  gl.bindAttribLocation(program, 2, 'a_uv0');
  gl.bindAttribLocation(program, 3, 'a_uv1');
  gl.bindAttribLocation(program, 4, 'a_tangent');
  gl.bindAttribLocation(program, 5, 'a_color');
  gl.linkProgram(program);
  try {
    if (!gl.getProgramParameter(program, gl.LINK_STATUS)) {
      const errors: string[] = [];
      const diagnostics: CompileDiagnostic[] = [];
      for (const [shader, src, stage] of [
        [v, vs, 'vertex'],
        [f, fs, 'fragment'],
      ] as const) {
        if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS)) {
          const log = gl.getShaderInfoLog(shader) ?? '';
          errors.push(`${stage} shader:\n${mapCompileLog(log, src.lineMap)}`);
          diagnostics.push(...compileDiagnostics(log, src.lineMap));
        }
      }
      if (errors.length === 0) errors.push(`link failed: ${gl.getProgramInfoLog(program) ?? ''}`);
      gl.deleteProgram(program);
      throw new ShaderError(errors.join('\n'), diagnostics);
    }
  } finally {
    gl.deleteShader(v);
    gl.deleteShader(f);
  }
  const uniforms = new Map<string, WebGLUniformLocation>();
  const count = gl.getProgramParameter(program, gl.ACTIVE_UNIFORMS) as number;
  for (let i = 0; i < count; i++) {
    const info = gl.getActiveUniform(program, i);
    if (!info) continue;
    const name = info.name.replace(/\[0\]$/, '');
    const loc = gl.getUniformLocation(program, info.name);
    if (loc) uniforms.set(name, loc);
  }
  return { program, uniforms };
}
