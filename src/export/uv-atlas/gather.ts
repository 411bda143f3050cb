// Gathering vertex attributes to an atlas' new vertex order (issue 12). A generated atlas splits
// vertices along its chart seams, so every attribute of a primitive (and every morph target) must be
// re-read through `xref`, the original vertex of each new vertex.

/** Any typed array a glTF accessor can be read into. */
export type VertexArray =
  | Float32Array | Float64Array | Int8Array | Uint8Array | Uint8ClampedArray | Int16Array | Uint16Array | Int32Array | Uint32Array;

/**
 * The attribute `source` (itemSize components per vertex) re-ordered to the new vertices:
 * result vertex i is source vertex xref[i]. Same array type as `source` (normalised integers stay as they are).
 */
export function gatherAttribute<T extends VertexArray>(source: T, itemSize: number, xref: ArrayLike<number>): T {
  if (!Number.isInteger(itemSize) || itemSize < 1) throw new RangeError(`itemSize must be a positive integer, got ${itemSize}`);
  const vertexCount = source.length / itemSize;
  const Ctor = source.constructor as new (length: number) => T;
  const out = new Ctor(xref.length * itemSize);
  for (let i = 0; i < xref.length; i++) {
    const from = xref[i];
    if (!(from >= 0 && from < vertexCount)) throw new RangeError(`xref[${i}] = ${from} is not a vertex of a ${vertexCount}-vertex attribute`);
    for (let k = 0; k < itemSize; k++) out[i * itemSize + k] = source[from * itemSize + k];
  }
  return out;
}
