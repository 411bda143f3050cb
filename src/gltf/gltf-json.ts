// The subset of raw glTF JSON that the pre-read checks look at. Everything is optional
// because the point of those checks is to survive files that break the schema.

export interface GltfJson {
  asset?: { version?: unknown; minVersion?: unknown; generator?: unknown };
  extensionsUsed?: unknown;
  extensionsRequired?: unknown;
  buffers?: BufferJson[];
  bufferViews?: BufferViewJson[];
  accessors?: AccessorJson[];
  images?: ImageJson[];
  textures?: TextureJson[];
  samplers?: unknown[];
  materials?: MaterialJson[];
  meshes?: MeshJson[];
  nodes?: NodeJson[];
  scenes?: SceneJson[];
  scene?: unknown;
  skins?: SkinJson[];
  animations?: AnimationJson[];
  cameras?: unknown[];
  [key: string]: unknown;
}

export type Extensions = Record<string, unknown> | undefined;

export interface BufferJson {
  uri?: unknown;
  byteLength?: unknown;
  name?: unknown;
  extensions?: Extensions;
}

export interface BufferViewJson {
  buffer?: unknown;
  byteOffset?: unknown;
  byteLength?: unknown;
  byteStride?: unknown;
  extensions?: Extensions;
}

export interface AccessorJson {
  bufferView?: unknown;
  byteOffset?: unknown;
  componentType?: unknown;
  normalized?: unknown;
  count?: unknown;
  type?: unknown;
  name?: unknown;
  sparse?: {
    count?: unknown;
    indices?: { bufferView?: unknown; byteOffset?: unknown; componentType?: unknown };
    values?: { bufferView?: unknown; byteOffset?: unknown };
  };
}

export interface ImageJson {
  uri?: unknown;
  bufferView?: unknown;
  mimeType?: unknown;
  name?: unknown;
}

export interface TextureJson {
  source?: unknown;
  sampler?: unknown;
  extensions?: Extensions;
}

export interface TextureInfoJson {
  index?: unknown;
  texCoord?: unknown;
}

export interface MaterialJson {
  name?: unknown;
  pbrMetallicRoughness?: {
    baseColorTexture?: TextureInfoJson;
    metallicRoughnessTexture?: TextureInfoJson;
  };
  normalTexture?: TextureInfoJson;
  occlusionTexture?: TextureInfoJson;
  emissiveTexture?: TextureInfoJson;
  extensions?: Extensions;
}

export interface PrimitiveJson {
  attributes?: Record<string, unknown>;
  indices?: unknown;
  material?: unknown;
  mode?: unknown;
  targets?: Record<string, unknown>[];
  extensions?: Extensions;
}

export interface MeshJson {
  name?: unknown;
  primitives?: PrimitiveJson[];
}

export interface NodeJson {
  name?: unknown;
  mesh?: unknown;
  children?: unknown;
  skin?: unknown;
  camera?: unknown;
  matrix?: unknown;
  translation?: unknown;
  rotation?: unknown;
  scale?: unknown;
}

export interface SceneJson {
  nodes?: unknown;
}

export interface SkinJson {
  joints?: unknown;
  inverseBindMatrices?: unknown;
  skeleton?: unknown;
}

export interface AnimationJson {
  samplers?: { input?: unknown; output?: unknown }[];
  channels?: { sampler?: unknown; target?: { node?: unknown; path?: unknown } }[];
}

export const COMPONENT_SIZE: Record<number, number> = {
  5120: 1, // BYTE
  5121: 1, // UNSIGNED_BYTE
  5122: 2, // SHORT
  5123: 2, // UNSIGNED_SHORT
  5125: 4, // UNSIGNED_INT
  5126: 4, // FLOAT
};

export const TYPE_SIZE: Record<string, number> = {
  SCALAR: 1,
  VEC2: 2,
  VEC3: 3,
  VEC4: 4,
  MAT2: 4,
  MAT3: 9,
  MAT4: 16,
};
