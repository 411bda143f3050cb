// The pixel inspector's GPU side: the frame drawn again with INSPECT (shaders/inspect/inspect-pass.glsl)
// into a 3×3 block of four RGBA32F targets around one pixel, one page of four slots per draw, read
// back as floats. The 3×3 block gives the bump magnifier its neighbours. The block is drawn in a
// 4×4 target from an even origin, so the GPU's 2×2 derivative quads (the band-limit footprint)
// pair the same pixels as on screen. No DOM here.
//
// Blended (alphaMode BLEND) primitives are read as layers, nearest first, by depth peeling at the
// centre pixel: each layer's pages draw the blended triangles nearest-wins behind u_inspectPeel,
// the depth of the layer before. What they are blended over (the opaque model, the floor or the
// background, lit as on screen) is drawn once more, without INSPECT, into an RGBA8 target.

import type { MeshPass, Renderer, Frame } from '../render/renderer';
import { INSPECT_PAGES, INSPECT_SLOTS, SLOT, SLOTS_PER_PAGE } from './layout';
import { createInspectTarget } from './targets';
import './inspect-shaders'; // registers the INSPECT pass before it compiles

/** The slots of the 3×3 pixels around the inspected one: `slots[j * 3 + i]` is pixel (x − 1 + i, y − 1 + j) in GL rows (bottom-up). */
export interface InspectPixels {
  /** INSPECT_SLOTS × 4 floats per pixel: the opaque surface. */
  slots: Float32Array[];
  /** The blended surfaces over the centre pixel, nearest first, each as `slots`; empty where none. */
  layers: Float32Array[][];
  /** With layers: the canvas colour they are blended over (premultiplied sRGB 0–1, alpha), else null. */
  behind: [number, number, number, number] | null;
  /** The inspected pixel in device pixels, GL rows (origin bottom left). */
  x: number;
  y: number;
  /** Time the read-back took: every page drawn and read (ms). */
  ms: number;
  /** Pages drawn (INSPECT_PAGES for the opaque surface, as many again per blended layer). */
  pages: number;
  shaderError: string | null;
}

const SIZE = 3;
/** The target: SIZE rounded up to whole 2×2 quads, plus one for an odd start. */
const TARGET = 4;
const CENTRE = 4;
/** Blended layers read at most over one pixel (a glass's front and back faces, and one more of each). */
export const MAX_BLEND_LAYERS = 4;

/**
 * Reads the inspector's slots around GL pixel (x, y); with `blended`, also the blended layers over
 * it (at most MAX_BLEND_LAYERS) and the colour behind them.
 */
export function readInspectPixels(gl: WebGL2RenderingContext, renderer: Renderer, frame: Frame, x: number, y: number, blended = false): InspectPixels {
  if (!gl.getExtension('EXT_color_buffer_float')) throw new Error('the pixel inspector needs EXT_color_buffer_float (float render targets), which this GPU lacks');
  const t0 = performance.now();
  const previous = gl.getParameter(gl.FRAMEBUFFER_BINDING) as WebGLFramebuffer | null;
  let shaderError: string | null = null;
  let pages = 0;
  const texel = new Float32Array(SIZE * SIZE * 4);
  const [x0, y0] = [x - 1, y - 1];
  const origin: [number, number] = [x0 - (x0 & 1), y0 - (y0 & 1)];

  /** The 3×3 pixels' slots of one surface; stops after page 0 when `stopUncovered` and the centre is not covered. */
  const readSurface = (draws: 'opaque' | 'blended', peel: number, stopUncovered: boolean): Float32Array[] => {
    const slots = Array.from({ length: SIZE * SIZE }, () => new Float32Array(INSPECT_SLOTS * 4));
    for (let page = 0; page < INSPECT_PAGES; page++) {
      const pass: MeshPass = {
        defines: { INSPECT: true },
        origin,
        draws,
        uniforms: (g, program) => {
          g.uniform1i(program.location('u_inspectPage'), page);
          g.uniform1f(program.location('u_inspectPeel'), peel);
        },
      };
      const stats = renderer.render(frame, pass);
      pages++;
      shaderError ??= stats.shaderError;
      for (let t = 0; t < SLOTS_PER_PAGE; t++) {
        const slot = page * SLOTS_PER_PAGE + t;
        if (slot >= INSPECT_SLOTS) continue;
        gl.readBuffer(gl.COLOR_ATTACHMENT0 + t);
        gl.readPixels(x0 - origin[0], y0 - origin[1], SIZE, SIZE, gl.RGBA, gl.FLOAT, texel);
        for (let p = 0; p < SIZE * SIZE; p++) slots[p].set(texel.subarray(p * 4, p * 4 + 4), slot * 4);
      }
      // Page 0 holds SLOT.COVER: an uncovered blended layer ends the peeling without its other pages.
      if (page === 0 && stopUncovered && !(slots[CENTRE][SLOT.COVER * 4] > 0.5)) break;
    }
    return slots;
  };

  const floats = createInspectTarget(gl, gl.RGBA32F, SLOTS_PER_PAGE, TARGET, TARGET);
  let slots: Float32Array[] = [];
  const layers: Float32Array[][] = [];
  let behind: InspectPixels['behind'] = null;
  try {
    slots = readSurface('opaque', -1, false);
    let peel = -1;
    for (let n = 0; blended && n < MAX_BLEND_LAYERS; n++) {
      const layer = readSurface('blended', peel, true);
      const centre = layer[CENTRE];
      if (!(centre[SLOT.COVER * 4] > 0.5)) break;
      layers.push(layer);
      peel = centre[SLOT.DEPTH * 4];
    }
  } finally {
    gl.drawBuffers([gl.COLOR_ATTACHMENT0]);
    gl.readBuffer(gl.COLOR_ATTACHMENT0);
    gl.bindFramebuffer(gl.FRAMEBUFFER, previous);
    floats.dispose();
  }
  if (layers.length) {
    const bytes = createInspectTarget(gl, gl.RGBA8, 1, TARGET, TARGET);
    try {
      const stats = renderer.render(frame, { defines: {}, origin, draws: 'behind' });
      shaderError ??= stats.shaderError;
      const rgba = new Uint8Array(4);
      gl.readPixels(x - origin[0], y - origin[1], 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, rgba);
      behind = [rgba[0] / 255, rgba[1] / 255, rgba[2] / 255, rgba[3] / 255];
    } finally {
      gl.bindFramebuffer(gl.FRAMEBUFFER, previous);
      bytes.dispose();
    }
  }
  return { slots, layers, behind, x, y, ms: performance.now() - t0, pages, shaderError };
}
