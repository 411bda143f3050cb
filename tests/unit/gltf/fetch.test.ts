// Downloads for URL models: schemes, HTTP and network failures, the size limit.

import { describe, expect, it } from 'vitest';
import { loadAsset, failure, site, sceneFiles } from '../helpers/gltf';

describe('fetching', () => {
  it('reports HTTP errors with FETCH', async () => {
    const { fetch } = site({});
    const err = await failure(loadAsset('https://example.test/nope.glb', { fetch }));
    expect(err.code).toBe('FETCH');
    expect(err.message).toContain('HTTP 404 Not Found');
  });

  it('reports a missing resource of a URL model with MISSING_RESOURCE', async () => {
    const { json } = await sceneFiles();
    const { fetch } = site({ 'https://example.test/m/scene.gltf': JSON.stringify(json) });
    const err = await failure(loadAsset('https://example.test/m/scene.gltf', { fetch }));
    expect(err.code).toBe('MISSING_RESOURCE');
    expect(err.message).toMatch(/scene\.bin|tex\.png/);
    expect(err.message).toContain('HTTP 404');
  });

  it('reports network failures with FETCH', async () => {
    const fetch = (async () => {
      throw new TypeError('Failed to fetch');
    }) as unknown as typeof globalThis.fetch;
    const err = await failure(loadAsset('https://example.test/a.glb', { fetch }));
    expect(err.code).toBe('FETCH');
    expect(err.message).toContain('Failed to fetch');
  });

  it('refuses non-http(s) URLs without fetching', async () => {
    const { fetch, requested } = site({});
    for (const url of ['javascript:alert(1)', 'data:model/gltf+json,{}', 'file:///etc/passwd', 'blob:https://x/y']) {
      const err = await failure(loadAsset(url, { fetch }));
      expect(err.code).toBe('FETCH');
      expect(err.message).toContain('only http(s) and relative URLs');
    }
    expect(requested).toEqual([]);
  });

  it('refuses a download over LIMITS.maxFileBytes from its Content-Length', async () => {
    const fetch = (async () => new Response('x', { headers: { 'content-length': String(600 * 1024 * 1024) } })) as unknown as typeof globalThis.fetch;
    const err = await failure(loadAsset('https://example.test/big.glb', { fetch }));
    expect(err.code).toBe('TOO_LARGE');
    expect(err.message).toContain('512.0 MB');
  });
});
