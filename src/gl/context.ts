// Creating the WebGL2 context, and the one error we raise when there is none.

export class NoWebGL2Error extends Error {
  constructor() {
    super('This browser or device has no WebGL2, which Patina needs to draw. Try a current Chrome, Firefox, Safari or Edge, or enable hardware acceleration.');
    this.name = 'NoWebGL2Error';
  }
}

export interface ContextOptions {
  antialias: boolean;
  alpha: boolean;
  preserveDrawingBuffer?: boolean;
}

export function createContext(canvas: HTMLCanvasElement, options: ContextOptions): WebGL2RenderingContext {
  const gl = canvas.getContext('webgl2', {
    antialias: options.antialias,
    alpha: options.alpha,
    depth: true,
    stencil: false,
    premultipliedAlpha: true,
    preserveDrawingBuffer: options.preserveDrawingBuffer ?? false,
    powerPreference: 'high-performance',
  });
  if (!gl) throw new NoWebGL2Error();
  return gl;
}

/** UNMASKED_RENDERER_WEBGL when the browser exposes it, else gl.RENDERER. */
export function rendererName(gl: WebGL2RenderingContext): string {
  const ext = gl.getExtension('WEBGL_debug_renderer_info');
  return String(gl.getParameter(ext ? ext.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
}
