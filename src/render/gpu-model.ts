// Uploads a CPU-side Asset (and its decoded images) to the GPU inside one resource scope,
// so replacing the model or losing the context frees everything in one call.

import type { Asset, MaterialDesc, PrimitiveDesc, TextureRef, UvTransform } from '../gltf/asset';
import { createGeometry, deleteGeometry, type AttributeData, type Geometry } from '../gl/geometry';
import { ResourceScope } from '../gl/scope';
import { createImageTexture } from '../gl/texture';
import { mat3 } from 'gl-matrix';
import type { MaskGeometry } from '../masks/mesh-analysis';
import { remapPrimitive, type MaskedArrays } from '../masks/remap';
import { positionBox, type Box } from '../gltf/position-box';
import type { LineSetDesc } from '../gltf/asset';
import type { GpuDeform } from './deform/deform-data';
import type { ModelMotion } from './deform/model-motion';
import type { DeformKit } from './deform/deform-kit';

/** Attribute locations of the placement-mask data (mesh.vert.glsl; 0–5 are the glTF attributes). */
export const MASK_ATTRIBUTES = { vertexMasks: 6, convexEdges: 7, concaveEdges: 8 } as const;

export interface GpuTexture {
  texture: WebGLTexture;
  texCoord: number;
  uvTransform: mat3;
}

export interface GpuMaterial {
  desc: MaterialDesc;
  baseColor: GpuTexture | null;
  metallicRoughness: GpuTexture | null;
  normal: GpuTexture | null;
  occlusion: GpuTexture | null;
  emissive: GpuTexture | null;
}

export interface GpuPrimitive {
  geometry: Geometry;
  material: GpuMaterial;
  hasUv0: boolean;
  hasUv1: boolean;
  hasTangents: boolean;
  hasColors: boolean;
  /** Carries the placement-mask attributes (after applyMasks): HAS_MESH_MASKS. */
  hasMeshMasks: boolean;
  mode: number; // gl.TRIANGLES, or gl.TRIANGLE_STRIP with primitive restart
  triangles: number;
  /** Centroid, for back-to-front sorting of blended primitives. */
  centroid: [number, number, number];
  /** The CPU-side primitive (positions, normals, indices): what the vertex AO draws from. */
  source: PrimitiveDesc;
  /** Vertex i of `source` is vertex fileVertex[i] of the asset's primitive (the mask geometry adds corners); null: the same numbering. */
  fileVertex: Uint32Array | null;
  /** Its animation data (skin, morph targets, node): null when it never moves. */
  deform: GpuDeform | null;
}

/** A point or line set: drawn unlit in its material's base colour (render/line-pass.ts). */
export interface GpuLineSet {
  geometry: Geometry;
  material: GpuMaterial;
  mode: number; // gl.POINTS or gl.LINES
  hasColors: boolean;
  hasUv0: boolean;
  source: LineSetDesc;
}

export const DEFAULT_MATERIAL: MaterialDesc = {
  name: 'default',
  baseColorFactor: [1, 1, 1, 1],
  baseColorTexture: null,
  metallicFactor: 1,
  roughnessFactor: 1,
  metallicRoughnessTexture: null,
  normalTexture: null,
  normalScale: 1,
  occlusionTexture: null,
  occlusionStrength: 1,
  emissiveFactor: [0, 0, 0],
  emissiveTexture: null,
  emissiveStrength: 1,
  alphaMode: 'OPAQUE',
  alphaCutoff: 0.5,
  doubleSided: false,
};

/** KHR_texture_transform as the matrix T · R · S the shader applies to (u, v, 1). */
export function uvTransformMatrix(t: UvTransform | null): mat3 {
  const m = mat3.create();
  if (!t) return m;
  const c = Math.cos(t.rotation);
  const s = Math.sin(t.rotation);
  // Column-major translation · rotation · scale, with the rotation matrix exactly as the
  // extension's GLSL: mat3(cos, sin, 0, -sin, cos, 0, 0, 0, 1).
  mat3.set(m, c * t.scale[0], s * t.scale[0], 0, -s * t.scale[1], c * t.scale[1], 0, t.offset[0], t.offset[1], 1);
  return m;
}

function centroid(p: PrimitiveDesc): [number, number, number] {
  const c: [number, number, number] = [0, 0, 0];
  const n = p.positions.length / 3;
  for (let i = 0; i < p.positions.length; i += 3) {
    c[0] += p.positions[i];
    c[1] += p.positions[i + 1];
    c[2] += p.positions[i + 2];
  }
  return n ? [c[0] / n, c[1] / n, c[2] / n] : c;
}

export class GpuModel {
  readonly primitives: GpuPrimitive[] = [];
  private scope = new ResourceScope();

  constructor(
    private gl: WebGL2RenderingContext,
    readonly asset: Asset,
    images: (ImageBitmap | null)[],
    /** The animation runtime (deform/deform-kit.ts, a lazy chunk): required when the asset has a rig. */
    private kit: DeformKit | null = null,
  ) {
    if (asset.rig && !kit) throw new Error('an animated model needs the deform kit (render/deform/deform-kit.ts)');
    const textureCache = new Map<string, WebGLTexture>();
    const texture = (ref: TextureRef | null, srgb: boolean): GpuTexture | null => {
      if (!ref) return null;
      const image = images[ref.image];
      if (!image) return null; // undecodable image: already reported as a warning
      const s = ref.sampler;
      const key = `${ref.image}|${srgb}|${s.magFilter}|${s.minFilter}|${s.wrapS}|${s.wrapT}`;
      let tex = textureCache.get(key);
      if (!tex) {
        tex = this.scope.own(createImageTexture(gl, image, s, srgb), (t) => gl.deleteTexture(t));
        textureCache.set(key, tex);
      }
      return { texture: tex, texCoord: ref.texCoord, uvTransform: uvTransformMatrix(ref.transform) };
    };
    const materials = asset.materials.map((desc) => this.material(desc, texture));
    const fallback = this.material(DEFAULT_MATERIAL, texture);

    for (const p of asset.primitives) {
      this.primitives.push({
        geometry: uploadArrays(gl, p, null, p.deform && kit ? kit.deformAttributes(p.deform) : []),
        material: materials[p.material] ?? fallback,
        hasUv0: !!p.uv0,
        hasUv1: !!p.uv1,
        hasTangents: !!p.tangents,
        hasColors: !!p.colors,
        hasMeshMasks: false,
        mode: p.strip ? gl.TRIANGLE_STRIP : gl.TRIANGLES,
        triangles: p.strip ? p.strip.triangles : p.indices.length / 3,
        centroid: centroid(p),
        source: p,
        fileVertex: null,
        deform: p.deform && kit ? kit.uploadDeform(gl, p.deform) : null,
      });
    }
    for (const l of asset.lines) {
      const attributes: AttributeData[] = [{ location: 0, size: 3, data: l.positions }];
      if (l.uv0) attributes.push({ location: 2, size: 2, data: l.uv0 });
      if (l.colors) attributes.push({ location: 5, size: 4, data: l.colors });
      this.lines.push({
        geometry: createGeometry(gl, attributes, l.indices),
        material: materials[l.material] ?? fallback,
        mode: l.topology === 'points' ? gl.POINTS : gl.LINES,
        hasColors: !!l.colors,
        hasUv0: !!l.uv0,
        source: l,
      });
    }
    this.motion = kit?.motion ?? null;
    for (const p of this.primitives) if (p.deform?.warning && !asset.warnings.includes(p.deform.warning)) asset.warnings.push(p.deform.warning);
    const box = positionBox([...asset.primitives, ...asset.lines].map((p) => p.positions));
    this.box = box;
    this.motionBox = asset.rig?.extent ? positionBox([...asset.primitives.map((p) => p.positions), asset.rig.extent]) : box;
    this.heightRange = box ? [box.min[1], box.max[1]] : [-1, 1];
  }

  /** Point and line sets, drawn after the triangles. */
  readonly lines: GpuLineSet[] = [];

  /** The pose of an animated or skinned model; null when nothing in it moves. */
  readonly motion: ModelMotion | null;

  /** The box of every position (normalised model space, rest pose); null without positions. */
  readonly box: Box | null;

  /** The box of the whole animation (rest pose and every clip's extent), or `box` for a still model: the floor's square. */
  readonly motionBox: Box | null;

  /** Lowest and highest y of the model (normalised model space): the height mask's ends. */
  readonly heightRange: [number, number];

  /**
   * Replaces each primitive's geometry by its mask geometry (null: leave that one alone): the
   * same triangles, with fresh corners where a triangle owns a feature edge, and the mask data
   * as attributes. Returns the CPU arrays now on the GPU, per primitive (the vertex AO reads them).
   */
  applyMasks(results: readonly (MaskGeometry | null)[]): (MaskedArrays | null)[] {
    return this.primitives.map((prim, i) => {
      const m = results[i];
      const desc = this.asset.primitives[i];
      if (!m || !desc || desc.strip) return null;
      const arrays = remapPrimitive(desc, m);
      deleteGeometry(this.gl, prim.geometry);
      const kit = this.kit;
      prim.geometry = uploadArrays(this.gl, arrays, arrays, arrays.deform && kit ? kit.deformAttributes(arrays.deform) : []);
      if (arrays.deform && kit) {
        // The morph texture is laid out by vertex number, which the mask geometry changed.
        kit.deleteDeform(this.gl, prim.deform);
        prim.deform = kit.uploadDeform(this.gl, arrays.deform);
      }
      prim.hasMeshMasks = true;
      prim.source = { ...desc, ...arrays }; // what the vertex AO reads: the vertices now on the GPU
      prim.fileVertex = m.source;
      return arrays;
    });
  }

  private material(desc: MaterialDesc, texture: (ref: TextureRef | null, srgb: boolean) => GpuTexture | null): GpuMaterial {
    return {
      desc,
      baseColor: texture(desc.baseColorTexture, true),
      metallicRoughness: texture(desc.metallicRoughnessTexture, false),
      normal: texture(desc.normalTexture, false),
      occlusion: texture(desc.occlusionTexture, false),
      emissive: texture(desc.emissiveTexture, true),
    };
  }

  dispose(): void {
    this.scope.dispose();
    for (const prim of this.primitives) {
      deleteGeometry(this.gl, prim.geometry);
      this.kit?.deleteDeform(this.gl, prim.deform);
    }
    for (const l of this.lines) deleteGeometry(this.gl, l.geometry);
    this.motion?.dispose();
    this.primitives.length = 0;
    this.lines.length = 0;
  }
}

/** The vertex arrays of a primitive (and its mask attributes, if any) in one vertex array object. */
function uploadArrays(
  gl: WebGL2RenderingContext,
  p: Pick<MaskedArrays, 'positions' | 'normals' | 'uv0' | 'uv1' | 'tangents' | 'colors' | 'indices'>,
  masks: Pick<MaskedArrays, 'vertexMasks' | 'convexEdges' | 'concaveEdges'> | null,
  deformAttributes: AttributeData[],
): Geometry {
  const attributes: AttributeData[] = [
    { location: 0, size: 3, data: p.positions },
    { location: 1, size: 3, data: p.normals },
  ];
  if (p.uv0) attributes.push({ location: 2, size: 2, data: p.uv0 });
  if (p.uv1) attributes.push({ location: 3, size: 2, data: p.uv1 });
  if (p.tangents) attributes.push({ location: 4, size: 4, data: p.tangents });
  if (p.colors) attributes.push({ location: 5, size: 4, data: p.colors });
  if (masks) for (const [name, location] of Object.entries(MASK_ATTRIBUTES)) attributes.push({ location, size: 3, data: masks[name as keyof typeof MASK_ATTRIBUTES] });
  attributes.push(...deformAttributes);
  return createGeometry(gl, attributes, p.indices);
}

/** Decodes the asset's encoded images; an undecodable one becomes null plus a warning. */
export async function decodeImages(asset: Asset): Promise<(ImageBitmap | null)[]> {
  return Promise.all(
    asset.images.map(async (img) => {
      try {
        const blob = new Blob([img.bytes as BlobPart], { type: img.mimeType || 'image/png' });
        return await createImageBitmap(blob, { premultiplyAlpha: 'none', colorSpaceConversion: 'none' });
      } catch {
        asset.warnings.push(`image "${img.name}" could not be decoded (${img.mimeType || 'unknown type'}); drawn without it`);
        return null;
      }
    }),
  );
}
