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
 * Builds the glTF document for a model.
 * @param {ModelSpec} spec
 */
export function buildDocument(spec) {
  const doc = new Document();
  doc.getRoot().getAsset().generator = 'Patina make-models (glTF-Transform)';
  const buffer = doc.createBuffer('buffer');
  const mat = doc.createMaterial(spec.material.name)
    .setBaseColorFactor([...spec.material.baseColor.slice(0, 3), 1])
    .setMetallicFactor(spec.material.metallic)
    .setRoughnessFactor(spec.material.roughness)
    // Open surfaces (Newell's teapot has a gap under the lid, the grid is a sheet) show their inside.
    .setDoubleSided(!!spec.material.doubleSided);

  const meshes = new Map();
  for (const [key, m] of Object.entries(spec.meshes)) {
    if (m.triangleCount === 0) throw new Error(`mesh ${key} has no triangles`);
    const prim = doc.createPrimitive().setMaterial(mat);
    const acc = (name, type, array) => doc.createAccessor(name).setType(type).setArray(array).setBuffer(buffer);
    prim.setAttribute('POSITION', acc(`${key}_position`, 'VEC3', new Float32Array(m.positions)));
    prim.setAttribute('NORMAL', acc(`${key}_normal`, 'VEC3', new Float32Array(m.normals)));
    if (m.tangents) prim.setAttribute('TANGENT', acc(`${key}_tangent`, 'VEC4', new Float32Array(m.tangents)));
    prim.setAttribute('TEXCOORD_0', acc(`${key}_texcoord`, 'VEC2', new Float32Array(m.uvs)));
    // 65535 is the primitive-restart value for u16 indices, so u16 only up to 65535 vertices.
    const IndexArray = m.vertexCount <= 65535 ? Uint16Array : Uint32Array;
    prim.setIndices(acc(`${key}_indices`, 'SCALAR', new IndexArray(m.indices)));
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
  return doc;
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
