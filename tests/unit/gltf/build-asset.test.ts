// Document → Asset: the last checks before a model replaces the one on screen.

import { describe, expect, it } from 'vitest';
import { failure, loadAsset, RawGltf } from '../helpers/gltf';

describe('buildAsset', () => {
  it('refuses a model whose triangles all have zero area, saying why', async () => {
    const g = new RawGltf();
    const pos = g.positions([1, 1, 1, 1, 1, 1, 1, 1, 1]);
    g.mesh([{ attributes: { POSITION: pos } }]);
    const err = await failure(loadAsset([g.sceneWith({ mesh: 0 }).file('flat.gltf')]));
    expect(err.code).toBe('NO_TRIANGLES');
    expect(err.message).toContain('flat.gltf: contains no triangles to draw (all 3 vertices are at the same point');
  });

  it('warns when a texture needs a UV set the mesh lacks', async () => {
    const g = new RawGltf();
    g.mesh([{ attributes: { POSITION: g.positions([0, 0, 0, 1, 0, 0, 0, 1, 0]) }, material: 0 }], 'Bare');
    g.json.images = [{ uri: 'data:image/png;base64,iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAADUlEQVR42mNk+M9QDwADhgGAWjR9awAAAABJRU5ErkJggg==' }];
    g.json.textures = [{ source: 0 }];
    g.json.materials = [{ pbrMetallicRoughness: { baseColorTexture: { index: 0 } } }];
    const asset = await loadAsset([g.sceneWith({ mesh: 0 }).file()]);
    expect(asset.warnings).toContain('Mesh "Bare" has textures but lacks the UV set they need; those textures may look wrong.');
  });
});
