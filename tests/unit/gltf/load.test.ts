// The public entry point: File objects in, { asset, files } out, every failure a ModelError.

import { describe, expect, it, vi } from 'vitest';
import { filesFromFileList, loadModel } from '../../../src/gltf/load';
import { loadAsset, sceneFiles, site, triangleGltf } from '../helpers/gltf';

describe('loadModel', () => {
  it('builds InputFiles from File objects, keeping folder paths', async () => {
    const file = new File([triangleGltf().glb().bytes as BlobPart], 'tri.glb');
    Object.defineProperty(file, 'webkitRelativePath', { value: 'Models/tri.glb' });
    const [input] = await filesFromFileList([file]);
    expect(input.name).toBe('Models/tri.glb');
    expect((await loadAsset([input])).triangles).toBe(1);
  });
});

describe('the files loadModel hands back', () => {
  it('are the bytes it read, with a resolver that answers from its downloads', async () => {
    const { json, resources } = await sceneFiles();
    const { fetch, requested } = site({
      'https://example.test/m/scene.gltf': JSON.stringify(json),
      'https://example.test/m/scene.bin': resources['scene.bin'],
      'https://example.test/shared/tex.png': resources['../shared/tex.png'],
    });
    const { asset, files } = await loadModel('https://example.test/m/scene.gltf', { fetch });
    expect(files.name).toBe(asset.name);
    expect(new TextDecoder().decode(files.bytes)).toBe(JSON.stringify(json));
    expect(Array.from(await files.resolve('scene.bin', 'buffer 0'))).toEqual(Array.from(resources['scene.bin']));
    expect(requested).toHaveLength(3);
  });

  it('are the dropped files themselves', async () => {
    const glb = triangleGltf().glb();
    const { files } = await loadModel([glb]);
    expect(files.bytes).toBe(glb.bytes);
  });
});

describe('the lazily imported reader', () => {
  it('failing to download is a FETCH error naming the file', async () => {
    vi.resetModules();
    vi.doMock('../../../src/gltf/build-asset', () => Promise.reject(new TypeError('Failed to fetch dynamically imported module')));
    try {
      const { loadModel: fresh } = await import('../../../src/gltf/load');
      // A fresh module graph has its own ModelError class, so compare by name.
      const err = await fresh([triangleGltf().glb('tri.glb')]).then(() => null, (e: { name: string; code: string; message: string }) => e);
      expect(err?.name).toBe('ModelError');
      expect(err?.code).toBe('FETCH');
      expect(err?.message).toMatch(/^tri\.glb: could not be read: the glTF reader failed to download \(.+\)$/);
    } finally {
      vi.doUnmock('../../../src/gltf/build-asset');
      vi.resetModules();
    }
  });
});
