// The first bake pass' geometry for one drawn primitive: its triangles unindexed, one vertex per
// corner carrying every attribute the live shader reads (mesh.vert.glsl's locations 0–8), the
// corner's bake UV (location 14) and the number of the vertex it came from (location 15: the
// vertex AO map is read by vertex number, which unindexing would lose).

import { createGeometry, type AttributeData, type Geometry } from '../../gl/geometry';
import { gather } from '../../masks/remap';
import { MASK_ATTRIBUTES, type GpuPrimitive } from '../../render/gpu-model';

type MaskArrays = { vertexMasks?: Float32Array; convexEdges?: Float32Array; concaveEdges?: Float32Array };

/**
 * `cornerUv`: 2 floats per corner of the asset primitive's triangle list. The drawn primitive's
 * triangles are the asset's in the same order (the mask geometry only renumbers corners); this
 * is checked, since the bake would otherwise put texels in the wrong places.
 */
export function cornerGeometry(gl: WebGL2RenderingContext, prim: GpuPrimitive, assetTriangles: Uint32Array, cornerUv: Float32Array): Geometry {
  const src = prim.source;
  const corners = src.indices;
  if (corners.length !== assetTriangles.length || cornerUv.length !== corners.length * 2) {
    throw new Error(`bake: primitive "${src.name}" has ${corners.length / 3} drawn triangles for ${assetTriangles.length / 3} in the file`);
  }
  const toFile = prim.fileVertex;
  for (let c = 0; c < corners.length; c++) {
    const v = toFile ? toFile[corners[c]] : corners[c];
    if (v !== assetTriangles[c]) throw new Error(`bake: primitive "${src.name}" corner ${c} is vertex ${v}, the file's is ${assetTriangles[c]}`);
  }
  const attributes: AttributeData[] = [
    { location: 0, size: 3, data: gather(src.positions, 3, corners) },
    { location: 1, size: 3, data: gather(src.normals, 3, corners) },
    { location: 14, size: 2, data: cornerUv },
    { location: 15, size: 1, data: Float32Array.from(corners) },
  ];
  if (src.uv0) attributes.push({ location: 2, size: 2, data: gather(src.uv0, 2, corners) });
  if (src.uv1) attributes.push({ location: 3, size: 2, data: gather(src.uv1, 2, corners) });
  if (src.tangents) attributes.push({ location: 4, size: 4, data: gather(src.tangents, 4, corners) });
  if (src.colors) attributes.push({ location: 5, size: 4, data: gather(src.colors, 4, corners) });
  if (prim.hasMeshMasks) {
    const masks = src as typeof src & MaskArrays;
    for (const [name, location] of Object.entries(MASK_ATTRIBUTES)) {
      const data = masks[name as keyof MaskArrays];
      if (data) attributes.push({ location, size: 3, data: gather(data, 3, corners) });
    }
  }
  const sequential = new Uint32Array(corners.length);
  for (let i = 0; i < sequential.length; i++) sequential[i] = i;
  return createGeometry(gl, attributes, sequential);
}
