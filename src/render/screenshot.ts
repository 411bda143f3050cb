// Off-screen rendering for screenshots: the frame is drawn into a multisampled framebuffer of
// the requested size (not an upscaled canvas), resolved, read back and encoded as PNG.

function createFramebuffer(gl: WebGL2RenderingContext, w: number, h: number, samples: number) {
  const fbo = gl.createFramebuffer()!;
  gl.bindFramebuffer(gl.FRAMEBUFFER, fbo);
  const color = gl.createRenderbuffer()!;
  gl.bindRenderbuffer(gl.RENDERBUFFER, color);
  if (samples > 1) gl.renderbufferStorageMultisample(gl.RENDERBUFFER, samples, gl.RGBA8, w, h);
  else gl.renderbufferStorage(gl.RENDERBUFFER, gl.RGBA8, w, h);
  gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, color);
  const depth = gl.createRenderbuffer()!;
  gl.bindRenderbuffer(gl.RENDERBUFFER, depth);
  if (samples > 1) gl.renderbufferStorageMultisample(gl.RENDERBUFFER, samples, gl.DEPTH_COMPONENT24, w, h);
  else gl.renderbufferStorage(gl.RENDERBUFFER, gl.DEPTH_COMPONENT24, w, h);
  gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, depth);
  const dispose = () => {
    gl.deleteFramebuffer(fbo);
    gl.deleteRenderbuffer(color);
    gl.deleteRenderbuffer(depth);
  };
  return { fbo, dispose };
}

/**
 * Draws a frame of `width` × `height` off-screen (multisampled like the canvas, then resolved) and
 * reads it back, top row first.
 */
export function renderToImageData(
  gl: WebGL2RenderingContext,
  width: number,
  height: number,
  draw: (width: number, height: number) => void,
): ImageData {
  const maxSize = gl.getParameter(gl.MAX_RENDERBUFFER_SIZE) as number;
  if (width > maxSize || height > maxSize) throw new Error(`screenshot ${width}×${height} exceeds this GPU's limit of ${maxSize} pixels per side`);
  const samples = Math.min(4, gl.getParameter(gl.MAX_SAMPLES) as number);
  const ms = createFramebuffer(gl, width, height, samples);
  const resolved = createFramebuffer(gl, width, height, 1);
  const pixels = new Uint8Array(width * height * 4);
  try {
    gl.bindFramebuffer(gl.FRAMEBUFFER, ms.fbo);
    draw(width, height);
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, ms.fbo);
    gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, resolved.fbo);
    gl.blitFramebuffer(0, 0, width, height, 0, 0, width, height, gl.COLOR_BUFFER_BIT, gl.NEAREST);
    gl.bindFramebuffer(gl.FRAMEBUFFER, resolved.fbo);
    gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
  } finally {
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    ms.dispose();
    resolved.dispose();
  }
  // GL rows start at the bottom; images at the top.
  const image = new ImageData(width, height);
  const row = width * 4;
  for (let y = 0; y < height; y++) image.data.set(pixels.subarray((height - 1 - y) * row, (height - y) * row), y * row);
  return image;
}

export async function readPixelsToPng(
  gl: WebGL2RenderingContext,
  width: number,
  height: number,
  draw: (width: number, height: number) => void,
): Promise<Blob> {
  const image = renderToImageData(gl, width, height, draw);
  const canvas = new OffscreenCanvas(width, height);
  canvas.getContext('2d')!.putImageData(image, 0, 0);
  return canvas.convertToBlob({ type: 'image/png' });
}
