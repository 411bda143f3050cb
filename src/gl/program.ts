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

export class ShaderError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'ShaderError';
  }
}

/** Rewrites ANGLE/driver logs ("ERROR: 0:42: 'x' : undeclared") to "perlin.glsl:12: 'x' : undeclared". */
export function mapCompileLog(log: string, lineMap: SourceLine[]): string {
  return log
    .split('\n')
    .filter((l) => l.trim() !== '' && !/^\s*\x00?\s*$/.test(l))
    .map((l) => {
      const m = /^(?:ERROR|WARNING):\s*\d+:(\d+):\s*(.*)$/.exec(l.trim());
      if (!m) return l.trim();
      const where = lineMap[Number(m[1]) - 1];
      return where ? `${where.file}:${where.line}: ${m[2]}` : l.trim();
    })
    .join('\n');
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
      for (const [shader, src, stage] of [
        [v, vs, 'vertex'],
        [f, fs, 'fragment'],
      ] as const) {
        if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS)) {
          errors.push(`${stage} shader:\n${mapCompileLog(gl.getShaderInfoLog(shader) ?? '', src.lineMap)}`);
        }
      }
      if (errors.length === 0) errors.push(`link failed: ${gl.getProgramInfoLog(program) ?? ''}`);
      gl.deleteProgram(program);
      throw new ShaderError(errors.join('\n'));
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
