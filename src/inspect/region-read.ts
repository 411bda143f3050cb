// The inspector's INSPECT pass (shaders/inspect/inspect-pass.glsl) over rectangles of the frame
// instead of one pixel: the noise lab samples its line on the model with it (a row under the
// pointer, or small boxes along a line drawn on the model: the pass is a heavy shader, so a
// diagonal is read as a chain of boxes, not one box around it). Only the pages asked for are
// drawn, one draw per page and rectangle into four RGBA32F targets sized for the largest
// rectangle. Each rectangle is drawn from an even origin, so the 2×2 quads the GPU takes
// derivatives over (dFdx, dFdy: the band-limit footprint) pair the same pixels as on screen.
// Synchronous: readPixels of float targets. No DOM here.

import type { Frame, MeshPass, Renderer } from '../render/renderer';
import { INSPECT_SLOTS, SLOTS_PER_PAGE } from './layout';
import { createInspectTarget } from './targets';
import './inspect-shaders'; // registers the INSPECT pass before it compiles

/** A device-pixel rectangle of the frame, GL rows (origin bottom left). */
export interface RegionRect {
  x: number;
  y: number;
  width: number;
  height: number;
}

export interface InspectRegion extends RegionRect {
  /** slots[s] holds slot s for every pixel (4 floats each, row-major from the rectangle's bottom row); only the asked pages' slots are filled. */
  slots: Map<number, Float32Array>;
  shaderError: string | null;
  ms: number;
}

/** Reads the INSPECT slots of `pages` over each of `rects` (clamped by the caller to the frame); `ms` is the whole read's time. */
export function readInspectRegions(gl: WebGL2RenderingContext, renderer: Renderer, frame: Frame, rects: readonly RegionRect[], pages: readonly number[]): InspectRegion[] {
  if (!gl.getExtension('EXT_color_buffer_float')) throw new Error('sampling the model needs EXT_color_buffer_float (float render targets), which this GPU lacks');
  const t0 = performance.now();
  const even = (v: number): number => v - (v & 1);
  const width = Math.max(2, ...rects.map((r) => r.width + (r.x & 1)));
  const height = Math.max(2, ...rects.map((r) => r.height + (r.y & 1)));
  const previous = gl.getParameter(gl.FRAMEBUFFER_BINDING) as WebGLFramebuffer | null;
  const regions: InspectRegion[] = rects.map((r) => ({ ...r, slots: new Map(), shaderError: null, ms: 0 }));
  let shaderError: string | null = null;
  const target = createInspectTarget(gl, gl.RGBA32F, SLOTS_PER_PAGE, width, height);
  try {
    for (const region of regions)
      for (const page of pages) {
        const pass: MeshPass = {
          defines: { INSPECT: true },
          origin: [even(region.x), even(region.y)],
          uniforms: (g, program) => g.uniform1i(program.location('u_inspectPage'), page),
        };
        shaderError ??= renderer.render(frame, pass).shaderError;
        for (let t = 0; t < SLOTS_PER_PAGE; t++) {
          const slot = page * SLOTS_PER_PAGE + t;
          if (slot >= INSPECT_SLOTS) continue;
          const data = new Float32Array(region.width * region.height * 4);
          gl.readBuffer(gl.COLOR_ATTACHMENT0 + t);
          gl.readPixels(region.x & 1, region.y & 1, region.width, region.height, gl.RGBA, gl.FLOAT, data);
          region.slots.set(slot, data);
        }
      }
  } finally {
    gl.drawBuffers([gl.COLOR_ATTACHMENT0]);
    gl.readBuffer(gl.COLOR_ATTACHMENT0);
    gl.bindFramebuffer(gl.FRAMEBUFFER, previous);
    target.dispose();
  }
  const ms = performance.now() - t0;
  for (const region of regions) Object.assign(region, { shaderError, ms });
  return regions;
}
