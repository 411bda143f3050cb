// Turns Mesh objects and a node tree into a glTF 2.0 binary (GLB) with @gltf-transform/core.
import { Document, NodeIO } from '@gltf-transform/core';

/**
 * @typedef {{ name: string, baseColor: number[], metallic: number, roughness: number }} MaterialSpec
 * @typedef {{ name: string, mesh?: string, translation?: number[], rotation?: number[],
 *             scale?: number[], children?: NodeSpec[] }} NodeSpec
 * @typedef {{ name: string, material: MaterialSpec, meshes: Record<string, import('./mesh.mjs').Mesh>,
 *             root: NodeSpec }} ModelSpec
 */

/** Quaternion [x, y, z, w] for a rotation of `angle` radians about the unit `axis`. */
export function quatAxisAngle(axis, angle) {
  const s = Math.sin(angle / 2);
  return [axis[0] * s, axis[1] * s, axis[2] * s, Math.cos(angle / 2)];
}

/** Hamilton product a·b (apply b first, then a). */
export function quatMul(a, b) {
  return [
    a[3] * b[0] + a[0] * b[3] + a[1] * b[2] - a[2] * b[1],
    a[3] * b[1] - a[0] * b[2] + a[1] * b[3] + a[2] * b[0],
    a[3] * b[2] + a[0] * b[1] - a[1] * b[0] + a[2] * b[3],
    a[3] * b[3] - a[0] * b[0] - a[1] * b[1] - a[2] * b[2],
  ];
}

/**
 * Builds the glTF document for a model. `material` is the model's one material; a model with
 * several gives `materials` (name → spec) and `meshMaterials` (mesh key → material name, default
 * the first). A material may carry PNG textures: `textures: { baseColor, metallicRoughness,
 * occlusion, normal }` (Uint8Array each). Meshes given as the same Mesh object share accessors.
 * @param {ModelSpec & { materials?: Record<string, MaterialSpec & { textures?: Record<string, Uint8Array> }>,
 *         meshMaterials?: Record<string, string>, extras?: Record<string, unknown> }} spec
 */
export function buildDocument(spec) {
  const doc = new Document();
  doc.getRoot().getAsset().generator = 'Patina make-models (glTF-Transform)';
  const buffer = doc.createBuffer('buffer');
  const specs = spec.materials ?? { [spec.material.name]: spec.material };
  const materials = new Map();
  for (const [name, ms] of Object.entries(specs)) materials.set(name, makeMaterial(doc, name, ms));
  const firstMaterial = materials.values().next().value;

  const geometry = new Map(); // Mesh → its accessors, so repeated geometry is stored once
  const accessorsOf = (key, m) => {
    if (geometry.has(m)) return geometry.get(m);
    const acc = (name, type, array) => doc.createAccessor(name).setType(type).setArray(array).setBuffer(buffer);
    const a = {
      POSITION: acc(`${key}_position`, 'VEC3', new Float32Array(m.positions)),
      NORMAL: acc(`${key}_normal`, 'VEC3', new Float32Array(m.normals)),
      TANGENT: m.tangents ? acc(`${key}_tangent`, 'VEC4', new Float32Array(m.tangents)) : null,
      TEXCOORD_0: acc(`${key}_texcoord`, 'VEC2', new Float32Array(m.uvs)),
      // 65535 is the primitive-restart value for u16 indices, so u16 only up to 65535 vertices.
      indices: acc(`${key}_indices`, 'SCALAR', new (m.vertexCount <= 65535 ? Uint16Array : Uint32Array)(m.indices)),
    };
    geometry.set(m, a);
    return a;
  };
  const meshes = new Map();
  for (const [key, m] of Object.entries(spec.meshes)) {
    if (m.triangleCount === 0) throw new Error(`mesh ${key} has no triangles`);
    const matName = spec.meshMaterials?.[key];
    if (matName && !materials.has(matName)) throw new Error(`mesh ${key}: unknown material ${matName}`);
    const prim = doc.createPrimitive().setMaterial(matName ? materials.get(matName) : firstMaterial);
    const a = accessorsOf(key, m);
    for (const attr of ['POSITION', 'NORMAL', 'TANGENT', 'TEXCOORD_0']) if (a[attr]) prim.setAttribute(attr, a[attr]);
    prim.setIndices(a.indices);
    meshes.set(key, doc.createMesh(key).addPrimitive(prim));
  }

  const scene = doc.createScene(spec.name);
  doc.getRoot().setDefaultScene(scene);
  /** @param {NodeSpec} ns */
  const makeNode = (ns) => {
    const node = doc.createNode(ns.name);
    if (ns.mesh) {
      const mesh = meshes.get(ns.mesh);
      if (!mesh) throw new Error(`unknown mesh ${ns.mesh}`);
      node.setMesh(mesh);
    }
    if (ns.translation) node.setTranslation(/** @type {[number, number, number]} */ (ns.translation));
    if (ns.rotation) node.setRotation(/** @type {[number, number, number, number]} */ (ns.rotation));
    if (ns.scale) node.setScale(/** @type {[number, number, number]} */ (ns.scale));
    for (const c of ns.children ?? []) node.addChild(makeNode(c));
    return node;
  };
  scene.addChild(makeNode(spec.root));
  if (spec.extras) scene.setExtras(spec.extras);
  return doc;
}

/** One metallic-roughness material, with its PNG textures if it has any. */
function makeMaterial(doc, name, ms) {
  const mat = doc.createMaterial(name)
    .setBaseColorFactor([...ms.baseColor.slice(0, 3), 1])
    .setMetallicFactor(ms.metallic)
    .setRoughnessFactor(ms.roughness)
    // Open surfaces (Newell's teapot has a gap under the lid, the grid is a sheet) show their inside.
    .setDoubleSided(!!ms.doubleSided);
  const t = ms.textures ?? {};
  const tex = (slot, bytes) => doc.createTexture(`${name}_${slot}`).setImage(bytes).setMimeType('image/png');
  if (t.baseColor) mat.setBaseColorTexture(tex('baseColor', t.baseColor));
  if (t.metallicRoughness) mat.setMetallicRoughnessTexture(tex('metallicRoughness', t.metallicRoughness));
  if (t.occlusion) mat.setOcclusionTexture(tex('occlusion', t.occlusion));
  if (t.normal) mat.setNormalTexture(tex('normal', t.normal));
  return mat;
}

/** Triangles drawn by the default scene (a mesh instanced by several nodes counts each time). */
export function sceneTriangleCount(doc) {
  let total = 0;
  const scene = doc.getRoot().getDefaultScene() ?? doc.getRoot().listScenes()[0];
  scene.traverse((node) => {
    const mesh = node.getMesh();
    if (!mesh) return;
    for (const prim of mesh.listPrimitives()) {
      const idx = prim.getIndices();
      total += (idx ? idx.getCount() : prim.getAttribute('POSITION').getCount()) / 3;
    }
  });
  return total;
}

/** Serialises to GLB bytes. */
export async function toGLB(doc) {
  return new NodeIO().writeBinary(doc);
}
