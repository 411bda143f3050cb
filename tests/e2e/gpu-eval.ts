// GPU evaluation harness for the browser tests: evaluates GLSL expressions of a point p at many
// sample points on WebGL2 and reads the results back as float32.
//
// Node side: loadShaderSources() reads src/shaders and tests/glsl (*.glsl) into the path → text table that
// resolveIncludes() takes; evalFragment() builds a fragment shader whose `u_mode` uniform selects
// one vec4 expression of p. Browser side: gpuEvaluate() (run through page.evaluate) compiles the
// programs, uploads each point set as an RGBA32F texture (one texel per point, xyz = p), draws a
// full-screen triangle into an RGBA32F framebuffer (EXT_color_buffer_float) once per job
// (program, mode, point set), and returns the readPixels(FLOAT) results base64-encoded (exact).
// compare() measures a GPU result against expected values; non-finite values count as infinite error.

import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import type { Page } from '@playwright/test';
import { resolveIncludes, withDefines } from '../../src/render/include';
import { ENUM_CONSTANTS } from '../../src/render/enum-defines';

export const repoRoot = join(dirname(fileURLToPath(import.meta.url)), '..', '..');

export { loadShaderSources } from '../shader-sources';

export interface FragmentSpec {
  /** #include lines of the entry, e.g. ["noise/perlin.glsl"] */
  readonly includes: readonly string[];
  /** vec4 expressions of `vec3 p`, selected by u_mode = index */
  readonly modes: readonly string[];
}

/**
 * A fragment shader (GLSL ES 3.00) from a virtual entry file that includes `includes` and
 * writes modes[u_mode] for the point in texel gl_FragCoord.xy of u_points. `sources` must hold
 * the included files; the entry is added under a virtual name.
 */
export function evalFragment(spec: FragmentSpec, sources: Readonly<Record<string, string>>): string {
  return modeSwitchFragment('<virtual>/noise-eval.frag.glsl', spec, ['  vec3 p = texelFetch(u_points, ivec2(gl_FragCoord.xy), 0).xyz;'], sources);
}

/**
 * The shared shape of the evaluation shaders: includes, the point texture, `inputs` (lines that
 * read the point), then modes[u_mode] into o_value; with the enums' named constants prepended, as
 * the app's program cache does for every program.
 */
function modeSwitchFragment(
  entry: string,
  spec: { readonly includes: readonly string[]; readonly modes: readonly string[] },
  inputs: readonly string[],
  sources: Readonly<Record<string, string>>,
): string {
  const text = [
    '#version 300 es',
    'precision highp float;',
    'precision highp int;',
    ...spec.includes.map((f) => `#include "${f}"`),
    'uniform highp sampler2D u_points;',
    'uniform int u_mode;',
    'out vec4 o_value;',
    'void main() {',
    ...inputs,
    '  switch (u_mode) {',
    ...spec.modes.map((m, i) => `    case ${i}: o_value = ${m}; break;`),
    '    default: o_value = vec4(0.0);',
    '  }',
    '}',
  ].join('\n');
  return withDefines(resolveIncludes(entry, { ...sources, [entry]: text }), ENUM_CONSTANTS).code;
}

export interface GpuProgram {
  readonly name: string;
  readonly fragment: string;
  /** what to draw: u_mode and the index of the point set, one readback each */
  readonly jobs: readonly (readonly [mode: number, pointSet: number])[];
}

export interface GpuEvalArgs {
  readonly programs: readonly GpuProgram[];
  /** point sets, each size*size*4 floats (xyzw per texel, row-major from texel (0,0)) */
  readonly pointSets: readonly number[][];
  readonly size: number;
}

export interface GpuEvalResult {
  readonly renderer: string;
  /** milliseconds spent compiling + linking, and drawing + reading back */
  readonly ms: { readonly compile: number; readonly draw: number };
  /** base64 of the float32 results: [program][job] */
  readonly results: string[][];
}

/** Runs in the browser (self-contained: page.evaluate serialises it). Throws with the info log on compile errors. */
export function gpuEvaluate(args: GpuEvalArgs): GpuEvalResult {
  const { programs, pointSets, size } = args;
  const t0 = performance.now();
  const canvas = document.createElement('canvas');
  canvas.width = size;
  canvas.height = size;
  const gl = canvas.getContext('webgl2', { antialias: false });
  if (!gl) throw new Error('no WebGL2 context');
  if (!gl.getExtension('EXT_color_buffer_float')) throw new Error('EXT_color_buffer_float unavailable');
  const dbg = gl.getExtension('WEBGL_debug_renderer_info');
  const renderer = String(gl.getParameter(dbg ? dbg.UNMASKED_RENDERER_WEBGL : gl.RENDERER));

  const compile = (type: number, src: string, name: string): WebGLShader => {
    const s = gl.createShader(type)!;
    gl.shaderSource(s, src);
    gl.compileShader(s);
    if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) throw new Error(`${name}: ${gl.getShaderInfoLog(s)}`);
    return s;
  };
  const vs = compile(
    gl.VERTEX_SHADER,
    '#version 300 es\nvoid main() {\n  vec2 v = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));\n  gl_Position = vec4(v * 2.0 - 1.0, 0.0, 1.0);\n}',
    'vertex',
  );
  const linked = programs.map((p) => {
    const prog = gl.createProgram()!;
    gl.attachShader(prog, vs);
    gl.attachShader(prog, compile(gl.FRAGMENT_SHADER, p.fragment, p.name));
    gl.linkProgram(prog);
    if (!gl.getProgramParameter(prog, gl.LINK_STATUS)) throw new Error(`${p.name}: link: ${gl.getProgramInfoLog(prog)}`);
    return prog;
  });

  for (const prog of linked) gl.getProgramParameter(prog, gl.LINK_STATUS); // (compiled by now)
  const t1 = performance.now();
  const pointTextures = pointSets.map((pts) => {
    const t = gl.createTexture();
    gl.bindTexture(gl.TEXTURE_2D, t);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA32F, size, size, 0, gl.RGBA, gl.FLOAT, new Float32Array(pts));
    return t;
  });
  const target = gl.createTexture();
  gl.bindTexture(gl.TEXTURE_2D, target);
  gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA32F, size, size, 0, gl.RGBA, gl.FLOAT, null);
  const fb = gl.createFramebuffer();
  gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
  gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, target, 0);
  const status = gl.checkFramebufferStatus(gl.FRAMEBUFFER);
  if (status !== gl.FRAMEBUFFER_COMPLETE) throw new Error(`RGBA32F framebuffer incomplete: 0x${status.toString(16)}`);
  gl.viewport(0, 0, size, size);
  gl.disable(gl.BLEND);
  gl.disable(gl.DITHER);

  const toBase64 = (f: Float32Array): string => {
    const bytes = new Uint8Array(f.buffer, f.byteOffset, f.byteLength);
    let bin = '';
    for (let i = 0; i < bytes.length; i += 0x8000) bin += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
    return btoa(bin);
  };
  const buf = new Float32Array(size * size * 4);
  const results = programs.map((p, pi) => {
    const prog = linked[pi];
    gl.useProgram(prog);
    gl.uniform1i(gl.getUniformLocation(prog, 'u_points'), 0);
    const modeLoc = gl.getUniformLocation(prog, 'u_mode');
    gl.activeTexture(gl.TEXTURE0);
    return p.jobs.map(([mode, set]) => {
      gl.uniform1i(modeLoc, mode);
      gl.bindTexture(gl.TEXTURE_2D, pointTextures[set]);
      gl.clearColor(1e30, 1e30, 1e30, 1e30); // an undrawn texel cannot pass
      gl.clear(gl.COLOR_BUFFER_BIT);
      gl.drawArrays(gl.TRIANGLES, 0, 3);
      gl.readPixels(0, 0, size, size, gl.RGBA, gl.FLOAT, buf);
      return toBase64(buf);
    });
  });
  const err = gl.getError();
  if (err !== gl.NO_ERROR) throw new Error(`GL error 0x${err.toString(16)}`);
  return { renderer, ms: { compile: t1 - t0, draw: performance.now() - t1 }, results };
}

/** Decodes one gpuEvaluate result. */
export function decodeFloats(b64: string): Float32Array {
  const bytes = Buffer.from(b64, 'base64');
  const copy = new Uint8Array(bytes.length);
  copy.set(bytes);
  return new Float32Array(copy.buffer);
}

/** Runs gpuEvaluate on the page and decodes the results: [program][job]. */
export async function evaluateOnGpu(page: Page, args: GpuEvalArgs): Promise<{ renderer: string; ms: GpuEvalResult['ms']; results: Float32Array[][] }> {
  const res = await page.evaluate(gpuEvaluate, args);
  return { renderer: res.renderer, ms: res.ms, results: res.results.map((jobs) => jobs.map(decodeFloats)) };
}

export interface Stats {
  /** max |gpu − expected| per component */
  readonly maxAbs: number[];
  /** max |gpu − expected| / max(1, |expected|) per component */
  readonly maxScaled: number[];
  /** number of points compared */
  readonly points: number;
  /** point index of the largest absolute error (any component) */
  readonly worst: number;
  /** identical float32 values (all compared components) */
  readonly identical: boolean;
}

/**
 * Compares components [0, comps) of a GPU result with `expected(i)` at the point indices `indices`.
 * A NaN or infinity on either side counts as an infinite error.
 */
export function compare(
  gpu: Float32Array,
  expected: (i: number) => ArrayLike<number>,
  indices: Iterable<number>,
  comps = 4,
): Stats {
  const maxAbs = new Array<number>(comps).fill(0);
  const maxScaled = new Array<number>(comps).fill(0);
  let worst = -1;
  let worstErr = -1;
  let points = 0;
  let identical = true;
  for (const i of indices) {
    points++;
    const e = expected(i);
    for (let k = 0; k < comps; k++) {
      const g = gpu[4 * i + k];
      const c = e[k];
      const d = Number.isFinite(g) && Number.isFinite(c) ? Math.abs(g - c) : Infinity;
      if (d !== 0) identical = false;
      if (d > maxAbs[k]) maxAbs[k] = d;
      const s = d / Math.max(1, Math.abs(c));
      if (s > maxScaled[k]) maxScaled[k] = s;
      if (d > worstErr) {
        worstErr = d;
        worst = i;
      }
    }
  }
  return { maxAbs, maxScaled, points, worst, identical };
}

export const range = (from: number, to: number): number[] => Array.from({ length: to - from }, (_, i) => from + i);

// ---- wide points: inputs of more than one vec3 -----------------------------------------------
// A point of K texels (K vec4 inputs): the point set's first size/K rows hold every point's
// first vec4, the next size/K rows the second, and so on. evalWideFragment's modes are vec4
// expressions of `vec4 t[K]`; the result of point i is at index i (texel (i % size, i / size)),
// and the rows below size/K of a result are left over and not meaningful.

export interface WideFragmentSpec {
  /** #include lines of the entry */
  readonly includes: readonly string[];
  /** vec4 expressions of `vec4 t[texelsPerPoint]`, selected by u_mode = index */
  readonly modes: readonly string[];
  /** K: vec4 inputs per point; must divide the point set's size */
  readonly texelsPerPoint: number;
}

/** A fragment shader like evalFragment's, whose modes see the K input vec4s of a point as t[0..K-1]. */
export function evalWideFragment(spec: WideFragmentSpec, sources: Readonly<Record<string, string>>, size: number): string {
  const k = spec.texelsPerPoint;
  if (!(k >= 1 && size % k === 0)) throw new Error(`texelsPerPoint ${k} must divide the size ${size}`);
  const fetches = Array.from({ length: k }, (_, j) => `texelFetch(u_points, ivec2(gl_FragCoord.xy) + ivec2(0, ${j * (size / k)}), 0)`);
  return modeSwitchFragment('<virtual>/wide-eval.frag.glsl', spec, [`  vec4 t[${k}] = vec4[${k}](${fetches.join(', ')});`], sources);
}

/**
 * Lays out points of K vec4s each (4·K numbers per point, as float32) for evalWideFragment: a
 * point set of size × size texels. At most size²/K points; unused texels are 0.
 */
export function packWidePoints(points: readonly (readonly number[])[], size: number, texelsPerPoint: number): number[] {
  const k = texelsPerPoint;
  const perBlock = (size * size) / k;
  if (points.length > perBlock) throw new Error(`${points.length} points do not fit: at most ${perBlock} of ${k} texels in ${size}×${size}`);
  const out = new Array<number>(size * size * 4).fill(0);
  points.forEach((pt, i) => {
    if (pt.length !== 4 * k) throw new Error(`point ${i} has ${pt.length} numbers, not ${4 * k}`);
    for (let j = 0; j < k; j++) for (let c = 0; c < 4; c++) out[4 * (j * perBlock + i) + c] = Math.fround(pt[4 * j + c]);
  });
  return out;
}
