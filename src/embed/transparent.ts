// bg=transparent: the canvas has an alpha channel (App option `alpha`) and every clear of the
// default framebuffer or of a screenshot leaves alpha 0, so the host page shows through around
// the model. The renderer clears with the background colour at alpha 1; rather than teach it a
// new option, the context's clearColor is wrapped here to clear to transparent black (the only
// valid premultiplied "nothing"). The page's own background is made transparent too.

export function makeTransparent(gl: WebGL2RenderingContext): void {
  const clearColor = gl.clearColor.bind(gl);
  gl.clearColor = () => clearColor(0, 0, 0, 0);
  document.documentElement.classList.add('transparent');
}
