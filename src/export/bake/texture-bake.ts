// The GPU half of the texture bake: every enabled layer of one material, drawn in texture space
// into four targets (mesh.frag.glsl under BAKE: base colour, occlusion-roughness-metallic,
// emission, world-space normal), the normal re-expressed in the exported primitives' own tangent
// frames (bake-normal.*.glsl), edge padding by dilation (bake-dilate.frag.glsl), and the read-back
// of each channel. One material at a time, so memory is four targets of size² plus two offset
// textures, freed before the next.

import type { ShaderError } from '../../gl/program';
import { createGeometry, deleteGeometry, type AttributeData, type Geometry } from '../../gl/geometry';
import type { ProgramCache } from '../../render/program-cache';
import './bake-shaders'; // registers the bake's entry points before they compile

export const BAKE_NORMAL_VS = 'entry/bake-normal.vert.glsl';
export const BAKE_NORMAL_FS = 'entry/bake-normal.frag.glsl';
export const BAKE_DILATE_FS = 'entry/bake-dilate.frag.glsl';
export const BAKE_RESOLVE_FS = 'entry/bake-resolve.frag.glsl';
const FULLSCREEN_VS = 'entry/fullscreen.vert.glsl';

/** What the four targets hold after a bake (texel row 0 = v 0, the image's top row). */
export interface BakedChannels {
  size: number;
  /** sRGB base colour and alpha, RGBA 8-bit. */
  baseColor: Uint8Array;
  /** Occlusion, roughness, metallic (glTF's R, G, B), RGBA 8-bit (A = 255). */
  orm: Uint8Array;
  /** Tangent-space normal n/2 + 1/2, RGBA 8-bit. */
  normal: Uint8Array;
  /** Linear emission, RGBA float. */
  emissive: Float32Array;
  /** Texels the triangles cover (before padding). */
  coveredTexels: number;
}

/** A primitive of the exported file in texture space: its normals and tangents, and where its corners go. */
export interface FrameGeometry {
  normals: Float32Array;
  tangents: Float32Array;
  bakeUv: Float32Array;
  indices: Uint32Array;
  /** The node's normal matrix (inverse transpose) and upper 3×3, column-major. */
  normalMatrix: Float32Array;
  tangentMatrix: Float32Array;
}

interface Target {
  texture: WebGLTexture;
  internalFormat: number;
  format: number;
  type: number;
}

export class TextureBaker {
  private targets: Target[] = [];
  private fbo: WebGLFramebuffer;
  private scratch: WebGLFramebuffer;

  constructor(
    private gl: WebGL2RenderingContext,
    private programs: ProgramCache,
    readonly size: number,
  ) {
    if (!gl.getExtension('EXT_color_buffer_float')) throw new Error('baking needs float render targets (EXT_color_buffer_float), which this GPU lacks');
    const max = gl.getParameter(gl.MAX_TEXTURE_SIZE) as number;
    if (size > max) throw new Error(`a ${size} px bake exceeds this GPU's texture limit of ${max} px`);
    this.fbo = gl.createFramebuffer()!;
    this.scratch = gl.createFramebuffer()!;
    const rgba8 = { internalFormat: gl.RGBA8, format: gl.RGBA, type: gl.UNSIGNED_BYTE };
    const rgba16f = { internalFormat: gl.RGBA16F, format: gl.RGBA, type: gl.HALF_FLOAT };
    // base colour, ORM, emission, world normal: mesh.frag.glsl's bake outputs 0–3.
    this.targets = [rgba8, rgba8, rgba16f, rgba16f].map((f) => ({ texture: this.texture(f.internalFormat, f.format, f.type), ...f }));
  }

  private texture(internalFormat: number, format: number, type: number): WebGLTexture {
    const gl = this.gl;
    const t = gl.createTexture()!;
    gl.bindTexture(gl.TEXTURE_2D, t);
    gl.texImage2D(gl.TEXTURE_2D, 0, internalFormat, this.size, this.size, 0, format, type, null);
    for (const p of [gl.TEXTURE_MIN_FILTER, gl.TEXTURE_MAG_FILTER]) gl.texParameteri(gl.TEXTURE_2D, p, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
    return t;
  }

  private bindTargets(textures: WebGLTexture[]): void {
    const gl = this.gl;
    gl.bindFramebuffer(gl.FRAMEBUFFER, this.fbo);
    const attachments = textures.map((t, i) => {
      gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0 + i, gl.TEXTURE_2D, t, 0);
      return gl.COLOR_ATTACHMENT0 + i;
    });
    for (let i = textures.length; i < 4; i++) gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0 + i, gl.TEXTURE_2D, null, 0);
    gl.drawBuffers(attachments);
    const status = gl.checkFramebufferStatus(gl.FRAMEBUFFER);
    if (status !== gl.FRAMEBUFFER_COMPLETE) throw new Error(`the bake's render targets are not usable on this GPU (framebuffer status 0x${status.toString(16)})`);
    gl.viewport(0, 0, this.size, this.size);
  }

  /**
   * Pass 1: the caller draws the material's primitives (Renderer.bake) into the four cleared
   * targets, in bands of rows (a scissor each), waiting for the GPU between bands without
   * blocking: a 2048² bake of a big model is tens of seconds of software rendering, and the page
   * must keep answering (and the export stay cancellable) meanwhile. Returns the compile error, if any.
   */
  async drawSurface(draw: () => ShaderError | null, options: { bands?: number; signal?: AbortSignal; onBand?: (done: number, of: number) => void } = {}): Promise<ShaderError | null> {
    const gl = this.gl;
    const bands = Math.max(1, Math.min(this.size, options.bands ?? Math.ceil(this.size / 256)));
    this.bindTargets(this.targets.map((t) => t.texture));
    gl.clearColor(0, 0, 0, 0);
    gl.clear(gl.COLOR_BUFFER_BIT);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    try {
      for (let b = 0; b < bands; b++) {
        if (options.signal?.aborted) throw new DOMException('The export was cancelled', 'AbortError');
        const y0 = Math.floor((b * this.size) / bands);
        const y1 = Math.floor(((b + 1) * this.size) / bands);
        this.bindTargets(this.targets.map((t) => t.texture));
        gl.enable(gl.SCISSOR_TEST);
        gl.scissor(0, y0, this.size, y1 - y0);
        const error = draw();
        gl.disable(gl.SCISSOR_TEST);
        gl.bindFramebuffer(gl.FRAMEBUFFER, null);
        if (error) return error;
        await this.gpuDone();
        options.onBand?.(b + 1, bands);
      }
      return null;
    } finally {
      gl.disable(gl.SCISSOR_TEST);
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    }
  }

  /** Resolves once the GPU has finished what was sent, polling a fence between tasks (never a blocking wait). */
  private async gpuDone(): Promise<void> {
    const gl = this.gl;
    const sync = gl.fenceSync(gl.SYNC_GPU_COMMANDS_COMPLETE, 0);
    if (!sync) return;
    gl.flush();
    try {
      while (gl.clientWaitSync(sync, 0, 0) === gl.TIMEOUT_EXPIRED) await new Promise((resolve) => setTimeout(resolve, 4));
    } finally {
      gl.deleteSync(sync);
    }
  }

  /**
   * Pass 2 and read-out: the tangent-space normal in the exported frames, padding by `padding`
   * texels, and every channel read back.
   */
  finish(frames: readonly FrameGeometry[], padding: number): BakedChannels {
    const gl = this.gl;
    const [baseColor, orm, emissive, worldNormal] = this.targets;
    const normal = { texture: this.texture(gl.RGBA8, gl.RGBA, gl.UNSIGNED_BYTE), internalFormat: gl.RGBA8, format: gl.RGBA, type: gl.UNSIGNED_BYTE };
    const offsets = [0, 1].map(() => this.texture(gl.RGBA8, gl.RGBA, gl.UNSIGNED_BYTE));
    try {
      this.encodeNormals(frames, worldNormal.texture, normal.texture);
      // Seed: offset 0 wherever pass 2 wrote (its coverage is pass 1's, through the same UVs).
      this.fullscreen(BAKE_RESOLVE_FS, offsets[0], (p) => {
        this.bindSampler(p, 'u_source', 0, normal.texture);
        gl.uniform1i(p.location('u_seed'), 1);
      });
      const covered = this.countCovered(offsets[0]);
      let current = 0;
      for (let i = 0; i < Math.min(127, padding); i++) {
        this.fullscreen(BAKE_DILATE_FS, offsets[1 - current], (p) => this.bindSampler(p, 'u_offsets', 0, offsets[current]));
        current = 1 - current;
      }
      const read = (source: Target, background: readonly number[]) => this.resolve(source, offsets[current], background);
      return {
        size: this.size,
        baseColor: read(baseColor, [0.5, 0.5, 0.5, 1]) as Uint8Array,
        orm: read(orm, [1, 1, 0, 1]) as Uint8Array,
        normal: read(normal, [0.5, 0.5, 1, 1]) as Uint8Array,
        emissive: read(emissive, [0, 0, 0, 1]) as Float32Array,
        coveredTexels: covered,
      };
    } finally {
      gl.deleteTexture(normal.texture);
      for (const t of offsets) gl.deleteTexture(t);
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    }
  }

  private encodeNormals(frames: readonly FrameGeometry[], worldNormal: WebGLTexture, into: WebGLTexture): void {
    const gl = this.gl;
    const program = this.programs.get(BAKE_NORMAL_VS, BAKE_NORMAL_FS, {});
    if (!('handle' in program)) throw program;
    this.bindTargets([into]);
    gl.clearColor(0, 0, 0, 0);
    gl.clear(gl.COLOR_BUFFER_BIT);
    gl.useProgram(program.handle);
    this.bindSampler(program, 'u_worldNormal', 0, worldNormal);
    for (const f of frames) {
      const attributes: AttributeData[] = [
        { location: 1, size: 3, data: f.normals },
        { location: 4, size: 4, data: f.tangents },
        { location: 14, size: 2, data: f.bakeUv },
      ];
      const geometry: Geometry = createGeometry(gl, attributes, f.indices);
      try {
        gl.uniformMatrix3fv(program.location('u_normalMatrix'), false, f.normalMatrix);
        gl.uniformMatrix3fv(program.location('u_tangentMatrix'), false, f.tangentMatrix);
        gl.bindVertexArray(geometry.vao);
        gl.drawElements(gl.TRIANGLES, geometry.count, gl.UNSIGNED_INT, 0);
      } finally {
        gl.bindVertexArray(null);
        deleteGeometry(gl, geometry);
      }
    }
  }

  private bindSampler(program: { location(name: string): WebGLUniformLocation | null }, name: string, unit: number, texture: WebGLTexture): void {
    const gl = this.gl;
    gl.activeTexture(gl.TEXTURE0 + unit);
    gl.bindTexture(gl.TEXTURE_2D, texture);
    gl.uniform1i(program.location(name), unit);
  }

  /** A full-screen pass of `fs` into `into` (one target). */
  private fullscreen(fs: string, into: WebGLTexture, setup: (p: { location(name: string): WebGLUniformLocation | null }) => void): void {
    const gl = this.gl;
    const program = this.programs.get(FULLSCREEN_VS, fs, {});
    if (!('handle' in program)) throw program;
    this.bindTargets([into]);
    gl.useProgram(program.handle);
    setup(program);
    gl.drawArrays(gl.TRIANGLES, 0, 3);
  }

  /** Covered texels of the seed offsets (their b = 1). */
  private countCovered(seed: WebGLTexture): number {
    const pixels = this.readTexture({ texture: seed, internalFormat: this.gl.RGBA8, format: this.gl.RGBA, type: this.gl.UNSIGNED_BYTE }) as Uint8Array;
    let n = 0;
    for (let i = 2; i < pixels.length; i += 4) if (pixels[i] > 127) n++;
    return n;
  }

  /** `source` with every padded texel copied from its offset, read back. */
  private resolve(source: Target, offsets: WebGLTexture, background: readonly number[]): Uint8Array | Float32Array {
    const gl = this.gl;
    const out: Target = { ...source, texture: this.texture(source.internalFormat, source.format, source.type) };
    try {
      this.fullscreen(BAKE_RESOLVE_FS, out.texture, (p) => {
        this.bindSampler(p, 'u_source', 0, source.texture);
        this.bindSampler(p, 'u_offsets', 1, offsets);
        gl.uniform1i(p.location('u_seed'), 0);
        gl.uniform4fv(p.location('u_background'), background);
      });
      return this.readTexture(out);
    } finally {
      gl.deleteTexture(out.texture);
    }
  }

  private readTexture(t: Target): Uint8Array | Float32Array {
    const gl = this.gl;
    gl.bindFramebuffer(gl.FRAMEBUFFER, this.scratch);
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, t.texture, 0);
    gl.readBuffer(gl.COLOR_ATTACHMENT0);
    const n = this.size * this.size * 4;
    let pixels: Uint8Array | Float32Array;
    if (t.type === gl.UNSIGNED_BYTE) {
      pixels = new Uint8Array(n);
      gl.readPixels(0, 0, this.size, this.size, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
    } else {
      pixels = new Float32Array(n);
      gl.readPixels(0, 0, this.size, this.size, gl.RGBA, gl.FLOAT, pixels);
    }
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    return pixels;
  }

  dispose(): void {
    const gl = this.gl;
    for (const t of this.targets) gl.deleteTexture(t.texture);
    this.targets = [];
    gl.deleteFramebuffer(this.fbo);
    gl.deleteFramebuffer(this.scratch);
  }
}
