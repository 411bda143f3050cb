// Opening a source: choosing the main file among dropped ones, and resolving its resources (dropped files or URLs).

import { Document } from '@gltf-transform/core';
import { describe, expect, it } from 'vitest';
import { chooseMainFile, openSource } from '../../../src/gltf/sources';
import type { InputFile } from '../../../src/gltf/load';
import { PNG_1x1, enc, failure, io, loadAsset, sceneFiles, site, triangleGltf } from '../helpers/gltf';

describe('dropped files', () => {
  async function multiFileDocument() {
    const doc = new Document();
    const buffer = doc.createBuffer().setURI('data/model.bin');
    const pos = doc.createAccessor().setType('VEC3').setBuffer(buffer).setArray(new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]));
    const uv = doc.createAccessor().setType('VEC2').setBuffer(buffer).setArray(new Float32Array([0, 0, 1, 0, 0, 1]));
    const texture = doc.createTexture('base').setImage(PNG_1x1).setMimeType('image/png').setURI('tex/base%20color.png');
    const material = doc.createMaterial('Painted').setBaseColorTexture(texture);
    const prim = doc.createPrimitive().setAttribute('POSITION', pos).setAttribute('TEXCOORD_0', uv).setMaterial(material);
    doc.createScene().addChild(doc.createNode().setMesh(doc.createMesh('M').addPrimitive(prim)));
    const { json, resources } = await io().writeJSON(doc);
    return { json, resources };
  }

  it('picks the shallowest glTF file among dropped files, GLB first on a tie', () => {
    expect(chooseMainFile(['Box/tex.png', 'Box/Box.gltf', 'Box/Box0.bin'])).toBe(1);
    expect(chooseMainFile(['a/b/deep.gltf', 'a/top.gltf'])).toBe(1);
    expect(chooseMainFile(['m.gltf', 'm.glb'])).toBe(1);
    expect(chooseMainFile(['readme.txt'])).toBe(-1);
  });

  it('loads a .gltf with a .bin in a subfolder and an image, from a dropped folder', async () => {
    const { json, resources } = await multiFileDocument();
    const files: InputFile[] = [
      { name: 'Model/scene.gltf', bytes: enc(JSON.stringify(json)) },
      { name: 'Model/data/model.bin', bytes: resources['data/model.bin'] },
      { name: 'Model/tex/base color.png', bytes: resources['tex/base%20color.png'] },
    ];
    const asset = await loadAsset(files);
    expect(asset.name).toBe('scene.gltf');
    expect(asset.images).toHaveLength(1);
    expect(asset.images[0].mimeType).toBe('image/png');
    expect(Array.from(asset.images[0].bytes)).toEqual(Array.from(PNG_1x1));
    expect(asset.materials[0].baseColorTexture?.image).toBe(0);
    expect(asset.primitives[0].material).toBe(0);
    expect(asset.primitives[0].uv0).not.toBeNull();
  });

  it('falls back to matching file names when the folder structure was lost', async () => {
    const { json, resources } = await multiFileDocument();
    const asset = await loadAsset([
      { name: 'model.bin', bytes: resources['data/model.bin'] },
      { name: 'scene.gltf', bytes: enc(JSON.stringify(json)) },
      { name: 'base color.png', bytes: resources['tex/base%20color.png'] },
    ]);
    expect(asset.triangles).toBe(1);
  });

  it('refuses a missing external buffer with MISSING_RESOURCE naming it', async () => {
    const g = triangleGltf();
    const json = { ...g.json, buffers: [{ byteLength: g.bin().length, uri: 'missing.bin' }] };
    const err = await failure(loadAsset([{ name: 'scene.gltf', bytes: enc(JSON.stringify(json)) }]));
    expect(err.code).toBe('MISSING_RESOURCE');
    expect(err.message).toContain('"missing.bin"');
    expect(err.file).toBe('scene.gltf');
  });

  it('warns which file it shows when several models are dropped', async () => {
    const asset = await loadAsset([triangleGltf().file('a/deep.gltf'), triangleGltf().glb('top.glb')]);
    expect(asset.name).toBe('top.glb');
    expect(asset.warnings[0]).toContain('showing top.glb');
  });
});

describe('URLs', () => {
  it('fetches a .gltf and its resources relative to it, reporting progress', async () => {
    const { json, resources } = await sceneFiles();
    const { fetch, requested } = site(
      {
        'https://example.test/models/box/scene.gltf': JSON.stringify(json),
        'https://example.test/models/box/scene.bin': resources['scene.bin'],
        'https://example.test/models/shared/tex.png': resources['../shared/tex.png'],
      },
      { chunk: 16 },
    );
    const steps: [number, string][] = [];
    const asset = await loadAsset('https://example.test/models/box/scene.gltf', { fetch, onProgress: (f, l) => steps.push([f, l]) });
    expect(asset.name).toBe('scene.gltf');
    expect(asset.images).toHaveLength(1);
    expect(requested.sort()).toEqual([
      'https://example.test/models/box/scene.bin',
      'https://example.test/models/box/scene.gltf',
      'https://example.test/models/shared/tex.png',
    ]);
    const fractions = steps.map(([f]) => f);
    expect(fractions.every((f, i) => f >= 0 && f <= 1 && (i === 0 || f >= fractions[i - 1]))).toBe(true);
    expect(fractions.some((f) => f > 0 && f < 0.5)).toBe(true); // streamed download progress
    expect(steps.at(-1)).toEqual([1, 'Done']);
  });

  it('resolves a relative URL against baseUrl', async () => {
    const { fetch, requested } = site({ 'https://host.test/app/models/tri.glb': triangleGltf().glb().bytes });
    const asset = await loadAsset('models/tri.glb', { fetch, baseUrl: 'https://host.test/app/index.html' });
    expect(asset.name).toBe('tri.glb');
    expect(requested).toEqual(['https://host.test/app/models/tri.glb']);
  });
});

describe('reading each resource once', () => {
  it('asks the network once per URI, however often (and however encoded) it is resolved', async () => {
    const { fetch, requested } = site({
      'https://example.test/m.glb': triangleGltf().glb().bytes,
      'https://example.test/a%20b.bin': new Uint8Array([1, 2, 3]),
    });
    const src = await openSource('https://example.test/m.glb', { fetch }, () => undefined);
    const [x, y, z] = await Promise.all([src.resolve('a%20b.bin', 'buffer 0'), src.resolve('a%20b.bin', 'buffer 1'), src.resolve('a b.bin', 'resource')]);
    expect(x).toBe(y);
    expect(x).toBe(z);
    expect(requested).toEqual(['https://example.test/m.glb', 'https://example.test/a%20b.bin']);
  });

  it('remembers a failure too, instead of asking again', async () => {
    const { fetch, requested } = site({ 'https://example.test/m.glb': triangleGltf().glb().bytes });
    const src = await openSource('https://example.test/m.glb', { fetch }, () => undefined);
    for (let i = 0; i < 2; i++) expect((await failure(src.resolve('gone.bin', 'buffer 0'))).code).toBe('MISSING_RESOURCE');
    expect(requested).toEqual(['https://example.test/m.glb', 'https://example.test/gone.bin']);
  });
});
