// Per-vertex ambient occlusion of one triangle primitive on the GPU, from depth maps, refined a
// few directions at a time (step) so the page keeps drawing.
//
// Method: depth-map AO as in geo-ambient-occlusion (github.com/wwwtyro/geo-ambient-occlusion:
// one depth map per direction, one point per vertex gathered into a texel per vertex) with
// the maximum occluder distance of Substance Painter's "AO from Mesh" baker, and two changes:
//  - the camera is an orthographic one fitted to the bounding sphere with one scale for every
//    axis (ao-directions.ts directionalOrtho), where geo-ambient-occlusion scales the mesh into
//    a unit cube per axis and so distorts it;
//  - an occluder farther than maxDistance (units of R) along the direction does not occlude, so
//    this is local occlusion (creases, cavities), not sky visibility.
// Directions: a Fibonacci sphere, visited in a stride order (progressiveOrder) so the running
// mean is fair early; each contributes (w·visible, w) with w = max(n·d, 0): cosine-weighted.
// The result lives in `texture` (shaders/masks/vertex-ao.glsl reads it by gl_VertexID).
// Occluders: by default the primitive itself; a model's primitives can share one AoDepthMap and
// the whole model as occluders (model-ao.ts), so each direction's depth map is drawn once.
//
// Context loss: nothing is restored here; the owner builds a new VertexAo on the new context.

import { mat4 } from 'gl-matrix';
import { createGeometry, deleteGeometry, type Geometry } from '../../gl/geometry';
import { ShaderError } from '../../gl/program';
import { ProgramCache, type Program } from '../program-cache';
import { SHADER_SOURCES } from '../shader-sources';
import { directionalOrtho, fibonacciDirections, progressiveOrder } from './ao-directions';

export const AO_DEPTH_VS = 'entry/vertex-ao-depth.vert.glsl';
export const AO_DEPTH_FS = 'entry/vertex-ao-depth.frag.glsl';
export const AO_GATHER_VS = 'entry/vertex-ao-gather.vert.glsl';
export const AO_GATHER_FS = 'entry/vertex-ao-gather.frag.glsl';

/** Texture unit of the depth map in the gather pass (the mesh program uses 0–7). */
const DEPTH_MAP_UNIT = 8;

/**
 * Default occluder range, in units of the bounding radius R: Substance's default is 0.1 of the
 * bounding-box diagonal; for a model that fills its bounding sphere (a sphere, a vase) that
 * diagonal is 2√3·R ≈ 3.5 R, hence 0.35 R. Creases and cavities darken; the far side of a
 * large model does not.
 */
export const DEFAULT_AO_MAX_DISTANCE = 0.5;
export const DEFAULT_AO_DIRECTIONS = 32;
export const DEFAULT_AO_MAP_SIZE = 256;
/** Normal offset of the sampled point, in depth-map texels (normal-offset shadow mapping). */
const NORMAL_OFFSET_TEXELS = 1.5;
/** Depth bias, in depth-map texels. */
const DEPTH_BIAS_TEXELS = 1;

export interface VertexAoMesh {
  positions: Float32Array;
  normals: Float32Array;
  indices: Uint32Array;
}

/** Something drawn into the depth maps: a vertex array with positions at location 0, indexed (u32). */
export interface AoOccluder {
  vao: WebGLVertexArrayObject;
  count: number;
  /** gl.TRIANGLES or gl.TRIANGLE_STRIP. */
  mode: number;
}

export interface VertexAoOptions {
  directions?: number;
  mapSize?: number;
  /** Occluder range in units of bounds.radius. */
  maxDistance?: number;
  /** Program cache to share (the renderer's); otherwise the instance compiles its own. */
  programs?: ProgramCache;
  /**
   * What occludes (the whole model), drawn into `depthMap`; both must be given together, and every
   * VertexAo sharing the map must use the same bounds, directions and map size. Default: the
   * primitive alone, into a depth map of its own.
   */
  occluders?: readonly AoOccluder[];
  depthMap?: AoDepthMap;
}

/**
 * One direction's orthographic depth map, shareable by the primitives of a model: it remembers
 * which direction it holds, so primitives refined in step draw it once per direction.
 */
export class AoDepthMap {
  readonly texture: WebGLTexture;
  private readonly framebuffer: WebGLFramebuffer;
  /** Direction index the map holds (−1: none). */
  private holds = -1;

  constructor(
    private gl: WebGL2RenderingContext,
    readonly size: number,
  ) {
    this.texture = gl.createTexture()!;
    gl.bindTexture(gl.TEXTURE_2D, this.texture);
    gl.texStorage2D(gl.TEXTURE_2D, 1, gl.DEPTH_COMPONENT32F, size, size);
    nearestSampling(gl);
    this.framebuffer = attach(gl, gl.DEPTH_ATTACHMENT, this.texture);
  }

  /** Draws the occluders seen through `viewProjection` unless the map already holds direction `index`. */
  render(index: number, viewProjection: mat4, occluders: readonly AoOccluder[], program: Program): void {
    if (this.holds === index) return;
    this.holds = index;
    const gl = this.gl;
    gl.bindFramebuffer(gl.FRAMEBUFFER, this.framebuffer);
    gl.viewport(0, 0, this.size, this.size);
    gl.disable(gl.BLEND);
    gl.disable(gl.CULL_FACE); // both faces: open meshes and back faces occlude too
    gl.enable(gl.DEPTH_TEST);
    gl.depthFunc(gl.LESS);
    gl.depthMask(true);
    gl.clearDepth(1);
    gl.clear(gl.DEPTH_BUFFER_BIT);
    gl.useProgram(program.handle);
    gl.uniformMatrix4fv(program.location('u_lightViewProjection'), false, viewProjection);
    for (const o of occluders) {
      gl.bindVertexArray(o.vao);
      gl.drawElements(o.mode, o.count, gl.UNSIGNED_INT, 0);
    }
    gl.bindVertexArray(null);
  }

  dispose(): void {
    this.gl.deleteFramebuffer(this.framebuffer);
    this.gl.deleteTexture(this.texture);
  }
}

function nearestSampling(gl: WebGL2RenderingContext): void {
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
  gl.bindTexture(gl.TEXTURE_2D, null);
}

/** A framebuffer with `texture` as its one attachment; throws when incomplete. Restores the binding. */
function attach(gl: WebGL2RenderingContext, attachment: number, texture: WebGLTexture): WebGLFramebuffer {
  const previous = gl.getParameter(gl.FRAMEBUFFER_BINDING) as WebGLFramebuffer | null;
  const fbo = gl.createFramebuffer()!;
  gl.bindFramebuffer(gl.FRAMEBUFFER, fbo);
  gl.framebufferTexture2D(gl.FRAMEBUFFER, attachment, gl.TEXTURE_2D, texture, 0);
  const status = gl.checkFramebufferStatus(gl.FRAMEBUFFER);
  gl.bindFramebuffer(gl.FRAMEBUFFER, previous);
  if (status !== gl.FRAMEBUFFER_COMPLETE) {
    gl.deleteFramebuffer(fbo);
    throw new Error(`vertex AO target incomplete (0x${status.toString(16)})`);
  }
  return fbo;
}

/** Width of the per-vertex layout: texel i at (i % width, i / width), about square. */
export function aoMapWidth(vertices: number): number {
  return Math.max(1, Math.min(4096, Math.ceil(Math.sqrt(vertices))));
}

export class VertexAo {
  readonly width: number;
  readonly height: number;
  readonly directions: number;
  readonly mapSize: number;
  readonly maxDistance: number;
  /** Per vertex (r, g) = (Σ w·visible, Σ w); AO = r / g, 1 before any direction. */
  readonly texture: WebGLTexture;
  private accumulation: WebGLFramebuffer;
  /** The depth map: shared (options.depthMap) or own (ownDepthMap, freed when done). */
  private depthMap: AoDepthMap | null;
  private ownDepthMap: AoDepthMap | null = null;
  private occluders: readonly AoOccluder[];
  /** Positions and normals for the gather pass (and the indices when the primitive is its own occluder). */
  private geometry: Geometry | null;
  private ownPrograms: ProgramCache | null = null;
  private programs: ProgramCache;
  private readonly vertices: number;
  private readonly directionSet: Float32Array;
  private readonly order: number[];
  private readonly center: number[];
  private readonly fitRadius: number;
  private readonly radius: number;
  private completed = 0;
  private viewProjection = mat4.create();

  constructor(
    private gl: WebGL2RenderingContext,
    mesh: VertexAoMesh,
    bounds: { center: readonly number[]; radius: number },
    options: VertexAoOptions = {},
  ) {
    if (!gl.getExtension('EXT_color_buffer_float')) throw new Error('vertex AO needs EXT_color_buffer_float');
    // 32-bit sums when they can be blended; half floats otherwise (≈ 0.1 % per sum at 32 directions).
    const format = gl.getExtension('EXT_float_blend') ? gl.RGBA32F : gl.RGBA16F;
    this.directions = Math.max(1, Math.round(options.directions ?? DEFAULT_AO_DIRECTIONS));
    this.mapSize = Math.max(16, Math.round(options.mapSize ?? DEFAULT_AO_MAP_SIZE));
    this.maxDistance = options.maxDistance ?? DEFAULT_AO_MAX_DISTANCE;
    this.vertices = mesh.positions.length / 3;
    this.width = aoMapWidth(this.vertices);
    this.height = Math.max(1, Math.ceil(this.vertices / this.width));
    this.directionSet = fibonacciDirections(this.directions);
    this.order = progressiveOrder(this.directions);
    this.center = [bounds.center[0], bounds.center[1], bounds.center[2]];
    this.radius = bounds.radius > 0 ? bounds.radius : 1;
    // A margin of two texels, so normal-offset points on the sphere stay inside the map.
    this.fitRadius = this.radius * (1 + 4 / this.mapSize);
    if (options.programs) this.programs = options.programs;
    else this.programs = this.ownPrograms = new ProgramCache(gl, SHADER_SOURCES);

    if (!!options.occluders !== !!options.depthMap) throw new Error('VertexAo: occluders and depthMap go together');
    if (options.depthMap && options.depthMap.size !== this.mapSize) throw new Error('VertexAo: the shared depth map has another size');

    this.texture = gl.createTexture()!;
    gl.bindTexture(gl.TEXTURE_2D, this.texture);
    gl.texStorage2D(gl.TEXTURE_2D, 1, format, this.width, this.height);
    nearestSampling(gl);
    this.accumulation = attach(gl, gl.COLOR_ATTACHMENT0, this.texture);
    this.restoring(() => {
      gl.bindFramebuffer(gl.FRAMEBUFFER, this.accumulation);
      gl.clearColor(0, 0, 0, 0);
      gl.clear(gl.COLOR_BUFFER_BIT);
    });
    const attributes = [
      { location: 0, size: 3, data: mesh.positions },
      { location: 1, size: 3, data: mesh.normals },
    ];
    if (options.occluders && options.depthMap) {
      this.geometry = createGeometry(gl, attributes, new Uint32Array(0));
      this.occluders = options.occluders;
      this.depthMap = options.depthMap;
    } else {
      this.geometry = createGeometry(gl, attributes, mesh.indices);
      this.occluders = [{ vao: this.geometry.vao, count: this.geometry.count, mode: gl.TRIANGLES }];
      this.depthMap = this.ownDepthMap = new AoDepthMap(gl, this.mapSize);
    }
  }

  /** Fraction of the directions done, 0 … 1. */
  get progress(): number {
    return this.completed / this.directions;
  }

  get done(): boolean {
    return this.completed >= this.directions;
  }

  /**
   * Renders up to `budget` more directions (depth pass + gather pass each); true when all are
   * done. Leaves the framebuffer binding and viewport as it found them.
   * Throws a ShaderError when a pass does not compile.
   */
  step(budget: number): boolean {
    if (this.done || !this.geometry) return this.done;
    const depth = this.program(AO_DEPTH_VS, AO_DEPTH_FS);
    const gather = this.program(AO_GATHER_VS, AO_GATHER_FS);
    this.restoring(() => {
      for (let k = 0; k < budget && !this.done; k++) this.renderDirection(this.order[this.completed++], depth, gather);
    });
    if (this.done) this.releaseWorkingSet();
    return this.done;
  }

  /**
   * Waits until the GPU has run the passes issued so far (a one-texel read-back). Slices that
   * draw nothing on screen are not throttled by the display, so without this the commands of
   * many slices queue up ahead of the GPU and a frame the user asks for waits behind them.
   */
  waitForGpu(): void {
    const gl = this.gl;
    const texel = new Float32Array(4);
    this.restoring(() => {
      gl.bindFramebuffer(gl.FRAMEBUFFER, this.accumulation);
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.FLOAT, texel);
    });
  }

  /** AO per vertex, 1 open … 0 occluded (tests; a GPU read-back, not for every frame). */
  readBack(): Float32Array {
    const gl = this.gl;
    const texels = new Float32Array(this.width * this.height * 4);
    this.restoring(() => {
      gl.bindFramebuffer(gl.FRAMEBUFFER, this.accumulation);
      gl.readPixels(0, 0, this.width, this.height, gl.RGBA, gl.FLOAT, texels);
    });
    const ao = new Float32Array(this.vertices);
    for (let i = 0; i < this.vertices; i++) {
      const total = texels[i * 4 + 1];
      ao[i] = total > 0 ? Math.min(1, Math.max(0, texels[i * 4] / total)) : 1;
    }
    return ao;
  }

  dispose(): void {
    this.releaseWorkingSet();
    this.gl.deleteFramebuffer(this.accumulation);
    this.gl.deleteTexture(this.texture);
    this.ownPrograms?.dispose();
    this.ownPrograms = null;
  }

  private renderDirection(index: number, depth: Program, gather: Program): void {
    const gl = this.gl;
    const d = this.directionSet.subarray(index * 3, index * 3 + 3);
    directionalOrtho(this.viewProjection, d, this.center, this.fitRadius);
    const texelSize = (2 * this.fitRadius) / this.mapSize; // model units per map texel
    const depthRange = 2 * this.fitRadius; // model units per depth unit
    const depthMap = this.depthMap!;
    depthMap.render(index, this.viewProjection, this.occluders, depth);

    // Gather pass: one point per vertex, summed.
    gl.bindFramebuffer(gl.FRAMEBUFFER, this.accumulation);
    gl.viewport(0, 0, this.width, this.height);
    gl.disable(gl.DEPTH_TEST);
    gl.enable(gl.BLEND);
    gl.blendEquation(gl.FUNC_ADD);
    gl.blendFunc(gl.ONE, gl.ONE);
    gl.useProgram(gather.handle);
    gl.activeTexture(gl.TEXTURE0 + DEPTH_MAP_UNIT);
    gl.bindTexture(gl.TEXTURE_2D, depthMap.texture);
    gl.uniform1i(gather.location('u_depthMap'), DEPTH_MAP_UNIT);
    gl.uniform2i(gather.location('u_targetSize'), this.width, this.height);
    gl.uniformMatrix4fv(gather.location('u_lightViewProjection'), false, this.viewProjection);
    gl.uniform3f(gather.location('u_direction'), d[0], d[1], d[2]);
    gl.uniform1f(gather.location('u_normalOffset'), NORMAL_OFFSET_TEXELS * texelSize);
    gl.uniform1f(gather.location('u_depthBias'), (DEPTH_BIAS_TEXELS * texelSize) / depthRange);
    gl.uniform1f(gather.location('u_maxGap'), (this.maxDistance * this.radius) / depthRange);
    gl.bindVertexArray(this.geometry!.vao);
    gl.drawArrays(gl.POINTS, 0, this.vertices);
    gl.bindTexture(gl.TEXTURE_2D, null); // the next depth pass writes it
    gl.bindVertexArray(null);
    gl.disable(gl.BLEND);
  }

  private program(vs: string, fs: string): Program {
    const p = this.programs.get(vs, fs, {});
    if (p instanceof ShaderError) throw p;
    return p;
  }

  /** The mesh buffers and an own depth map are only needed while refining (a shared map is its owner's). */
  private releaseWorkingSet(): void {
    if (this.geometry) deleteGeometry(this.gl, this.geometry);
    this.ownDepthMap?.dispose();
    this.geometry = null;
    this.ownDepthMap = null;
    this.depthMap = null;
    this.occluders = [];
  }

  /** Runs `draw` and puts back the framebuffer binding, viewport and clear colour. */
  private restoring(draw: () => void): void {
    const gl = this.gl;
    const framebuffer = gl.getParameter(gl.FRAMEBUFFER_BINDING) as WebGLFramebuffer | null;
    const viewport = gl.getParameter(gl.VIEWPORT) as Int32Array;
    const clear = gl.getParameter(gl.COLOR_CLEAR_VALUE) as Float32Array;
    try {
      draw();
    } finally {
      gl.bindFramebuffer(gl.FRAMEBUFFER, framebuffer);
      gl.viewport(viewport[0], viewport[1], viewport[2], viewport[3]);
      gl.clearColor(clear[0], clear[1], clear[2], clear[3]);
    }
  }
}
