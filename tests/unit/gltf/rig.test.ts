import { describe, expect, it } from 'vitest';
import { NodeIO, type Document } from '@gltf-transform/core';
import { loadAsset, worldPositions } from '../helpers/gltf';
import { animatedBoxDocument, morphCubeDocument, skinnedTubeDocument } from '../../e2e/anim-fixtures';
import { cubeDocument } from '../../e2e/fixtures';

const load = async (doc: Document, name = 'model.glb') => loadAsset([{ name, bytes: await new NodeIO().writeBinary(doc) }]);
const dropAnimations = (doc: Document) => {
  for (const a of doc.getRoot().listAnimations()) a.dispose();
  return doc;
};

describe('what moves: the rig and the deformation data', () => {
  it('a file without animations or skins has no rig and no deformation data', async () => {
    const asset = await load(cubeDocument(1));
    expect(asset.rig).toBeNull();
    expect(asset.primitives[0].deform).toBeUndefined();
  });

  it('reads the clips, and keeps mesh-local data only for what an animation moves', async () => {
    const doc = animatedBoxDocument('LINEAR');
    // A second, still mesh beside the animated cube.
    doc.getRoot().listScenes()[0].addChild(doc.createNode('still').setMesh(doc.getRoot().listMeshes()[0]).setTranslation([0, -3, 0]));
    const asset = await load(doc);
    expect(asset.rig!.clips.map((c) => [c.name, c.duration, c.channels.map((ch) => ch.path)])).toEqual([
      ['spin-and-slide', 2, ['rotation', 'translation']],
      ['bounce', 1, ['translation']],
    ]);
    expect(asset.primitives.map((p) => !!p.deform)).toEqual([true, false]);
    expect(asset.rig!.normalisation.scale).toBeCloseTo(1 / asset.bounds.radius, 12);
  });

  it('the bounds hold the whole animation, not only the rest pose', async () => {
    const moving = await load(animatedBoxDocument('LINEAR'));
    const still = await load(dropAnimations(animatedBoxDocument('LINEAR')));
    // The cube slides from x = 0 to x = 1: the centre moves half way, the sphere grows.
    expect(still.bounds.center[0]).toBeCloseTo(0, 6);
    expect(moving.bounds.center[0]).toBeGreaterThan(0.45);
    expect(moving.bounds.radius).toBeGreaterThan(still.bounds.radius + 0.3);
  });

  it('a skinned mesh keeps its joints and weights (four, renormalised) and is baked in its rest pose', async () => {
    const asset = await load(skinnedTubeDocument());
    const d = asset.primitives[0].deform!;
    expect(d.skin).toBe(0);
    expect(asset.rig!.skins[0].joints).toEqual([1, 2, 3]);
    for (let v = 0; v < d.jointWeights!.length / 4; v++) {
      const w = d.jointWeights!.subarray(v * 4, v * 4 + 4);
      expect(w[0] + w[1] + w[2] + w[3]).toBeCloseTo(1, 6);
    }
    // At the bind pose the skinned positions are the file's.
    const top = worldPositions(asset, asset.primitives[0]).slice(16 * 25);
    for (const p of top) expect(p[1]).toBeCloseTo(2, 5);
  });

  it('a skin whose joints rest away from the bind pose is drawn as the joints place it', async () => {
    const doc = dropAnimations(skinnedTubeDocument());
    // The top joint turned 90° about z in the file itself (no animation): the tube is bent at rest.
    doc.getRoot().listNodes()[3].setRotation([0, 0, Math.SQRT1_2, Math.SQRT1_2]);
    const asset = await load(doc);
    expect(asset.primitives[0].deform).toBeUndefined(); // nothing animates: baked once
    const top = worldPositions(asset, asset.primitives[0]).slice(16 * 25);
    // The top ring (2/3 above the top joint at y = 4/3) swings about that joint to (−2/3, 4/3):
    // world · inverseBind. The other order, inverseBind · world, would put it at (−2, 0).
    const cx = top.reduce((s, p) => s + p[0], 0) / top.length;
    const cy = top.reduce((s, p) => s + p[1], 0) / top.length;
    expect(cx).toBeCloseTo(-2 / 3, 4);
    expect(cy).toBeCloseTo(4 / 3, 4);
  });

  it("a skinned mesh ignores its own node's transform (glTF 2.0 §3.7.3)", async () => {
    const plain = await load(skinnedTubeDocument());
    const doc = skinnedTubeDocument();
    doc.getRoot().listNodes()[0].setTranslation([5, 0, 0]).setScale([3, 3, 3]);
    const moved = await load(doc);
    expect(worldPositions(moved, moved.primitives[0])[100]).toEqual(worldPositions(plain, plain.primitives[0])[100].map((v) => expect.closeTo(v, 5)));
  });

  it('uses the four largest of every JOINTS_n/WEIGHTS_n set', async () => {
    const doc = skinnedTubeDocument({ joints: 5 });
    const prim = doc.getRoot().listMeshes()[0].listPrimitives()[0];
    const n = prim.getAttribute('POSITION')!.getCount();
    const buffer = doc.getRoot().listBuffers()[0];
    // Set 0: joints 0..3 with weights .4 .1 .1 .05; set 1: joint 4 with .3 (the rest zero): the
    // 0.05 of joint 3 is the one dropped, and the four left are renormalised.
    const j0 = new Uint8Array(n * 4).map((_, i) => i % 4);
    const w0 = new Float32Array(n * 4).map((_, i) => [0.4, 0.1, 0.1, 0.05][i % 4]);
    const j1 = new Uint8Array(n * 4).map((_, i) => (i % 4 === 0 ? 4 : 0));
    const w1 = new Float32Array(n * 4).map((_, i) => (i % 4 === 0 ? 0.3 : 0));
    prim.setAttribute('JOINTS_0', doc.createAccessor().setType('VEC4').setBuffer(buffer).setArray(j0));
    prim.setAttribute('WEIGHTS_0', doc.createAccessor().setType('VEC4').setBuffer(buffer).setArray(w0));
    prim.setAttribute('JOINTS_1', doc.createAccessor().setType('VEC4').setBuffer(buffer).setArray(j1));
    prim.setAttribute('WEIGHTS_1', doc.createAccessor().setType('VEC4').setBuffer(buffer).setArray(w1));
    const d = (await load(doc)).primitives[0].deform!;
    expect(Array.from(d.joints!.subarray(0, 4))).toEqual([0, 4, 1, 2]);
    const w = Array.from(d.jointWeights!.subarray(0, 4));
    [0.4, 0.3, 0.1, 0.1].forEach((x, i) => expect(w[i]).toBeCloseTo(x / 0.9, 6));
  });

  it('a mesh an animation grows from scale 0 rests at the first key where it has a size', async () => {
    for (const rest of [[0, 0, 0], [1, 0, 1]]) {
      const doc = dropAnimations(cubeDocument(1));
      const node = doc.getRoot().listNodes()[0].setScale(rest as [number, number, number]);
      const buffer = doc.getRoot().listBuffers()[0];
      const input = doc.createAccessor().setType('SCALAR').setBuffer(buffer).setArray(new Float32Array([0, 0.5, 1]));
      const output = doc.createAccessor().setType('VEC3').setBuffer(buffer).setArray(new Float32Array([...rest, 1, 1, 1, 2, 2, 2]));
      const sampler = doc.createAnimationSampler().setInput(input).setOutput(output);
      doc.createAnimation('grow').addSampler(sampler).addChannel(doc.createAnimationChannel().setTargetNode(node).setTargetPath('scale').setSampler(sampler));
      const asset = await load(doc);
      expect(asset.rig!.rest).toEqual({ clip: 0, time: 0.5 });
      expect(asset.warnings.some((w) => w.includes('rest pose'))).toBe(true);
      // The rest pose is the unit cube (scale 1 at t = 0.5): its height spans 1 model unit.
      const ys = worldPositions(asset, asset.primitives[0]).map((p) => p[1]);
      expect(Math.max(...ys) - Math.min(...ys)).toBeCloseTo(1, 5);
      // And the bounds hold scale 2 at t = 1.
      expect(asset.bounds.radius).toBeCloseTo(Math.sqrt(3), 3);
    }
  });

  it('the bounds catch a short jump in a long clip (every key time is sampled)', async () => {
    const doc = dropAnimations(cubeDocument(1));
    const node = doc.getRoot().listNodes()[0];
    const buffer = doc.getRoot().listBuffers()[0];
    const input = doc.createAccessor().setType('SCALAR').setBuffer(buffer).setArray(new Float32Array([0, 3, 3.1, 10]));
    // Up by 3 from t = 3 to 3.1 only: 17 evenly spaced samples (every 0.625 s) would miss it.
    const output = doc.createAccessor().setType('VEC3').setBuffer(buffer).setArray(new Float32Array([0, 0, 0, 0, 3, 0, 0, 0, 0, 0, 0, 0]));
    const sampler = doc.createAnimationSampler().setInput(input).setOutput(output).setInterpolation('STEP');
    doc.createAnimation('jump').addSampler(sampler).addChannel(doc.createAnimationChannel().setTargetNode(node).setTargetPath('translation').setSampler(sampler));
    const asset = await load(doc);
    // From y = −0.5 (rest) to 3.5 (the jump): the box's centre is at 1.5.
    expect(asset.bounds.center[1]).toBeCloseTo(1.5, 3);
  });

  it('a morph-animated mesh keeps its targets and default weights', async () => {
    const asset = await load(morphCubeDocument());
    const d = asset.primitives[0].deform!;
    expect(d.targets).toHaveLength(2);
    expect(d.targets[0].positions).not.toBeNull();
    expect(d.targets[1].normals).not.toBeNull();
    expect(d.weights).toEqual([0, 0]);
  });
});
