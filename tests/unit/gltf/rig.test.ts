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
    // The top ring's centre swings from (0, 2) towards −x, below y = 2.
    const cx = top.reduce((s, p) => s + p[0], 0) / top.length;
    const cy = top.reduce((s, p) => s + p[1], 0) / top.length;
    expect(cx).toBeLessThan(-0.5);
    expect(cy).toBeLessThan(1.8);
  });

  it('uses the four largest of every JOINTS_n/WEIGHTS_n set', async () => {
    const doc = skinnedTubeDocument({ joints: 3 });
    const prim = doc.getRoot().listMeshes()[0].listPrimitives()[0];
    const n = prim.getAttribute('POSITION')!.getCount();
    const buffer = doc.getRoot().listBuffers()[0];
    // Set 0: joints 0..3 with weights .4 .1 .1 .1; set 1: joint 2 with .3 (the rest zero).
    const j0 = new Uint8Array(n * 4).map((_, i) => i % 4);
    const w0 = new Float32Array(n * 4).map((_, i) => [0.4, 0.1, 0.1, 0.1][i % 4]);
    const j1 = new Uint8Array(n * 4).map((_, i) => (i % 4 === 0 ? 2 : 0));
    const w1 = new Float32Array(n * 4).map((_, i) => (i % 4 === 0 ? 0.3 : 0));
    prim.setAttribute('JOINTS_0', doc.createAccessor().setType('VEC4').setBuffer(buffer).setArray(j0));
    prim.setAttribute('WEIGHTS_0', doc.createAccessor().setType('VEC4').setBuffer(buffer).setArray(w0));
    prim.setAttribute('JOINTS_1', doc.createAccessor().setType('VEC4').setBuffer(buffer).setArray(j1));
    prim.setAttribute('WEIGHTS_1', doc.createAccessor().setType('VEC4').setBuffer(buffer).setArray(w1));
    const d = (await load(doc)).primitives[0].deform!;
    expect(Array.from(d.joints!.subarray(0, 4))).toEqual([0, 2, 1, 2]);
    const w = Array.from(d.jointWeights!.subarray(0, 4));
    [0.4, 0.3, 0.1, 0.1].forEach((x, i) => expect(w[i]).toBeCloseTo(x / 0.9, 6));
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
