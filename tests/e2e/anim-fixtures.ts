// glTF documents built in code for the animation, skinning, morph-target and point/line tests.
// All are deterministic, right-handed with Y up, CCW front faces with outward normals, and use
// metallic-roughness materials (metallic 0, roughness 0.5, light base colours).

import { Document, type Accessor, type Material, type Node } from '@gltf-transform/core';
import { mat4 } from 'gl-matrix';
import { cubeDocument } from './fixtures';

type Rgba = [number, number, number, number];
type Interpolation = 'STEP' | 'LINEAR' | 'CUBICSPLINE';

function material(doc: Document, name: string, color: Rgba): Material {
  return doc.createMaterial(name).setBaseColorFactor(color).setMetallicFactor(0).setRoughnessFactor(0.5);
}

function accessor(doc: Document, type: 'SCALAR' | 'VEC2' | 'VEC3' | 'VEC4' | 'MAT4', data: ArrayLike<number>, kind: 'float' | 'u8' | 'u16' | 'u32' = 'float'): Accessor {
  const array =
    kind === 'u8' ? new Uint8Array(data) : kind === 'u16' ? new Uint16Array(data) : kind === 'u32' ? new Uint32Array(data) : new Float32Array(data);
  return doc.createAccessor().setType(type).setBuffer(doc.getRoot().listBuffers()[0]).setArray(array);
}

/** Rotation about an axis as an [x, y, z, w] quaternion (exactly unit length for the axes used here). */
function axisAngle(axis: 'y' | 'z', degrees: number): number[] {
  const half = (degrees * Math.PI) / 360;
  const s = Math.sin(half);
  const c = Math.cos(half);
  if (degrees === 180) return axis === 'y' ? [0, 1, 0, 0] : [0, 0, 1, 0];
  return axis === 'y' ? [0, s, 0, c] : [0, 0, s, c];
}

/**
 * Keyframe values as the sampler's output: plain values for STEP and LINEAR, and
 * [in-tangent, value, out-tangent] triples for CUBICSPLINE (tangents given per key, zero by default).
 */
function samplerOutput(values: number[][], interpolation: Interpolation, tangents?: number[][]): number[] {
  if (interpolation !== 'CUBICSPLINE') return values.flat();
  return values.flatMap((v, k) => {
    const t = tangents?.[k] ?? v.map(() => 0);
    return [...t, ...v, ...t];
  });
}

/**
 * One mesh "points-lines" on node 0 "points-lines" with, in order, a POINTS primitive (a 5 × 5 grid
 * in z = 0, x, y ∈ [-1, 1], COLOR_0 vec4 by position), a LINES square outline (4 segments, 8 indices),
 * a LINE_STRIP zig-zag (6 vertices) and a LINE_LOOP triangle (3 vertices), none with normals, each
 * with its own material; with `withTriangles`, a fifth TRIANGLES quad (with normals, facing +Z)
 * behind them at z = -0.5.
 */
export function pointsLinesDocument(opts: { withTriangles?: boolean } = {}): Document {
  const doc = new Document();
  doc.createBuffer('data');
  const mesh = doc.createMesh('points-lines');

  const gridPos: number[] = [];
  const gridColor: number[] = [];
  for (let j = 0; j < 5; j++)
    for (let i = 0; i < 5; i++) {
      const x = -1 + i * 0.5;
      const y = -1 + j * 0.5;
      gridPos.push(x, y, 0);
      gridColor.push((x + 1) / 2, (y + 1) / 2, 1 - (x + 1) / 4, 1);
    }
  mesh.addPrimitive(
    doc.createPrimitive().setMode(0)
      .setAttribute('POSITION', accessor(doc, 'VEC3', gridPos))
      .setAttribute('COLOR_0', accessor(doc, 'VEC4', gridColor))
      .setMaterial(material(doc, 'points', [1, 1, 1, 1])),
  );

  const s = 1.25;
  mesh.addPrimitive(
    doc.createPrimitive().setMode(1)
      .setAttribute('POSITION', accessor(doc, 'VEC3', [-s, -s, 0, s, -s, 0, s, s, 0, -s, s, 0]))
      .setIndices(accessor(doc, 'SCALAR', [0, 1, 1, 2, 2, 3, 3, 0], 'u16'))
      .setMaterial(material(doc, 'lines', [0.95, 0.75, 0.6, 1])),
  );

  const zigzag: number[] = [];
  for (let i = 0; i < 6; i++) zigzag.push(-1 + i * 0.4, i % 2 === 0 ? -1.5 : -1.1, 0);
  mesh.addPrimitive(
    doc.createPrimitive().setMode(3)
      .setAttribute('POSITION', accessor(doc, 'VEC3', zigzag))
      .setMaterial(material(doc, 'line-strip', [0.6, 0.9, 0.65, 1])),
  );

  mesh.addPrimitive(
    doc.createPrimitive().setMode(2)
      .setAttribute('POSITION', accessor(doc, 'VEC3', [-0.5, 1.1, 0, 0.5, 1.1, 0, 0, 1.6, 0]))
      .setMaterial(material(doc, 'line-loop', [0.65, 0.75, 0.95, 1])),
  );

  if (opts.withTriangles) {
    const q = 1.5;
    mesh.addPrimitive(
      doc.createPrimitive().setMode(4)
        .setAttribute('POSITION', accessor(doc, 'VEC3', [-q, -q, -0.5, q, -q, -0.5, q, q, -0.5, -q, q, -0.5]))
        .setAttribute('NORMAL', accessor(doc, 'VEC3', [0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1]))
        .setIndices(accessor(doc, 'SCALAR', [0, 1, 2, 0, 2, 3], 'u16'))
        .setMaterial(material(doc, 'backdrop', [0.85, 0.85, 0.8, 1])),
    );
  }

  doc.getRoot().setDefaultScene(doc.createScene('scene').addChild(doc.createNode('points-lines').setMesh(mesh)));
  return doc;
}

/**
 * `cubeDocument(1)` (node 0 "cube", mesh "cube", 24 vertices) with a material and two animations
 * on the node: "spin-and-slide" (rotation about Y of 0°, 90°, 180° at t = 0, 1, 2 s and translation
 * x 0 → 1 over 2 s, both with the given interpolation) and "bounce" (translation y 0 → 0.5 → 0 over
 * 1 s, LINEAR). CUBICSPLINE keys are [in, value, out] triples: zero tangents for the rotation,
 * 0.5 units/s for the translation (so the slide is still uniform).
 */
export function animatedBoxDocument(interpolation: Interpolation = 'LINEAR'): Document {
  const doc = cubeDocument(1);
  doc.getRoot().setDefaultScene(doc.getRoot().listScenes()[0]);
  const node = doc.getRoot().listNodes()[0];
  node.getMesh()!.listPrimitives()[0].setMaterial(material(doc, 'box', [0.9, 0.85, 0.75, 1]));

  const spin = doc.createAnimation('spin-and-slide');
  const rotation = doc.createAnimationSampler()
    .setInput(accessor(doc, 'SCALAR', [0, 1, 2]))
    .setOutput(accessor(doc, 'VEC4', samplerOutput([axisAngle('y', 0), axisAngle('y', 90), axisAngle('y', 180)], interpolation)))
    .setInterpolation(interpolation);
  const slide = doc.createAnimationSampler()
    .setInput(accessor(doc, 'SCALAR', [0, 2]))
    .setOutput(accessor(doc, 'VEC3', samplerOutput([[0, 0, 0], [1, 0, 0]], interpolation, [[0.5, 0, 0], [0.5, 0, 0]])))
    .setInterpolation(interpolation);
  spin.addSampler(rotation).addSampler(slide)
    .addChannel(doc.createAnimationChannel().setTargetNode(node).setTargetPath('rotation').setSampler(rotation))
    .addChannel(doc.createAnimationChannel().setTargetNode(node).setTargetPath('translation').setSampler(slide));

  const bounce = doc.createAnimation('bounce');
  const hop = doc.createAnimationSampler()
    .setInput(accessor(doc, 'SCALAR', [0, 0.5, 1]))
    .setOutput(accessor(doc, 'VEC3', [0, 0, 0, 0, 0.5, 0, 0, 0, 0]))
    .setInterpolation('LINEAR');
  bounce.addSampler(hop).addChannel(doc.createAnimationChannel().setTargetNode(node).setTargetPath('translation').setSampler(hop));
  return doc;
}

/** Vertex indices of a face of `cubeDocument(1)`: faces are +X, -X, +Y, -Y, +Z, -Z, 4 vertices each. */
export const CUBE_FACE_VERTICES = { px: [0, 1, 2, 3], nx: [4, 5, 6, 7], py: [8, 9, 10, 11], ny: [12, 13, 14, 15], pz: [16, 17, 18, 19], nz: [20, 21, 22, 23] };

/**
 * `cubeDocument(1)` (node 0 "cube", mesh "cube") with two morph targets: 0 "raise-top" moves the
 * +Y face's 4 vertices up by 1 (POSITION only), 1 "push-right" moves the +X face's 4 vertices out
 * by 0.5 along x (POSITION and zero NORMAL deltas). Default weights [0, 0], names in the mesh's
 * extras.targetNames, and an animation "grow" on the node's weights: [0, 0], [1, 0], [1, 1] at
 * t = 0, 1, 2 s, LINEAR.
 */
export function morphCubeDocument(): Document {
  const doc = cubeDocument(1);
  doc.getRoot().setDefaultScene(doc.getRoot().listScenes()[0]);
  const node = doc.getRoot().listNodes()[0];
  const mesh = node.getMesh()!;
  const prim = mesh.listPrimitives()[0];
  prim.setMaterial(material(doc, 'morph', [0.8, 0.9, 0.85, 1]));
  const count = prim.getAttribute('POSITION')!.getCount();

  const up = new Array<number>(count * 3).fill(0);
  for (const v of CUBE_FACE_VERTICES.py) up[v * 3 + 1] = 1;
  const out = new Array<number>(count * 3).fill(0);
  for (const v of CUBE_FACE_VERTICES.px) out[v * 3] = 0.5;
  prim.addTarget(doc.createPrimitiveTarget('raise-top').setAttribute('POSITION', accessor(doc, 'VEC3', up)));
  prim.addTarget(
    doc.createPrimitiveTarget('push-right')
      .setAttribute('POSITION', accessor(doc, 'VEC3', out))
      .setAttribute('NORMAL', accessor(doc, 'VEC3', new Array<number>(count * 3).fill(0))),
  );
  mesh.setWeights([0, 0]).setExtras({ targetNames: ['raise-top', 'push-right'] });

  const grow = doc.createAnimation('grow');
  const sampler = doc.createAnimationSampler()
    .setInput(accessor(doc, 'SCALAR', [0, 1, 2]))
    .setOutput(accessor(doc, 'SCALAR', [0, 0, 1, 0, 1, 1]))
    .setInterpolation('LINEAR');
  grow.addSampler(sampler).addChannel(doc.createAnimationChannel().setTargetNode(node).setTargetPath('weights').setSampler(sampler));
  return doc;
}

/**
 * A skinned figure: a vertical open cylinder (radius 0.2, y from 0 to 2, 24 segments around with a
 * duplicated seam, `rings` bands of height, normals and TEXCOORD_0) skinned to a chain of `joints`
 * joints stacked along +Y (joint k at y = 2k / joints, each the child of the one before). Each
 * vertex blends the two joints nearest its height (linearly; above the last joint it follows the
 * last one); inverse bind matrices invert the joints' bind-pose world matrices.
 *
 * Nodes: 0 "tube" (the skinned mesh, no transform, not in the joint hierarchy) and 1 "joint0"
 * (skin.skeleton) are siblings, the two root nodes of the scene; joint k is node k + 1, the only
 * child of joint k - 1. Animation "bend" rotates every joint but the root about Z: 0°, 30°, 60° at
 * t = 0, 1, 2 s, LINEAR.
 */
export function skinnedTubeDocument(opts: { joints?: number; rings?: number } = {}): Document {
  const jointCount = opts.joints ?? 3;
  const rings = opts.rings ?? 16;
  const segments = 24;
  const radius = 0.2;
  const height = 2;
  const spacing = height / jointCount;

  const doc = new Document();
  doc.createBuffer('data');
  const tube = doc.createNode('tube');
  const joints: Node[] = [];
  for (let k = 0; k < jointCount; k++) {
    const joint = doc.createNode(`joint${k}`).setTranslation([0, k === 0 ? 0 : spacing, 0]);
    if (k > 0) joints[k - 1].addChild(joint);
    joints.push(joint);
  }
  // Both roots of the scene: a skinned mesh under a parent draws the validator's
  // NODE_SKINNED_MESH_NON_ROOT warning (parent transforms do not apply to skinned meshes).
  doc.getRoot().setDefaultScene(doc.createScene('scene').addChild(tube).addChild(joints[0]));

  const positions: number[] = [];
  const normals: number[] = [];
  const uvs: number[] = [];
  const jointIds: number[] = [];
  const weights: number[] = [];
  const indices: number[] = [];
  for (let r = 0; r <= rings; r++) {
    const y = (r / rings) * height;
    // The two nearest joints by height and the blend between them.
    const t = (r * jointCount) / rings; // = y / spacing, without rounding error
    const j0 = Math.min(Math.floor(t), jointCount - 1);
    const f = j0 === jointCount - 1 ? 0 : t - j0;
    const w1 = Math.fround(f);
    // A slot of weight 0 names joint 0 (the validator warns on any other joint with no weight).
    const j1 = w1 > 0 ? j0 + 1 : 0;
    const w0 = Math.fround(1 - w1);
    for (let s = 0; s <= segments; s++) {
      const a = (s / segments) * 2 * Math.PI;
      const sin = s === segments ? 0 : Math.sin(a);
      const cos = s === segments ? 1 : Math.cos(a);
      positions.push(radius * sin, y, radius * cos);
      normals.push(sin, 0, cos);
      uvs.push(s / segments, 1 - y / height);
      jointIds.push(j0, j1, 0, 0);
      weights.push(w0, w1, 0, 0);
    }
  }
  const row = segments + 1;
  for (let r = 0; r < rings; r++)
    for (let s = 0; s < segments; s++) {
      const a = r * row + s;
      const b = a + 1;
      const c = a + row + 1;
      const d = a + row;
      indices.push(a, b, c, a, c, d);
    }

  const prim = doc.createPrimitive()
    .setAttribute('POSITION', accessor(doc, 'VEC3', positions))
    .setAttribute('NORMAL', accessor(doc, 'VEC3', normals))
    .setAttribute('TEXCOORD_0', accessor(doc, 'VEC2', uvs))
    .setAttribute('JOINTS_0', accessor(doc, 'VEC4', jointIds, jointCount <= 256 ? 'u8' : 'u16'))
    .setAttribute('WEIGHTS_0', accessor(doc, 'VEC4', weights))
    .setIndices(accessor(doc, 'SCALAR', indices, positions.length / 3 <= 65536 ? 'u16' : 'u32'))
    .setMaterial(material(doc, 'tube', [0.9, 0.8, 0.7, 1]));
  tube.setMesh(doc.createMesh('tube').addPrimitive(prim));

  const ibm: number[] = [];
  for (const joint of joints) {
    const inv = mat4.create();
    mat4.invert(inv, joint.getWorldMatrix() as unknown as mat4);
    ibm.push(...inv);
  }
  const skin = doc.createSkin('tube-skin').setSkeleton(joints[0]).setInverseBindMatrices(accessor(doc, 'MAT4', ibm));
  for (const joint of joints) skin.addJoint(joint);
  tube.setSkin(skin);

  if (jointCount > 1) {
    const bend = doc.createAnimation('bend');
    const input = accessor(doc, 'SCALAR', [0, 1, 2]);
    const output = accessor(doc, 'VEC4', [axisAngle('z', 0), axisAngle('z', 30), axisAngle('z', 60)].flat());
    for (const joint of joints.slice(1)) {
      const sampler = doc.createAnimationSampler().setInput(input).setOutput(output).setInterpolation('LINEAR');
      bend.addSampler(sampler).addChannel(doc.createAnimationChannel().setTargetNode(joint).setTargetPath('rotation').setSampler(sampler));
    }
  }
  return doc;
}

/**
 * The skinned tube with 80 joints (more mat4s than fit in many WebGL implementations' uniform
 * arrays) and 160 bands: node 0 "tube", joints 0 … 79 are nodes 1 … 80.
 */
export function manyJointsDocument(): Document {
  return skinnedTubeDocument({ joints: 80, rings: 160 });
}

/** Column count of `manyTargetsDocument`'s plane (vertex columns are one more). */
export const MANY_TARGETS_QUADS = 16;

/**
 * A plane in y = 0 (x, z ∈ [-1, 1], 16 × 16 quads, 17 × 17 vertices, normals +Y) on node 0 "plane",
 * mesh "plane", with 12 morph targets: target k raises the vertex column i = k (x = -1 + k / 8) by
 * 0.1 · (k + 1). Vertex (i, j) is index j · 17 + i (i along x, j along z). Default weights all 0.5,
 * names "column0" … "column11" in extras.targetNames; no animation.
 */
export function manyTargetsDocument(): Document {
  const n = MANY_TARGETS_QUADS;
  const targets = 12;
  const doc = new Document();
  doc.createBuffer('data');
  const positions: number[] = [];
  const normals: number[] = [];
  const indices: number[] = [];
  for (let j = 0; j <= n; j++)
    for (let i = 0; i <= n; i++) {
      positions.push(-1 + (2 * i) / n, 0, -1 + (2 * j) / n);
      normals.push(0, 1, 0);
    }
  for (let j = 0; j < n; j++)
    for (let i = 0; i < n; i++) {
      const a = j * (n + 1) + i;
      const b = a + 1; // +x
      const d = a + n + 1; // +z
      const c = d + 1;
      indices.push(a, d, c, a, c, b); // CCW seen from +Y
    }
  const prim = doc.createPrimitive()
    .setAttribute('POSITION', accessor(doc, 'VEC3', positions))
    .setAttribute('NORMAL', accessor(doc, 'VEC3', normals))
    .setIndices(accessor(doc, 'SCALAR', indices, 'u16'))
    .setMaterial(material(doc, 'plane', [0.85, 0.85, 0.9, 1]));
  const names: string[] = [];
  for (let k = 0; k < targets; k++) {
    const delta = new Array<number>(positions.length).fill(0);
    for (let j = 0; j <= n; j++) delta[(j * (n + 1) + k) * 3 + 1] = 0.1 * (k + 1);
    names.push(`column${k}`);
    prim.addTarget(doc.createPrimitiveTarget(names[k]).setAttribute('POSITION', accessor(doc, 'VEC3', delta)));
  }
  const mesh = doc.createMesh('plane').addPrimitive(prim).setWeights(new Array<number>(targets).fill(0.5)).setExtras({ targetNames: names });
  doc.getRoot().setDefaultScene(doc.createScene('scene').addChild(doc.createNode('plane').setMesh(mesh)));
  return doc;
}
