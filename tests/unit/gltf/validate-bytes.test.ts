// Container checks on the raw bytes: GLB structure, JSON text, what is not glTF at all.

import { describe, expect, it } from 'vitest';
import { loadAsset, enc, failure, triangleGltf, site } from '../helpers/gltf';

describe('broken containers', () => {
  const validGlb = () => triangleGltf().glb().bytes;

  it('loads the reference GLB', async () => {
    expect((await loadAsset([{ name: 'ok.glb', bytes: validGlb() }])).triangles).toBe(1);
  });

  it('refuses a wrong GLB magic with BAD_GLB', async () => {
    const bytes = validGlb();
    bytes.set(enc('glTX'), 0);
    const err = await failure(loadAsset([{ name: 'bad.glb', bytes }]));
    expect(err.code).toBe('BAD_GLB');
    expect(err.message).toContain('"glTF"');
  });

  it('refuses a truncated GLB with BAD_GLB', async () => {
    const bytes = validGlb();
    const err = await failure(loadAsset([{ name: 'cut.glb', bytes: bytes.slice(0, bytes.length - 10) }]));
    expect(err.code).toBe('BAD_GLB');
    expect(err.message).toContain('truncated');
  });

  it('refuses GLB version 1 and a BIN chunk before the JSON chunk', async () => {
    const v1 = validGlb();
    new DataView(v1.buffer).setUint32(4, 1, true);
    expect((await failure(loadAsset([{ name: 'v1.glb', bytes: v1 }]))).message).toContain('glTF 1.0');
    const swapped = validGlb();
    new DataView(swapped.buffer).setUint32(16, 0x004e4942, true);
    const err = await failure(loadAsset([{ name: 's.glb', bytes: swapped }]));
    expect(err.code).toBe('BAD_GLB');
    expect(err.message).toContain('first chunk must be JSON');
  });

  it('refuses invalid JSON with BAD_JSON and the position', async () => {
    const err = await failure(loadAsset([{ name: 'x.gltf', bytes: enc('{\n  "asset": {"version": "2.0"},\n  "meshes": [,]\n}') }]));
    expect(err.code).toBe('BAD_JSON');
    expect(err.message).toContain('line 3, column 14');
  });

  it('refuses random bytes with NOT_GLTF', async () => {
    const bytes = new Uint8Array(256).map((_, i) => (i * 97 + 13) % 251);
    expect((await failure(loadAsset([{ name: 'noise.bin', bytes }]))).code).toBe('NOT_GLTF');
    expect((await failure(loadAsset([{ name: 'noise.gltf', bytes }]))).code).toBe('NOT_GLTF');
  });

  it('refuses JSON that is not glTF with NOT_GLTF', async () => {
    const err = await failure(loadAsset([{ name: 'package.gltf', bytes: enc('{"name": "patina"}') }]));
    expect(err.code).toBe('NOT_GLTF');
  });

  it('recognises an HTML error page served instead of a model', async () => {
    const { fetch } = site({ 'https://example.test/m.glb': '<!DOCTYPE html><html><body>Not found</body></html>' });
    const err = await failure(loadAsset('https://example.test/m.glb', { fetch }));
    expect(err.code).toBe('BAD_GLB');
    expect(err.message).toContain('HTML page');
  });
});
