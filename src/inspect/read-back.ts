// The pixel inspector's GPU side: the frame drawn again with INSPECT (shaders/inspect/inspect-pass.glsl)
// into a 3×3 block of four RGBA32F targets around one pixel, one page of four slots per draw, read
// back as floats. The 3×3 block gives the bump magnifier its neighbours. The block is drawn in a
// 4×4 target from an even origin, so the GPU's 2×2 derivative quads (the band-limit footprint)
// pair the same pixels as on screen. No DOM here.

import type { MeshPass, Renderer, Frame } from '../render/renderer';
import { INSPECT_PAGES, INSPECT_SLOTS, SLOTS_PER_PAGE } from './layout';
import './inspect-shaders'; // registers the INSPECT pass before it compiles

/** The slots of the 3×3 pixels around the inspected one: `slots[j * 3 + i]` is pixel (x − 1 + i, y − 1 + j) in GL rows (bottom-up). */
export interface InspectPixels {
  /** INSPECT_SLOTS × 4 floats per pixel. */
  slots: Float32Array[];
  /** The inspected pixel in device pixels, GL rows (origin bottom left). */
  x: number;
  y: number;
  /** Time the read-back took: every page drawn and read (ms). */
  ms: number;
  shaderError: string | null;
}

const SIZE = 3;
/** The target: SIZE rounded up to whole 2×2 quads, plus one for an odd start. */
const TARGET = 4;

export function readInspectPixels(gl: WebGL2RenderingContext, renderer: Renderer, frame: Frame, x: number, y: number): InspectPixels {
  if (!gl.getExtension('EXT_color_buffer_float')) throw new Error('the pixel inspector needs EXT_color_buffer_float (float render targets), which this GPU lacks');
  const t0 = performance.now();
  const previous = gl.getParameter(gl.FRAMEBUFFER_BINDING) as WebGLFramebuffer | null;
  const fbo = gl.createFramebuffer()!;
  const textures: WebGLTexture[] = [];
  const depth = gl.createRenderbuffer()!;
  const slots = Array.from({ length: SIZE * SIZE }, () => new Float32Array(INSPECT_SLOTS * 4));
  let shaderError: string | null = null;
  try {
    gl.bindFramebuffer(gl.FRAMEBUFFER, fbo);
    const attachments: number[] = [];
    for (let t = 0; t < SLOTS_PER_PAGE; t++) {
      const tex = gl.createTexture()!;
      textures.push(tex);
      gl.bindTexture(gl.TEXTURE_2D, tex);
      gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA32F, TARGET, TARGET);
      gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0 + t, gl.TEXTURE_2D, tex, 0);
      attachments.push(gl.COLOR_ATTACHMENT0 + t);
    }
    gl.bindRenderbuffer(gl.RENDERBUFFER, depth);
    gl.renderbufferStorage(gl.RENDERBUFFER, gl.DEPTH_COMPONENT24, TARGET, TARGET);
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, depth);
    gl.drawBuffers(attachments);
    const status = gl.checkFramebufferStatus(gl.FRAMEBUFFER);
    if (status !== gl.FRAMEBUFFER_COMPLETE) throw new Error(`the pixel inspector's float targets are incomplete (status 0x${status.toString(16)})`);
    const texel = new Float32Array(SIZE * SIZE * 4);
    const [x0, y0] = [x - 1, y - 1];
    const origin: [number, number] = [x0 - (x0 & 1), y0 - (y0 & 1)];
    for (let page = 0; page < INSPECT_PAGES; page++) {
      const pass: MeshPass = {
        defines: { INSPECT: true },
        origin,
        uniforms: (g, program) => g.uniform1i(program.location('u_inspectPage'), page),
      };
      const stats = renderer.render(frame, pass);
      shaderError ??= stats.shaderError;
      for (let t = 0; t < SLOTS_PER_PAGE; t++) {
        gl.readBuffer(gl.COLOR_ATTACHMENT0 + t);
        gl.readPixels(x0 - origin[0], y0 - origin[1], SIZE, SIZE, gl.RGBA, gl.FLOAT, texel);
        const slot = page * SLOTS_PER_PAGE + t;
        if (slot >= INSPECT_SLOTS) continue;
        for (let p = 0; p < SIZE * SIZE; p++) slots[p].set(texel.subarray(p * 4, p * 4 + 4), slot * 4);
      }
    }
  } finally {
    gl.drawBuffers([gl.COLOR_ATTACHMENT0]);
    gl.readBuffer(gl.COLOR_ATTACHMENT0);
    gl.bindFramebuffer(gl.FRAMEBUFFER, previous);
    gl.deleteFramebuffer(fbo);
    for (const t of textures) gl.deleteTexture(t);
    gl.deleteRenderbuffer(depth);
  }
  return { slots, x, y, ms: performance.now() - t0, shaderError };
}
