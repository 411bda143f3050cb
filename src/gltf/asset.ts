// The CPU-side model: what the loader produces and the renderer uploads.
// It never touches GL, so it can be built and tested in Node and re-uploaded
// after a WebGL context loss.

import type { ChannelData } from '../anim/sampler';

export type Vec2 = [number, number];
export type Vec3 = [number, number, number];
export type Vec4 = [number, number, number, number];

/** glTF sampler values (GL enums as numbers, glTF defaults filled in). */
export interface SamplerDesc {
  magFilter: number; // 9728 NEAREST | 9729 LINEAR
  minFilter: number; // 9728..9987
  wrapS: number; // 33071 CLAMP | 33648 MIRRORED | 10497 REPEAT
  wrapT: number;
}

/** KHR_texture_transform, already resolved to the values the shader needs. */
export interface UvTransform {
  offset: Vec2;
  rotation: number; // radians
  scale: Vec2;
}

export interface TextureRef {
  image: number; // index into Asset.images
  texCoord: number; // 0 or 1
  sampler: SamplerDesc;
  transform: UvTransform | null;
}

export type AlphaMode = 'OPAQUE' | 'MASK' | 'BLEND';

export interface MaterialDesc {
  name: string;
  baseColorFactor: Vec4; // linear
  baseColorTexture: TextureRef | null; // sRGB
  metallicFactor: number;
  roughnessFactor: number;
  metallicRoughnessTexture: TextureRef | null; // linear, G = roughness, B = metallic
  normalTexture: TextureRef | null;
  normalScale: number;
  occlusionTexture: TextureRef | null; // R channel
  occlusionStrength: number;
  emissiveFactor: Vec3; // linear
  emissiveTexture: TextureRef | null; // sRGB
  emissiveStrength: number; // KHR_materials_emissive_strength, 1 if absent
  alphaMode: AlphaMode;
  alphaCutoff: number;
  doubleSided: boolean;
}

/** An encoded image (PNG/JPEG/WebP bytes); the renderer decodes it. */
export interface ImageDesc {
  name: string; // uri or "image N", for error messages
  mimeType: string;
  bytes: Uint8Array;
}

/**
 * One drawable triangle list. Positions are in the *normalised model space*:
 * every node transform applied, then recentred on the bounding-box centre and
 * divided by the bounding-sphere radius, so the whole model fits a unit sphere.
 * Procedural noise lives in this space (same look on any model, any units).
 */
export interface PrimitiveDesc {
  name: string;
  positions: Float32Array; // xyz
  normals: Float32Array; // xyz, unit; computed when the file has none
  tangents: Float32Array | null; // xyzw (w = handedness), only from the file
  uv0: Float32Array | null; // xy
  uv1: Float32Array | null;
  colors: Float32Array | null; // rgba, linear (COLOR_0, vec3 padded with a = 1)
  indices: Uint32Array; // triangle list (strips and fans are unrolled) unless `strip` is set
  /**
   * Only for meshes Patina builds itself (the water grid): `indices` is one triangle strip per
   * row, rows separated by 0xFFFFFFFF (WebGL2's fixed primitive-restart index). A strip shades
   * each vertex about twice instead of up to six times on a small vertex cache.
   */
  strip?: { triangles: number };
  material: number; // index into Asset.materials, -1 for the glTF default material
  /** How the file's animations and skins move it; absent: it never moves (rest pose only). */
  deform?: DeformDesc;
  /** Where in the file it comes from (the export writes its results back there); absent for Patina's own meshes. */
  origin?: PrimitiveOrigin;
}

/**
 * A triangle primitive's place in its file: vertex i of the PrimitiveDesc is vertex i of the
 * file's primitive, and its triangles are the file's, in order (unrolled from strips and fans).
 */
export interface PrimitiveOrigin {
  /** Index in the document's node list of the node that places it; -1 for a mesh shown without a node. */
  node: number;
  mesh: number;
  primitive: number;
  /** GPU instances merged into it (EXT_mesh_gpu_instancing); 1 otherwise. */
  instances: number;
  /** Its node mirrors, so each triangle's second and third corners are swapped relative to the file. */
  flipped: boolean;
  /** Skinned: placed by its joints, not by its node. */
  skinned: boolean;
}

/**
 * A primitive the file's animations or skin can move. The PrimitiveDesc's own arrays hold the
 * rest pose (normalised model space), where the noise is evaluated; these arrays are what the
 * vertex stage deforms each frame. Skinned: world = Σ wᵢ · jointWorldᵢ · inverseBindᵢ · local
 * (the mesh node's own transform is ignored, glTF 2.0 §3.7.3); otherwise world = node · local.
 */
export interface DeformDesc {
  /** The node that places the mesh, index into RigDesc.nodes. */
  node: number;
  /** Mesh-local base positions, normals and tangents, before morphing (vertex order as the PrimitiveDesc). */
  positions: Float32Array;
  normals: Float32Array;
  tangents: Float32Array | null;
  /** Morph targets: mesh-local deltas (null where a target leaves that attribute alone). */
  targets: MorphTargetDesc[];
  /** The node's default morph weights (else the mesh's): the rest pose's. */
  weights: number[];
  /** The skin, index into RigDesc.skins, or null. */
  skin: number | null;
  /** Four joints (indices into the skin's joint list) and weights per vertex: the four largest of every JOINTS_n/WEIGHTS_n set, renormalised. */
  joints: Uint16Array | null;
  jointWeights: Float32Array | null;
}

export interface MorphTargetDesc {
  positions: Float32Array | null;
  normals: Float32Array | null;
  tangents: Float32Array | null;
}

/** A node of the scene graph with its default (unanimated) local transform (gltf-transform keeps
 *  every node as TRS: a `matrix` is decomposed on read, so it animates like any other node). */
export interface RigNode {
  name: string;
  parent: number; // -1 for a root
  translation: Vec3;
  rotation: Vec4; // xyzw
  scale: Vec3;
}

export interface SkinDesc {
  name: string;
  /** Node indices of the joints. */
  joints: number[];
  /** One column-major 4×4 per joint (identity when the file gives none). */
  inverseBind: Float32Array;
}

export interface AnimationClip {
  name: string;
  /** Seconds: the last key time over its channels. */
  duration: number;
  channels: ChannelData[];
}

/** What moves: the scene graph, its skins and its animations, and how world space maps to the normalised model space. */
export interface RigDesc {
  nodes: RigNode[];
  skins: SkinDesc[];
  clips: AnimationClip[];
  /** normalised = (world − center) · scale (gltf/normalise.ts). */
  normalisation: { center: Vec3; scale: number };
  /**
   * The rest pose, where the noise is evaluated: the default node transforms (null), or, when
   * they collapse a moving mesh (a scale of 0 an animation grows from), the first key time of
   * clip 0 at which none does.
   */
  rest: { clip: number; time: number } | null;
  /** Points extreme along 13 directions over every clip (normalised model space; anim/extent.ts), or null. */
  extent?: Float32Array | null;
}

/** A point or line primitive: drawn in its material's base colour, never with procedural layers. */
export interface LineSetDesc {
  name: string;
  topology: 'points' | 'lines';
  positions: Float32Array; // normalised model space, like PrimitiveDesc
  colors: Float32Array | null; // rgba, linear
  uv0: Float32Array | null;
  /** Point list, or line list (strips and loops unrolled into segment pairs). */
  indices: Uint32Array;
  material: number;
  /** The node that places it when an animation moves that node (rigid motion only). */
  node?: number;
}

export interface Asset {
  name: string; // file name or URL tail
  primitives: PrimitiveDesc[];
  /** Point and line primitives (drawn without procedural layers). */
  lines: LineSetDesc[];
  /** Animations, skins and the scene graph they move; null when nothing in the file moves. */
  rig: RigDesc | null;
  materials: MaterialDesc[];
  images: ImageDesc[];
  /** Original bounding sphere, before normalisation (model units). */
  bounds: { center: Vec3; radius: number };
  triangles: number;
  vertices: number;
  /** Non-fatal problems, shown in the page (e.g. "2 line primitives skipped"). */
  warnings: string[];
}

/** Error with the file it concerns, shown in the page as "file: message". */
export class ModelError extends Error {
  constructor(
    readonly file: string,
    message: string,
    readonly code: ModelErrorCode,
  ) {
    super(`${file}: ${message}`);
    this.name = 'ModelError';
  }
}

export type ModelErrorCode =
  | 'NOT_GLTF' // neither GLB magic nor JSON
  | 'BAD_GLB' // wrong magic / version / chunk structure / truncated
  | 'BAD_JSON'
  | 'MISSING_RESOURCE' // a referenced .bin or image is not supplied / 404
  | 'OUT_OF_BOUNDS' // accessor or bufferView beyond its buffer
  | 'UNSUPPORTED_EXTENSION' // extensionsRequired we cannot handle
  | 'NO_TRIANGLES'
  | 'TOO_LARGE' // over the stated size limits
  | 'INVALID' // any other structural problem (message says which)
  | 'FETCH'; // network / HTTP error for ?model= URLs

/** Limits stated in the README and in the error message when exceeded. */
export const LIMITS = {
  maxFileBytes: 512 * 1024 * 1024,
  maxTriangles: 10_000_000,
  maxVertices: 10_000_000,
  /** Morph targets per primitive the vertex stage reads (u_morphWeights is a uniform array; WebGL2 guarantees 256 vertex uniform vectors). */
  maxMorphTargets: 128,
} as const;
