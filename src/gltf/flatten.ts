// Document → world-space triangle lists and point/line sets. Walks the scene graph, bakes every
// node transform into the vertices (the renderer draws one model matrix for the whole asset),
// unrolls strips, fans and line loops, dequantizes attributes, and computes normals the file does
// not provide. A skinned mesh is baked in its rest pose (skinned with the default node
// transforms); a primitive an animation moves also keeps its mesh-local data (DeformDesc).

import type { Document, Material, Mesh, Node, Primitive } from '@gltf-transform/core';
import type { InstancedMesh, Visibility } from '@gltf-transform/extensions';
import { mat3, mat4, quat } from 'gl-matrix';
import { LIMITS, ModelError } from './asset';
import { accessorFloats as readFloat } from './accessor-floats';
import type { DeformDesc, LineSetDesc, PrimitiveDesc, PrimitiveOrigin } from './asset';
import type { RigInput } from './rig';
import { Pose } from '../anim/pose';
import { deformVertices } from '../anim/deform';
import {
  allFinite,
  computeNormals,
  flipWinding,
  resize,
  sequentialIndices,
  splitAtRestart,
  transformDirections,
  transformPoints,
  unrollFan,
  unrollStrip,
} from './geometry';

const POINTS = 0;
const LINES = 1;
const LINE_LOOP = 2;
const TRIANGLES = 4;
const TRIANGLE_STRIP = 5;
const TRIANGLE_FAN = 6;

/** A mesh placed by a node: its world matrix, times each EXT_mesh_gpu_instancing instance. */
interface Placement {
  mesh: Mesh;
  node: Node | null;
  world: Float64Array;
  instancing: InstancedMesh | null;
  /** 1, or the number of GPU instances. */
  count: number;
}

interface Decoded {
  name: string;
  label: string; // for messages: mesh "Box" primitive 1
  positions: Float32Array;
  normals: Float32Array | null;
  tangents: Float32Array | null;
  uv0: Float32Array | null;
  uv1: Float32Array | null;
  colors: Float32Array | null;
  indices: Uint32Array;
  targets: { positions: Float32Array | null; normals: Float32Array | null; tangents: Float32Array | null }[];
  /** Four joints and weights per vertex (JOINTS_n/WEIGHTS_n), or null without a skin. */
  joints: Uint16Array | null;
  jointWeights: Float32Array | null;
}

// Matrices in float64: a float32 product loses millimetres on models placed kilometres away.
const identity = () => mat4.identity(new Float64Array(16)) as Float64Array;

function isIdentity(m: ArrayLike<number>): boolean {
  for (let i = 0; i < 16; i++) if (m[i] !== (i % 5 === 0 ? 1 : 0)) return false;
  return true;
}

function meshLabel(doc: Document, mesh: Mesh): string {
  const name = mesh.getName();
  return name ? `mesh "${name}"` : `mesh ${doc.getRoot().listMeshes().indexOf(mesh)}`;
}

function primLabel(doc: Document, mesh: Mesh, prim: Primitive): string {
  const prims = mesh.listPrimitives();
  return prims.length > 1 ? `${meshLabel(doc, mesh)} primitive ${prims.indexOf(prim)}` : meshLabel(doc, mesh);
}

/** Nodes to draw from: the default scene, else every scene, else every root node. */
function collectPlacements(doc: Document, warnings: string[]): Placement[] {
  const root = doc.getRoot();
  const defaultScene = root.getDefaultScene();
  const scenes = defaultScene ? [defaultScene] : root.listScenes();
  const roots = scenes.length ? scenes.flatMap((s) => s.listChildren()) : root.listNodes().filter((n) => !n.getParentNode());
  const placements: Placement[] = [];
  // Explicit stack: deep hierarchies (CAD exports) would overflow recursion.
  const stack: [Node, Float64Array][] = roots.map((n): [Node, Float64Array] => [n, identity()]).reverse();
  while (stack.length) {
    const [node, parent] = stack.pop()!;
    const visibility = node.getExtension<Visibility>('KHR_node_visibility');
    if (visibility && visibility.getVisible() === false) continue;
    const world = mat4.multiply(new Float64Array(16), parent, node.getMatrix()) as Float64Array;
    const mesh = node.getMesh();
    if (mesh) {
      const instancing = node.getExtension<InstancedMesh>('EXT_mesh_gpu_instancing');
      const attr = instancing && (instancing.getAttribute('TRANSLATION') ?? instancing.getAttribute('ROTATION') ?? instancing.getAttribute('SCALE'));
      placements.push({ mesh, node, world, instancing, count: instancing ? (attr?.getCount() ?? 0) : 1 });
    }
    const children = node.listChildren();
    for (let i = children.length - 1; i >= 0; i--) stack.push([children[i], world]);
  }
  if (placements.length === 0 && root.listMeshes().length > 0 && !root.listNodes().some((n) => n.getMesh())) {
    // Validator-style files often have meshes but no nodes; showing them beats showing nothing.
    const n = root.listMeshes().length;
    warnings.push(
      `The file places no mesh in a scene; ${n === 1 ? 'its mesh is' : `its ${n} meshes are`} shown without node transforms.`,
    );
    for (const mesh of root.listMeshes()) placements.push({ mesh, node: null, world: identity(), instancing: null, count: 1 });
  }
  return placements;
}

/** World matrix of instance i (EXT_mesh_gpu_instancing: world · T · R · S). */
function instanceMatrix(p: Placement, i: number): Float64Array {
  const ext = p.instancing;
  if (!ext) return p.world;
  const tv = [0, 0, 0];
  const rv = [0, 0, 0, 1];
  const sv = [1, 1, 1];
  ext.getAttribute('TRANSLATION')?.getElement(i, tv);
  ext.getAttribute('ROTATION')?.getElement(i, rv);
  ext.getAttribute('SCALE')?.getElement(i, sv);
  const local = mat4.fromRotationTranslationScale(new Float64Array(16), quat.normalize([0, 0, 0, 1], rv), tv, sv);
  return mat4.multiply(new Float64Array(16), p.world, local) as Float64Array;
}

function finiteOrZero(a: Float32Array | null): Float32Array | null {
  if (a) for (let i = 0; i < a.length; i++) if (!Number.isFinite(a[i])) a[i] = 0;
  return a;
}

function isDrawable(prim: Primitive): boolean {
  const mode = prim.getMode();
  return (mode === TRIANGLES || mode === TRIANGLE_STRIP || mode === TRIANGLE_FAN) && !!prim.getAttribute('POSITION');
}

function isPointsOrLines(prim: Primitive): boolean {
  return prim.getMode() < TRIANGLES && !!prim.getAttribute('POSITION');
}

/** Triangle count without decoding anything, for the size limits. */
function countTriangles(prim: Primitive): number {
  const n = prim.getIndices()?.getCount() ?? prim.getAttribute('POSITION')!.getCount();
  return prim.getMode() === TRIANGLES ? Math.floor(n / 3) : Math.max(0, n - 2);
}

function decode(doc: Document, file: string, mesh: Mesh, prim: Primitive, warnings: string[]): Decoded | null {
  const label = primLabel(doc, mesh, prim);
  const position = prim.getAttribute('POSITION')!;
  const vertexCount = position.getCount();
  const positions = readFloat(position);
  if (!allFinite(positions)) throw new ModelError(file, `${label} has non-finite POSITION values (NaN or Infinity)`, 'INVALID');

  const attr = (semantic: string, size: number): Float32Array | null => {
    const a = prim.getAttribute(semantic);
    if (!a) return null;
    if (a.getCount() !== vertexCount) {
      throw new ModelError(file, `${semantic} of ${label} has ${a.getCount()} values but POSITION has ${vertexCount}`, 'INVALID');
    }
    return resize(readFloat(a), a.getElementSize(), size, 1);
  };

  const indexAccessor = prim.getIndices();
  let raw = indexAccessor ? new Uint32Array(indexAccessor.getArray() ?? new Uint32Array(indexAccessor.getCount())) : sequentialIndices(vertexCount);
  const mode = prim.getMode();
  const restartExt = doc.getRoot().listExtensionsUsed().some((e) => e.extensionName === 'KHR_mesh_primitive_restart');
  // Restart values are only meaningful for strips/fans under KHR_mesh_primitive_restart.
  const restart =
    indexAccessor && restartExt && mode !== TRIANGLES ? 2 ** (8 * indexAccessor.getComponentSize()) - 1 : null;
  for (let i = 0; i < raw.length; i++) {
    const v = raw[i];
    if (v >= vertexCount && v !== restart) {
      const restartNote =
        indexAccessor && v === 2 ** (8 * indexAccessor.getComponentSize()) - 1 ? ' (the primitive-restart value, which glTF does not allow here)' : '';
      throw new ModelError(
        file,
        `indices of ${label} contain ${v}${restartNote} at position ${i}, but it has only ${vertexCount} vertices`,
        'OUT_OF_BOUNDS',
      );
    }
  }

  let indices: Uint32Array;
  if (mode === TRIANGLES) {
    if (raw.length % 3) {
      warnings.push(`${label} has ${raw.length} indices, not a multiple of 3; the last ${raw.length % 3} were ignored.`);
      raw = raw.subarray(0, raw.length - (raw.length % 3));
    }
    indices = raw;
  } else {
    const unroll = mode === TRIANGLE_STRIP ? unrollStrip : unrollFan;
    indices = Uint32Array.from(splitAtRestart(raw, restart).flatMap((run) => unroll(run)));
  }
  if (indices.length === 0) return null;

  // glTF: without NORMAL, tangents must be ignored (they were made for normals we don't have).
  const normals = attr('NORMAL', 3);
  const tangents = normals ? attr('TANGENT', 4) : null;
  // NaN texture coordinates would poison mip selection for the whole triangle.
  const uv0 = finiteOrZero(attr('TEXCOORD_0', 2));
  const uv1 = finiteOrZero(attr('TEXCOORD_1', 2));
  let colors = attr('COLOR_0', 4);
  // Colours outside 0..1 are invalid glTF; clamping keeps the shader's maths sane.
  if (colors) colors = colors.map((c) => (c < 0 ? 0 : c > 1 ? 1 : Number.isFinite(c) ? c : 1));

  const allTargets = prim.listTargets();
  if (allTargets.length > LIMITS.maxMorphTargets) {
    warnings.push(`${label} has ${allTargets.length} morph targets; Patina uses the first ${LIMITS.maxMorphTargets}.`);
  }
  const targets = allTargets.slice(0, LIMITS.maxMorphTargets).map((t) => {
    const p = t.getAttribute('POSITION');
    const n = t.getAttribute('NORMAL');
    const tg = t.getAttribute('TANGENT');
    return {
      positions: p && p.getCount() === vertexCount ? readFloat(p) : null,
      normals: n && n.getCount() === vertexCount && normals ? readFloat(n) : null,
      tangents: tg && tg.getCount() === vertexCount && tangents ? resize(readFloat(tg), tg.getElementSize(), 3, 0) : null,
    };
  });
  const { joints, jointWeights } = readSkinAttributes(prim, vertexCount);
  const prims = mesh.listPrimitives();
  const name =
    (mesh.getName() || `mesh ${doc.getRoot().listMeshes().indexOf(mesh)}`) +
    (prims.length > 1 ? ` / primitive ${prims.indexOf(prim)}` : '');
  return { name, label, positions, normals, tangents, uv0, uv1, colors, indices, targets, joints, jointWeights };
}

/** The four largest influences of every JOINTS_n / WEIGHTS_n set per vertex, renormalised (the vertex stage reads four). */
function readSkinAttributes(prim: Primitive, vertexCount: number): { joints: Uint16Array | null; jointWeights: Float32Array | null } {
  const sets: [Float32Array, Float32Array][] = [];
  for (let k = 0; ; k++) {
    const j = prim.getAttribute(`JOINTS_${k}`);
    const w = prim.getAttribute(`WEIGHTS_${k}`);
    if (!j || !w) break;
    if (j.getCount() !== vertexCount || w.getCount() !== vertexCount) break;
    sets.push([resize(readFloat(j), j.getElementSize(), 4, 0), resize(readFloat(w), w.getElementSize(), 4, 0)]);
  }
  if (!sets.length) return { joints: null, jointWeights: null };
  const joints = new Uint16Array(vertexCount * 4);
  const jointWeights = new Float32Array(vertexCount * 4);
  const cj: number[] = [];
  const cw: number[] = [];
  for (let v = 0; v < vertexCount; v++) {
    cj.length = 0;
    cw.length = 0;
    for (const [js, ws] of sets) {
      for (let i = 0; i < 4; i++) {
        const w = ws[v * 4 + i];
        if (!(w > 0)) continue;
        // Insert sorted by weight, keeping the four largest.
        let at = cw.length;
        while (at > 0 && cw[at - 1] < w) at--;
        if (at >= 4) continue;
        cw.splice(at, 0, w);
        cj.splice(at, 0, js[v * 4 + i]);
        if (cw.length > 4) {
          cw.length = 4;
          cj.length = 4;
        }
      }
    }
    const sum = cw.reduce((a, b) => a + b, 0);
    for (let i = 0; i < cw.length; i++) {
      joints[v * 4 + i] = cj[i];
      jointWeights[v * 4 + i] = sum > 0 ? cw[i] / sum : 0;
    }
  }
  return { joints, jointWeights };
}

/** Influences of joints the skin does not have (invalid, but seen) weigh nothing; the rest are renormalised. */
function dropMissingJoints(d: DeformDesc, count: number, label: string, warnings: string[]): void {
  const joints = d.joints!;
  const w = d.jointWeights!;
  let dropped = 0;
  for (let v = 0; v < joints.length / 4; v++) {
    let sum = 0;
    for (let i = v * 4; i < v * 4 + 4; i++) {
      if (joints[i] >= count && w[i] > 0) {
        w[i] = 0;
        joints[i] = 0;
        dropped++;
      }
      sum += w[i];
    }
    if (sum > 0) for (let i = v * 4; i < v * 4 + 4; i++) w[i] /= sum;
    else w[v * 4] = 1; // no influence left: follow the skin's first joint
  }
  if (dropped) warnings.push(`${label} names joints its skin does not have (${dropped} influence${dropped === 1 ? '' : 's'}); they were ignored.`);
}

/** A point or line primitive: positions, colours, UVs and a point list or segment-pair list. */
function decodeLines(doc: Document, file: string, mesh: Mesh, prim: Primitive): Omit<LineSetDesc, 'material'> | null {
  const label = primLabel(doc, mesh, prim);
  const position = prim.getAttribute('POSITION')!;
  const vertexCount = position.getCount();
  const positions = readFloat(position);
  if (!allFinite(positions)) throw new ModelError(file, `${label} has non-finite POSITION values (NaN or Infinity)`, 'INVALID');
  const indexAccessor = prim.getIndices();
  const raw = indexAccessor ? new Uint32Array(indexAccessor.getArray() ?? new Uint32Array(indexAccessor.getCount())) : sequentialIndices(vertexCount);
  for (let i = 0; i < raw.length; i++) {
    if (raw[i] >= vertexCount) {
      throw new ModelError(file, `indices of ${label} contain ${raw[i]} at position ${i}, but it has only ${vertexCount} vertices`, 'OUT_OF_BOUNDS');
    }
  }
  const mode = prim.getMode();
  let indices: Uint32Array;
  if (mode === POINTS) indices = raw;
  else if (mode === LINES) indices = raw.subarray(0, raw.length - (raw.length % 2));
  else {
    // Strips and loops become segment pairs: one draw mode (gl.LINES) for every line set.
    const closed = mode === LINE_LOOP && raw.length > 2;
    const segments = Math.max(0, raw.length - 1) + (closed ? 1 : 0);
    indices = new Uint32Array(segments * 2);
    for (let i = 0; i < segments; i++) {
      indices[i * 2] = raw[i];
      indices[i * 2 + 1] = raw[(i + 1) % raw.length];
    }
  }
  if (indices.length === 0) return null;
  const c = prim.getAttribute('COLOR_0');
  let colors = c && c.getCount() === vertexCount ? resize(readFloat(c), c.getElementSize(), 4, 1) : null;
  if (colors) colors = colors.map((v) => (v < 0 ? 0 : v > 1 ? 1 : Number.isFinite(v) ? v : 1));
  const t = prim.getAttribute('TEXCOORD_0');
  const uv0 = t && t.getCount() === vertexCount ? finiteOrZero(resize(readFloat(t), t.getElementSize(), 2, 0)) : null;
  const prims = mesh.listPrimitives();
  const name = (mesh.getName() || `mesh ${doc.getRoot().listMeshes().indexOf(mesh)}`) + (prims.length > 1 ? ` / primitive ${prims.indexOf(prim)}` : '');
  return { name, topology: mode === POINTS ? 'points' : 'lines', positions, colors, uv0, indices };
}

/** Default morph weights (node's, else mesh's) applied to the rest pose. */
function applyMorph(d: Decoded, weights: number[]): { positions: Float32Array; normals: Float32Array | null } {
  if (!weights.some((w) => w !== 0) || d.targets.length === 0) return { positions: d.positions, normals: d.normals };
  const positions = d.positions.slice();
  const normals = d.normals ? d.normals.slice() : null;
  d.targets.forEach((t, k) => {
    const w = weights[k] ?? 0;
    if (!w) return;
    if (t.positions) for (let i = 0; i < positions.length; i++) positions[i] += w * t.positions[i];
    if (t.normals && normals) for (let i = 0; i < normals.length; i++) normals[i] += w * t.normals[i];
  });
  return { positions, normals };
}

function place(file: string, d: Decoded, m: Float64Array, weights: number[], material: number): PrimitiveDesc {
  const morphed = applyMorph(d, weights);
  const plain = isIdentity(m);
  const positions = plain ? morphed.positions.slice() : transformPoints(morphed.positions, m);
  if ((!plain || morphed.positions !== d.positions) && !allFinite(positions)) {
    throw new ModelError(file, `node transforms or morph weights make the POSITION values of ${d.label} non-finite`, 'INVALID');
  }
  const upper = mat3.fromMat4(new Float64Array(9), m) as Float64Array;
  const det = mat3.determinant(upper);
  // Normals transform by the inverse transpose, so non-uniform scale keeps them perpendicular.
  const normalMatrix = (mat3.normalFromMat4(new Float64Array(9), m) as Float64Array | null) ?? upper;
  const indices = det < 0 ? flipWinding(d.indices) : d.indices.slice();

  let normals: Float32Array;
  if (morphed.normals) {
    normals = new Float32Array(morphed.normals.length);
    const bad = transformDirections(morphed.normals, normalMatrix, 3, normals);
    if (bad.length) {
      // Zero-length normals in the file: fill just those from the geometry.
      const computed = computeNormals(positions, indices);
      for (const v of bad) normals.set(computed.subarray(v * 3, v * 3 + 3), v * 3);
    }
  } else normals = computeNormals(positions, indices);

  let tangents: Float32Array | null = null;
  if (d.tangents) {
    tangents = new Float32Array(d.tangents.length);
    transformDirections(d.tangents, upper, 4, tangents);
    for (let i = 3; i < tangents.length; i += 4) {
      const w = tangents[i] < 0 ? -1 : 1;
      tangents[i] = det < 0 ? -w : w; // a mirror flips the bitangent's handedness
    }
  }
  return {
    name: d.name,
    positions,
    normals,
    tangents,
    uv0: d.uv0,
    uv1: d.uv1,
    colors: d.colors,
    indices,
    material,
  };
}

/** Concatenates copies of one primitive (same attributes present in each). */
function merge(copies: PrimitiveDesc[]): PrimitiveDesc {
  const cat = (pick: (p: PrimitiveDesc) => Float32Array | null): Float32Array | null => {
    if (!pick(copies[0])) return null;
    const out = new Float32Array(copies.reduce((n, p) => n + pick(p)!.length, 0));
    let o = 0;
    for (const p of copies) {
      out.set(pick(p)!, o);
      o += pick(p)!.length;
    }
    return out;
  };
  const indices = new Uint32Array(copies.reduce((n, p) => n + p.indices.length, 0));
  let io = 0;
  let base = 0;
  for (const p of copies) {
    for (let i = 0; i < p.indices.length; i++) indices[io + i] = p.indices[i] + base;
    io += p.indices.length;
    base += p.positions.length / 3;
  }
  return {
    ...copies[0],
    positions: cat((p) => p.positions)!,
    normals: cat((p) => p.normals)!,
    tangents: cat((p) => p.tangents),
    uv0: cat((p) => p.uv0),
    uv1: cat((p) => p.uv1),
    colors: cat((p) => p.colors),
    indices,
  };
}

const fmt = (n: number) => n.toLocaleString('en-US');

export interface Flattened {
  primitives: PrimitiveDesc[];
  lines: LineSetDesc[];
}

/** Mesh-local data of a primitive an animation moves (normals computed locally when the file has none). */
function deformDesc(d: Decoded, node: number, weights: number[], skin: number | null): DeformDesc {
  return {
    node,
    positions: d.positions,
    normals: d.normals ?? computeNormals(d.positions, d.indices),
    tangents: d.tangents,
    targets: d.targets,
    weights,
    skin,
    // Copies: the decoded primitive is shared by every node that places it, perhaps with other skins.
    joints: skin === null ? null : (d.joints?.slice() ?? null),
    jointWeights: skin === null ? null : (d.jointWeights?.slice() ?? null),
  };
}

/**
 * A skinned primitive's rest pose: skinned with the joints' default transforms (the mesh node's
 * own transform does not apply to a skinned mesh, glTF 2.0 §3.7.3).
 */
function placeSkinned(file: string, d: Decoded, deform: DeformDesc, joints: Float32Array, material: number): PrimitiveDesc {
  const n = d.positions.length / 3;
  const positions = new Float32Array(n * 3);
  const normals = new Float32Array(n * 3);
  const tangents = d.tangents ? new Float32Array(n * 4) : undefined;
  deformVertices(deform, deform.weights, IDENTITY32, joints, { positions, normals, tangents });
  if (!allFinite(positions)) throw new ModelError(file, `the skin makes the POSITION values of ${d.label} non-finite`, 'INVALID');
  return { name: d.name, positions, normals, tangents: tangents ?? null, uv0: d.uv0, uv1: d.uv1, colors: d.colors, indices: d.indices.slice(), material };
}

const IDENTITY32 = new Float32Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);

export function flatten(
  doc: Document,
  file: string,
  materialIndex: Map<Material, number>,
  warnings: string[],
  rig: RigInput | null = null,
): Flattened {
  const placements = collectPlacements(doc, warnings);

  // Count first, so an oversized file is refused before anything big is allocated.
  let triangles = 0;
  let vertices = 0;
  let pointLine = 0;
  let noPosition = 0;
  const seen = new Set<Primitive>();
  for (const p of placements) {
    for (const prim of p.mesh.listPrimitives()) {
      const position = prim.getAttribute('POSITION');
      if (!position) {
        if (!seen.has(prim)) noPosition++;
        seen.add(prim);
        continue;
      }
      if (isDrawable(prim)) triangles += countTriangles(prim) * p.count;
      else if (!seen.has(prim)) pointLine++;
      seen.add(prim);
      vertices += position.getCount() * p.count;
    }
  }
  if (triangles > LIMITS.maxTriangles) {
    throw new ModelError(file, `has ${fmt(triangles)} triangles; Patina draws at most ${fmt(LIMITS.maxTriangles)}`, 'TOO_LARGE');
  }
  if (vertices > LIMITS.maxVertices) {
    throw new ModelError(file, `has ${fmt(vertices)} vertices; Patina draws at most ${fmt(LIMITS.maxVertices)}`, 'TOO_LARGE');
  }
  if (noPosition) {
    warnings.push(`${noPosition} primitive${noPosition === 1 ? '' : 's'} without a POSITION attribute skipped.`);
  }

  // The rest pose (the default one, unless it collapses a moving mesh): every mesh is baked in it,
  // skinned ones too, and it is where the noise lies.
  const pose = rig ? new Pose(rig.rig) : null;
  if (pose && rig!.rig.rest) {
    for (const p of placements) {
      const i = p.node ? rig!.index.get(p.node) : undefined;
      if (i !== undefined) p.world = Float64Array.from(pose.world(i));
    }
  }
  const restJoints = new Map<number, Float32Array>();
  const root = doc.getRoot();
  const nodeNumber = new Map(root.listNodes().map((n, i) => [n, i]));
  const meshNumber = new Map(root.listMeshes().map((m, i) => [m, i]));
  let instancedMoving = 0;
  const cache = new Map<Primitive, Decoded | null>();
  const lineCache = new Map<Primitive, Omit<LineSetDesc, 'material'> | null>();
  const out: PrimitiveDesc[] = [];
  const lines: LineSetDesc[] = [];
  for (const p of placements) {
    const weights = p.node?.getWeights().length ? p.node.getWeights() : p.mesh.getWeights();
    const nodeIndex = p.node && rig ? (rig.index.get(p.node) ?? -1) : -1;
    const skin = p.node?.getSkin() ?? null;
    const skinIndex = skin && rig ? doc.getRoot().listSkins().indexOf(skin) : -1;
    const meshPrims = p.mesh.listPrimitives();
    for (const prim of meshPrims) {
      if (p.count === 0) continue;
      const origin = (flipped: boolean, skinned: boolean): PrimitiveOrigin => ({
        node: p.node ? (nodeNumber.get(p.node) ?? -1) : -1,
        mesh: meshNumber.get(p.mesh) ?? -1,
        primitive: meshPrims.indexOf(prim),
        instances: p.count,
        flipped,
        skinned,
      });
      const material = prim.getMaterial();
      const index = material ? (materialIndex.get(material) ?? -1) : -1;
      if (isPointsOrLines(prim)) {
        if (!lineCache.has(prim)) lineCache.set(prim, decodeLines(doc, file, p.mesh, prim));
        const l = lineCache.get(prim);
        if (!l) continue;
        for (let i = 0; i < p.count; i++) {
          const m = instanceMatrix(p, i);
          const moving = p.count === 1 && nodeIndex >= 0 && rig!.movingNodes.has(nodeIndex);
          lines.push({ ...l, positions: isIdentity(m) ? l.positions.slice() : transformPoints(l.positions, m), material: index, ...(moving ? { node: nodeIndex } : {}) });
        }
        continue;
      }
      if (!isDrawable(prim)) continue;
      if (!cache.has(prim)) cache.set(prim, decode(doc, file, p.mesh, prim, warnings));
      const d = cache.get(prim);
      if (!d) continue;
      const skinned = skinIndex >= 0 && !!d.joints && p.count === 1;
      if (skinned) {
        const s = rig!.rig.skins[skinIndex];
        let joints = restJoints.get(skinIndex);
        if (!joints) restJoints.set(skinIndex, (joints = pose!.jointMatrices(skinIndex)));
        const deform = deformDesc(d, nodeIndex, weights, skinIndex);
        dropMissingJoints(deform, s.joints.length, d.label, warnings);
        const moves = s.joints.some((j) => rig!.movingNodes.has(j)) || rig!.morphNodes.has(nodeIndex);
        const placed = { ...placeSkinned(file, d, deform, joints, index), origin: origin(false, true) };
        out.push(moves ? { ...placed, deform } : placed);
        continue;
      }
      const moves = nodeIndex >= 0 && (rig!.movingNodes.has(nodeIndex) || rig!.morphNodes.has(nodeIndex));
      if (moves && p.count > 1) instancedMoving++;
      const copies = Array.from({ length: p.count }, (_, i) => place(file, d, instanceMatrix(p, i), weights, index));
      // GPU instances become one merged primitive: one draw call, not thousands.
      const flipped = mat3.determinant(mat3.fromMat4(new Float64Array(9), instanceMatrix(p, 0)) as Float64Array) < 0;
      const placed = { ...(copies.length === 1 ? copies[0] : merge(copies)), origin: origin(flipped, false) };
      out.push(moves && p.count === 1 ? { ...placed, deform: deformDesc(d, nodeIndex, weights, null) } : placed);
    }
  }
  if (instancedMoving) warnings.push('Instanced meshes (EXT_mesh_gpu_instancing) are shown in their rest pose; their animation is not played.');
  if (pointLine && out.length === 0 && lines.length) {
    warnings.push('This file has only points and lines: the procedural layers apply to triangles, so they show nothing here.');
  }

  if (out.length === 0 && lines.length === 0) {
    const meshes = doc.getRoot().listMeshes().length;
    let why: string;
    if (meshes === 0) why = 'has no meshes';
    else if (noPosition) why = 'contains nothing to draw (its primitives have no POSITION attribute)';
    else if (placements.length === 0) why = 'contains nothing to draw (no mesh is visible in its scene)';
    else why = 'contains nothing to draw (every triangle, line and point list is empty)';
    throw new ModelError(file, why, 'NO_TRIANGLES');
  }
  return { primitives: out, lines };
}
