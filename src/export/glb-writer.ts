// The glTF-Transform side of the worn-GLB export: a primitive re-laid out for its baked UVs
// (every attribute and morph target gathered to the new vertices, MikkTSpace tangents, the bake
// UV set), and a material pointed at its baked textures with the factors the textures now carry.
// Everything else in the document is left as it was read.

import { Accessor, type Document, type Material, type Primitive, type Texture, type TextureInfo } from '@gltf-transform/core';
import { KHRMaterialsEmissiveStrength, type EmissiveStrength } from '@gltf-transform/extensions';
import type { OutputGeometry } from './output-geometry';

type TypedArray = NonNullable<ReturnType<Accessor['getArray']>>;

/** `accessor`'s elements gathered by `from` (element i of the result is element from[i]). */
export function gatherAccessor(doc: Document, accessor: Accessor, from: Uint32Array): Accessor {
  const array = accessor.getArray()!;
  const size = accessor.getElementSize();
  const Ctor = array.constructor as { new (n: number): TypedArray };
  const out = new Ctor(from.length * size);
  for (let i = 0; i < from.length; i++) for (let k = 0; k < size; k++) out[i * size + k] = array[from[i] * size + k];
  return doc
    .createAccessor(accessor.getName())
    .setType(accessor.getType())
    .setArray(out)
    .setNormalized(accessor.getNormalized())
    .setBuffer(accessor.getBuffer() ?? doc.getRoot().listBuffers()[0] ?? doc.createBuffer());
}

function floatAccessor(doc: Document, type: 'VEC2' | 'VEC3' | 'VEC4', data: Float32Array, like: Accessor | null): Accessor {
  return doc.createAccessor().setType(type).setArray(data).setBuffer(like?.getBuffer() ?? doc.getRoot().listBuffers()[0] ?? doc.createBuffer());
}

/** The first TEXCOORD_n the primitive does not have. */
export function freeTexCoord(prim: Primitive): number {
  let n = 0;
  while (prim.getAttribute(`TEXCOORD_${n}`)) n++;
  return n;
}

/**
 * Replaces the primitive's vertices by `geometry`'s: every attribute (and morph target) gathered
 * by fileVertex, TANGENT from MikkTSpace, NORMAL from `normals` where the file has none, the bake
 * UV as TEXCOORD_`texCoord` (0 when the file's own UVs were kept: the gathered copy is replaced
 * by the identical bake UV), and COLOR_0 removed, because the baked base colour already holds it.
 */
export function relayPrimitive(doc: Document, prim: Primitive, geometry: OutputGeometry, texCoord: number, normals: Float32Array | null): void {
  const position = prim.getAttribute('POSITION');
  const old = new Set<Accessor>();
  for (const semantic of prim.listSemantics()) {
    const a = prim.getAttribute(semantic)!;
    old.add(a);
    if (semantic === 'COLOR_0' || semantic === 'TANGENT') prim.setAttribute(semantic, null);
    else prim.setAttribute(semantic, gatherAccessor(doc, a, geometry.fileVertex));
  }
  for (const target of prim.listTargets()) {
    for (const semantic of target.listSemantics()) {
      const a = target.getAttribute(semantic)!;
      old.add(a);
      // The base tangents are new: a tangent delta for the old ones would be meaningless.
      target.setAttribute(semantic, semantic === 'TANGENT' ? null : gatherAccessor(doc, a, geometry.fileVertex));
    }
  }
  if (normals && !prim.getAttribute('NORMAL')) {
    const n = new Float32Array(geometry.fileVertex.length * 3);
    geometry.fileVertex.forEach((v, i) => n.set(normals.subarray(v * 3, v * 3 + 3), i * 3));
    prim.setAttribute('NORMAL', floatAccessor(doc, 'VEC3', n, position));
  }
  prim.setAttribute('TANGENT', floatAccessor(doc, 'VEC4', geometry.tangents, position));
  prim.setAttribute(`TEXCOORD_${texCoord}`, floatAccessor(doc, 'VEC2', geometry.uv, position));
  const indicesOld = prim.getIndices();
  if (indicesOld) old.add(indicesOld);
  const vertices = geometry.fileVertex.length;
  const indices = vertices <= 0xffff ? Uint16Array.from(geometry.indices) : geometry.indices;
  prim.setIndices(doc.createAccessor().setType('SCALAR').setArray(indices).setBuffer(position?.getBuffer() ?? null));
  prim.setMode(4); // TRIANGLES: strips and fans were unrolled
  for (const a of old) if (a.listParents().every((p) => p === doc.getRoot())) a.dispose();
}

export interface BakedTextures {
  baseColor: Texture;
  orm: Texture;
  normal: Texture;
  /** Null when nothing glows. */
  emissive: Texture | null;
  /** Largest emission component: the factor (≤ 1) or KHR_materials_emissive_strength (> 1). */
  emissiveScale: number;
}

function point(info: TextureInfo | null, texCoord: number): void {
  if (!info) return;
  info.setTexCoord(texCoord);
  // The baked texture is in the bake's UV layout: an old KHR_texture_transform would move it.
  info.setExtension('KHR_texture_transform', null);
}

/** Points the material at its baked textures; the factors become 1, since the textures carry them. */
export function useBakedTextures(doc: Document, material: Material, t: BakedTextures, texCoord: number): void {
  material.setBaseColorTexture(t.baseColor).setBaseColorFactor([1, 1, 1, 1]);
  material.setMetallicRoughnessTexture(t.orm).setMetallicFactor(1).setRoughnessFactor(1);
  material.setOcclusionTexture(t.orm).setOcclusionStrength(1);
  material.setNormalTexture(t.normal).setNormalScale(1);
  for (const info of [material.getBaseColorTextureInfo(), material.getMetallicRoughnessTextureInfo(), material.getOcclusionTextureInfo(), material.getNormalTextureInfo()]) point(info, texCoord);
  material.setExtension('KHR_materials_pbrSpecularGlossiness', null); // now baked as metal-roughness
  if (t.emissive) {
    material.setEmissiveTexture(t.emissive);
    point(material.getEmissiveTextureInfo(), texCoord);
    const s = t.emissiveScale;
    material.setEmissiveFactor(s > 1 ? [1, 1, 1] : [s, s, s]);
    if (s > 1) {
      const ext = doc.createExtension(KHRMaterialsEmissiveStrength);
      material.setExtension('KHR_materials_emissive_strength', ext.createEmissiveStrength().setEmissiveStrength(s));
    } else material.setExtension('KHR_materials_emissive_strength', null);
  } else {
    material.setEmissiveTexture(null).setEmissiveFactor([0, 0, 0]);
    material.setExtension<EmissiveStrength>('KHR_materials_emissive_strength', null);
  }
}

/** Textures (the materials' old maps) and accessors (the primitives' old attributes) nothing uses any more, removed. */
export function pruneUnused(doc: Document): void {
  const root = doc.getRoot();
  for (const t of root.listTextures()) if (t.listParents().every((p) => p === root)) t.dispose();
  for (const a of root.listAccessors()) if (a.listParents().every((p) => p === root)) a.dispose();
}
