// The inspector's small render targets (read-back.ts, region-read.ts): a framebuffer of `count`
// colour textures of one format and a 24-bit depth buffer, every target drawn to. No DOM here.

export interface InspectTarget {
  fbo: WebGLFramebuffer;
  /** Deletes the framebuffer, its textures and its depth buffer. */
  dispose: () => void;
}

/** Creates and binds the target; throws (having deleted it) if it is incomplete. */
export function createInspectTarget(gl: WebGL2RenderingContext, format: number, count: number, width: number, height: number): InspectTarget {
  const fbo = gl.createFramebuffer()!;
  const textures: WebGLTexture[] = [];
  const depth = gl.createRenderbuffer()!;
  gl.bindFramebuffer(gl.FRAMEBUFFER, fbo);
  const attachments: number[] = [];
  for (let t = 0; t < count; t++) {
    const tex = gl.createTexture()!;
    textures.push(tex);
    gl.bindTexture(gl.TEXTURE_2D, tex);
    gl.texStorage2D(gl.TEXTURE_2D, 1, format, width, height);
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0 + t, gl.TEXTURE_2D, tex, 0);
    attachments.push(gl.COLOR_ATTACHMENT0 + t);
  }
  gl.bindRenderbuffer(gl.RENDERBUFFER, depth);
  gl.renderbufferStorage(gl.RENDERBUFFER, gl.DEPTH_COMPONENT24, width, height);
  gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, depth);
  gl.drawBuffers(attachments);
  const status = gl.checkFramebufferStatus(gl.FRAMEBUFFER);
  const dispose = () => {
    gl.deleteFramebuffer(fbo);
    for (const t of textures) gl.deleteTexture(t);
    gl.deleteRenderbuffer(depth);
  };
  if (status !== gl.FRAMEBUFFER_COMPLETE) {
    dispose();
    throw new Error(`the inspector's render targets are incomplete (status 0x${status.toString(16)})`);
  }
  return { fbo, dispose };
}
