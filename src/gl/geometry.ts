// A vertex array object over float attribute buffers and a u32 index buffer.

export interface AttributeData {
  location: number;
  size: number; // components
  data: Float32Array;
}

export interface Geometry {
  vao: WebGLVertexArrayObject;
  count: number; // indices
  buffers: WebGLBuffer[];
}

export function createGeometry(gl: WebGL2RenderingContext, attributes: AttributeData[], indices: Uint32Array): Geometry {
  const vao = gl.createVertexArray();
  if (!vao) throw new Error('could not create a vertex array (is the WebGL context lost?)');
  gl.bindVertexArray(vao);
  const buffers: WebGLBuffer[] = [];
  for (const a of attributes) {
    const buf = gl.createBuffer()!;
    buffers.push(buf);
    gl.bindBuffer(gl.ARRAY_BUFFER, buf);
    gl.bufferData(gl.ARRAY_BUFFER, a.data, gl.STATIC_DRAW);
    gl.enableVertexAttribArray(a.location);
    gl.vertexAttribPointer(a.location, a.size, gl.FLOAT, false, 0, 0);
  }
  const ibo = gl.createBuffer()!;
  buffers.push(ibo);
  gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, ibo);
  gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, indices, gl.STATIC_DRAW);
  gl.bindVertexArray(null);
  return { vao, count: indices.length, buffers };
}

export function deleteGeometry(gl: WebGL2RenderingContext, g: Geometry): void {
  gl.deleteVertexArray(g.vao);
  for (const b of g.buffers) gl.deleteBuffer(b);
}
