// A primitive's vertex arrays re-laid out for its mask geometry: output vertex i copies input
// vertex source[i] (the first N are the input in order; the fresh corners of triangles that own
// a feature edge follow), so every attribute the file had travels with the mask data.

import type { DeformDesc, PrimitiveDesc } from '../gltf/asset';
import type { MaskGeometry } from './mesh-analysis';

export interface MaskedArrays {
  positions: Float32Array;
  normals: Float32Array;
  uv0: Float32Array | null;
  uv1: Float32Array | null;
  tangents: Float32Array | null;
  colors: Float32Array | null;
  indices: Uint32Array;
  vertexMasks: Float32Array;
  convexEdges: Float32Array;
  concaveEdges: Float32Array;
  /** The deformation data in the same vertex order (absent: the primitive never moves). */
  deform?: DeformDesc;
}

/** `data` (`size` floats per vertex) gathered by `source`. */
export function gather(data: Float32Array, size: number, source: Uint32Array): Float32Array {
  const out = new Float32Array(source.length * size);
  for (let i = 0; i < source.length; i++) {
    const from = source[i] * size;
    for (let k = 0; k < size; k++) out[i * size + k] = data[from + k];
  }
  return out;
}

export function remapPrimitive(p: PrimitiveDesc, m: MaskGeometry): MaskedArrays {
  const s = m.source;
  const opt = (data: Float32Array | null, size: number): Float32Array | null => (data ? gather(data, size, s) : null);
  return {
    positions: gather(p.positions, 3, s),
    normals: gather(p.normals, 3, s),
    uv0: opt(p.uv0, 2),
    uv1: opt(p.uv1, 2),
    tangents: opt(p.tangents, 4),
    colors: opt(p.colors, 4),
    indices: m.indices,
    vertexMasks: m.vertexMasks,
    convexEdges: m.convexEdges,
    concaveEdges: m.concaveEdges,
    ...(p.deform ? { deform: remapDeform(p.deform, s) } : {}),
  };
}

/** A primitive's deformation data gathered by `source` like its other attributes. */
export function remapDeform(d: DeformDesc, source: Uint32Array): DeformDesc {
  const opt = (data: Float32Array | null, size: number): Float32Array | null => (data ? gather(data, size, source) : null);
  let joints: Uint16Array | null = null;
  if (d.joints) {
    joints = new Uint16Array(source.length * 4);
    for (let i = 0; i < source.length; i++) joints.set(d.joints.subarray(source[i] * 4, source[i] * 4 + 4), i * 4);
  }
  return {
    ...d,
    positions: gather(d.positions, 3, source),
    normals: gather(d.normals, 3, source),
    tangents: opt(d.tangents, 4),
    targets: d.targets.map((t) => ({ positions: opt(t.positions, 3), normals: opt(t.normals, 3), tangents: opt(t.tangents, 3) })),
    joints,
    jointWeights: opt(d.jointWeights, 4),
  };
}
