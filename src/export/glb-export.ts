// Export worn GLB (a lazy chunk): the loaded file read again with glTF-Transform, each material's
// look — the file's own textures and factors combined with every enabled layer and mask, exactly
// as the live shader does — baked on the GPU into textures in the model's UV space, and the file
// written back as one GLB with its node, mesh and material names, animations, cameras and the
// extensions glTF-Transform knows passed through.
//
// Per material: its primitives keep their TEXCOORD_0 when they can hold one texture set (they
// all have it, inside [0, 1], no two triangles share texels, and no mesh is placed twice);
// otherwise — or with no UVs at all — they get a generated atlas (xatlas, in a worker) as a new
// UV set. A file with no layer on keeps overlapping UVs, since every copy looks the same.

import { WebIO, type Document, type Material, type Mesh, type Node, type Primitive } from '@gltf-transform/core';
import { ALL_EXTENSIONS } from '@gltf-transform/extensions';
import { mat3 } from 'gl-matrix';
import type { Asset, PrimitiveDesc } from '../gltf/asset';
import type { ModelFiles } from '../gltf/load';
import { readDocument } from '../gltf/read';
import { computeNormals, flipWinding } from '../gltf/geometry'; // flipWinding swaps corners 1 and 2: its own inverse
import { accessorFloats } from '../gltf/accessor-floats';
import { DRACO, MESHOPT } from '../gltf/extensions';
import { LAYER_PARAMS, type Params } from '../params/schema';
import type { GpuModel, GpuPrimitive } from '../render/gpu-model';
import type { Renderer } from '../render/renderer';
import type { ModelVertexAo } from '../render/masks/model-ao';
import type { NoiseVolume } from '../render/noise-volume/noise-volume';
import { deleteGeometry, type Geometry } from '../gl/geometry';
import { TextureBaker, type BakedChannels, type FrameGeometry } from './bake/texture-bake';
import { cornerGeometry } from './bake/corner-geometry';
import { outputGeometry, type OutputGeometry } from './output-geometry';
import { freeTexCoord, pruneUnused, relayPrimitive, useBakedTextures } from './glb-writer';
import { loadMikkTSpace, type GenerateTangents } from './mikktspace';
import { dropAlpha, encodePng } from './png';
import { uvLayoutProblem } from './uv-layout';

export const EXPORT_SIZES = [512, 1024, 2048, 4096] as const;

export interface ExportOptions {
  /** Texture size in px (512–4096). */
  size?: number;
  signal?: AbortSignal;
  onProgress?: (fraction: number, label: string) => void;
}

/** What the app hands the exporter: its GL state and the loaded model. */
export interface ExportContext {
  gl: WebGL2RenderingContext;
  renderer: Renderer;
  model: GpuModel;
  asset: Asset;
  files: ModelFiles;
  params: Readonly<Params>;
  time: number;
  vertexAo: ModelVertexAo | null;
  noiseVolume: NoiseVolume | null;
  /** The live height function's source (the bump bakes it), or null for the built-in height. */
  userHeight: string | null;
}

export interface ExportedMaterial {
  name: string;
  primitives: number;
  /** 'kept': baked into the file's TEXCOORD_0; 'atlas': into a generated atlas, TEXCOORD_<texCoord>. */
  uv: 'kept' | 'atlas';
  texCoord: number;
  /** Why the atlas was made (null when the UVs were kept). */
  reason: string | null;
  coveredTexels: number;
}

export interface ExportResult {
  blob: Blob;
  size: number;
  materials: ExportedMaterial[];
  warnings: string[];
  ms: number;
}

const abortError = () => new DOMException('The export was cancelled', 'AbortError');

/** Lets the page draw and handle input between heavy steps. */
const breathe = () => new Promise<void>((resolve) => setTimeout(resolve, 0));

/** Whether the layers make the surface differ from place to place (so overlapping UVs would show one part's look on the other). */
export function layersVary(p: Readonly<Params>): boolean {
  return p.study !== 'none' || LAYER_PARAMS.some((id) => p[id] === true);
}

interface Member {
  index: number;
  desc: PrimitiveDesc;
  gpu: GpuPrimitive;
  docPrim: Primitive;
  node: Node | null;
}

export async function exportGlb(ctx: ExportContext, options: ExportOptions = {}): Promise<ExportResult> {
  const t0 = performance.now();
  const size = options.size ?? 2048;
  if (!EXPORT_SIZES.includes(size as (typeof EXPORT_SIZES)[number])) throw new Error(`the texture size must be one of ${EXPORT_SIZES.join(', ')} px (got ${size})`);
  if (ctx.params.study === 'water') throw new Error('the water study is a generated sheet, not the loaded file: nothing to export');
  const progress = options.onProgress ?? (() => undefined);
  const check = () => {
    if (options.signal?.aborted) throw abortError();
  };
  const warnings: string[] = [];
  const { asset } = ctx;
  for (const p of asset.primitives) {
    if (!p.origin) throw new Error('this model was not read from a file, so it cannot be exported');
    if (p.origin.instances > 1) throw new Error(`mesh ${p.origin.mesh} is GPU-instanced (EXT_mesh_gpu_instancing); instanced meshes cannot be baked yet, since every instance would need its own textures`);
  }
  progress(0.02, 'Reading the file again');
  const [doc, generateTangents] = await Promise.all([readDocument({ ...ctx.files, warnings: [] }, () => undefined, [], ALL_EXTENSIONS), loadMikkTSpace()]);
  check();
  dropCompression(doc, warnings);
  const root = doc.getRoot();
  const nodes = root.listNodes();
  const meshes = root.listMeshes();
  const docMaterials = root.listMaterials();

  // Members of each material, with the document primitive each writes to (a mesh placed by
  // several nodes gets a copy per extra node: each placement has its own noise, so its own texels).
  const placedMesh = new Set<number>();
  const groups = new Map<number, Member[]>();
  asset.primitives.forEach((desc, index) => {
    const o = desc.origin!;
    const node = o.node >= 0 ? nodes[o.node] : null;
    let mesh = meshes[o.mesh];
    const key = o.mesh * 1e6 + o.primitive;
    if (placedMesh.has(key) && node) {
      // A second placement of this mesh: it gets its own copy (made once per node).
      if (node.getMesh() === meshes[o.mesh]) node.setMesh(cloneMesh(meshes[o.mesh]));
      mesh = node.getMesh()!;
    }
    placedMesh.add(key);
    const member: Member = { index, desc, gpu: ctx.model.primitives[index], docPrim: mesh.listPrimitives()[o.primitive], node };
    const list = groups.get(desc.material) ?? [];
    list.push(member);
    groups.set(desc.material, list);
  });

  const baker = new TextureBaker(ctx.gl, ctx.renderer.programs, size);
  const exported: ExportedMaterial[] = [];
  try {
    let done = 0;
    for (const [materialIndex, members] of groups) {
      check();
      const at = (f: number) => 0.05 + 0.9 * ((done + f) / groups.size);
      const material = materialFor(doc, materialIndex >= 0 ? docMaterials[materialIndex] : null, members);
      const name = material.getName() || `material ${materialIndex}`;
      progress(at(0), `${name}: laying out the UVs`);
      const problem = layersVary(ctx.params) || members.some((m) => !m.desc.uv0) ? uvLayoutProblem(members.map((m) => ({ uv: m.desc.uv0, indices: m.desc.indices, shared: isShared(m, members) }))) : null;
      const cornerUvs = problem ? await atlasUvs(members, size, options.signal, (f, label) => progress(at(0.3 * f), `${name}: ${label}`)) : members.map((m) => keptUvs(m.desc));
      check();
      const texCoord = problem ? Math.max(...members.map((m) => freeTexCoord(m.docPrim))) : 0;
      // The exported layout of each member, and its frame for the normal map.
      const outputs = members.map((m, i) => layout(m, cornerUvs[i], generateTangents));
      progress(at(0.35), `${name}: baking ${size}×${size}`);
      await breathe();
      const channels = await bake(ctx, baker, members, cornerUvs, outputs, options.signal, (f) => progress(at(0.35 + 0.3 * f), `${name}: baking ${size}×${size}`));
      check();
      progress(at(0.7), `${name}: encoding the textures`);
      await breathe();
      const textures = await encodeTextures(doc, name, channels, material.getAlphaMode() !== 'OPAQUE');
      check();
      members.forEach((m, i) => {
        relayPrimitive(doc, m.docPrim, outputs[i].geometry, texCoord, outputs[i].computedNormals);
        m.docPrim.setMaterial(material);
      });
      useBakedTextures(doc, material, textures, texCoord);
      exported.push({ name, primitives: members.length, uv: problem ? 'atlas' : 'kept', texCoord, reason: problem, coveredTexels: channels.coveredTexels });
      done++;
    }
  } finally {
    baker.dispose();
  }
  pruneUnused(doc);
  progress(0.96, 'Writing the GLB');
  await breathe();
  check();
  const bytes = await new WebIO().registerExtensions(ALL_EXTENSIONS).writeBinary(doc);
  progress(1, 'Done');
  return { blob: new Blob([bytes as BlobPart], { type: 'model/gltf-binary' }), size, materials: exported, warnings, ms: performance.now() - t0 };
}

/** A copy of the mesh with copies of its primitives (Mesh.clone alone shares them), in order. */
function cloneMesh(mesh: Mesh): Mesh {
  const copy = mesh.clone();
  for (const p of copy.listPrimitives()) copy.removePrimitive(p);
  for (const p of mesh.listPrimitives()) copy.addPrimitive(p.clone());
  return copy;
}

/** Draco and meshopt data were decoded on reading; the export writes plain buffers (no encoder is loaded). */
function dropCompression(doc: Document, warnings: string[]): void {
  for (const ext of doc.getRoot().listExtensionsUsed()) {
    if (ext.extensionName === DRACO || ext.extensionName === MESHOPT) {
      ext.dispose();
      warnings.push(`${ext.extensionName} is not written: the exported meshes are uncompressed`);
    }
  }
}

/** The material the group's baked textures go on: the file's (a copy when something outside the group uses it too), or a new one for the glTF default material. */
function materialFor(doc: Document, material: Material | null, members: Member[]): Material {
  if (!material) return doc.createMaterial('Patina (default material)');
  const ours = new Set(members.map((m) => m.docPrim));
  const others = material.listParents().some((p) => p !== doc.getRoot() && !ours.has(p as Primitive));
  return others ? material.clone() : material;
}

/** Whether this member's mesh is placed more than once in the group (then it cannot keep shared UVs). */
function isShared(m: Member, members: Member[]): boolean {
  return members.some((o) => o !== m && o.desc.origin!.mesh === m.desc.origin!.mesh && o.desc.origin!.primitive === m.desc.origin!.primitive);
}

/** The file's TEXCOORD_0 at each corner of the asset's triangle list. */
function keptUvs(desc: PrimitiveDesc): Float32Array {
  const uv = desc.uv0!;
  const out = new Float32Array(desc.indices.length * 2);
  for (let c = 0; c < desc.indices.length; c++) {
    out[c * 2] = uv[desc.indices[c] * 2];
    out[c * 2 + 1] = uv[desc.indices[c] * 2 + 1];
  }
  return out;
}

/** One atlas for the whole group (xatlas in a worker), as UVs per corner of each member. */
async function atlasUvs(members: Member[], size: number, signal: AbortSignal | undefined, progress: (f: number, label: string) => void): Promise<Float32Array[]> {
  const { generateAtlas } = await import('./uv-atlas');
  const atlas = await generateAtlas(
    members.map((m) => ({ positions: m.desc.positions, normals: m.desc.normals, indices: m.desc.indices })),
    { resolution: size, padding: Math.max(2, Math.round(size / 1024)), signal, onProgress: progress },
  );
  return atlas.meshes.map((mesh) => {
    const out = new Float32Array(mesh.indices.length * 2);
    for (let c = 0; c < mesh.indices.length; c++) {
      out[c * 2] = mesh.uvs[mesh.indices[c] * 2];
      out[c * 2 + 1] = mesh.uvs[mesh.indices[c] * 2 + 1];
    }
    return out;
  });
}

interface Layout {
  geometry: OutputGeometry;
  frame: FrameGeometry;
  /** Normals the export adds (the file has none), per file vertex, mesh-local. */
  computedNormals: Float32Array | null;
}

function layout(m: Member, cornerUv: Float32Array, generateTangents: GenerateTangents): Layout {
  const position = m.docPrim.getAttribute('POSITION')!;
  const positions = accessorFloats(position);
  const normalAccessor = m.docPrim.getAttribute('NORMAL');
  const fileTriangles = m.desc.origin!.flipped ? flipWinding(m.desc.indices) : m.desc.indices;
  const computedNormals = normalAccessor ? null : computeNormals(positions, fileTriangles);
  const normals = normalAccessor ? accessorFloats(normalAccessor) : computedNormals!;
  const geometry = outputGeometry({ triangles: m.desc.indices, flipped: m.desc.origin!.flipped, positions, normals, cornerUv }, generateTangents);
  // Directions go from mesh-local to the model's space as a viewer takes them: through the node's world matrix.
  // A skinned mesh is placed by its joints; its frame is taken as bind space (exact at a rigid bind).
  const world = m.node && !m.desc.origin!.skinned ? m.node.getWorldMatrix() : null;
  const upper = mat3.create();
  if (world) mat3.fromMat4(upper, world as unknown as Float32Array);
  const normalMatrix = world ? (mat3.normalFromMat4(mat3.create(), world as unknown as Float32Array) ?? upper) : mat3.create();
  const gathered = new Float32Array(geometry.fileVertex.length * 3);
  geometry.fileVertex.forEach((v, i) => gathered.set(normals.subarray(v * 3, v * 3 + 3), i * 3));
  const frame: FrameGeometry = { normals: gathered, tangents: geometry.tangents, bakeUv: geometry.uv, indices: geometry.indices, normalMatrix: normalMatrix as Float32Array, tangentMatrix: upper as Float32Array };
  return { geometry, frame, computedNormals };
}

async function bake(ctx: ExportContext, baker: TextureBaker, members: Member[], cornerUvs: Float32Array[], outputs: Layout[], signal: AbortSignal | undefined, onProgress: (fraction: number) => void): Promise<BakedChannels> {
  const geometries: Geometry[] = [];
  try {
    const items = members.map((m, i) => {
      const geometry = cornerGeometry(ctx.gl, m.gpu, m.desc.indices, cornerUvs[i]);
      geometries.push(geometry);
      return { prim: m.gpu, geometry };
    });
    const frame = { model: ctx.model, params: ctx.params, time: ctx.time, vertexAo: ctx.vertexAo, noiseVolume: ctx.noiseVolume, userHeight: ctx.userHeight };
    const error = await baker.drawSurface(() => ctx.renderer.bake(items, frame), { signal, onBand: (done, of) => onProgress(done / of) });
    if (error) throw error;
    return baker.finish(outputs.map((o) => o.frame), Math.max(4, Math.round(baker.size / 128)));
  } finally {
    for (const g of geometries) deleteGeometry(ctx.gl, g);
  }
}

/** sRGB encoding of linear emission (the emissive texture is sRGB, like the base colour). */
function srgbByte(linear: number): number {
  const c = linear <= 0.0031308 ? 12.92 * linear : 1.055 * Math.pow(linear, 1 / 2.4) - 0.055;
  return Math.round(Math.min(1, Math.max(0, c)) * 255);
}

async function encodeTextures(doc: Document, name: string, c: BakedChannels, alpha: boolean): Promise<import('./glb-writer').BakedTextures> {
  const { size } = c;
  const texture = async (suffix: string, pixels: Uint8Array, channels: 3 | 4) =>
    doc.createTexture(`${name} ${suffix}`).setURI(`${name}-${suffix}.png`.replace(/[^\w.-]+/g, '_')).setMimeType('image/png').setImage(await encodePng(pixels, size, size, channels));
  const baseColor = await texture('baseColor', alpha ? c.baseColor : dropAlpha(c.baseColor), alpha ? 4 : 3);
  const orm = await texture('occlusionRoughnessMetallic', dropAlpha(c.orm), 3);
  const normal = await texture('normal', dropAlpha(c.normal), 3);
  let scale = 0;
  for (let i = 0; i < c.emissive.length; i += 4) scale = Math.max(scale, c.emissive[i], c.emissive[i + 1], c.emissive[i + 2]);
  let emissive = null;
  if (scale > 1e-4) {
    const rgb = new Uint8Array(size * size * 3);
    for (let i = 0, o = 0; i < c.emissive.length; i += 4, o += 3) {
      rgb[o] = srgbByte(c.emissive[i] / scale);
      rgb[o + 1] = srgbByte(c.emissive[i + 1] / scale);
      rgb[o + 2] = srgbByte(c.emissive[i + 2] / scale);
    }
    emissive = await texture('emissive', rgb, 3);
  }
  return { baseColor, orm, normal, emissive, emissiveScale: scale };
}
