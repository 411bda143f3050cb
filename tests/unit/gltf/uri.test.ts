// Path, URL and data: URI helpers.

import { afterEach, describe, expect, it, vi } from 'vitest';
import { decodeDataUri, resolveUrl } from '../../../src/gltf/uri';

describe('uri helpers', () => {
  it('decodes base64 and percent-encoded data: URIs and rejects malformed ones', () => {
    expect(Array.from(decodeDataUri('data:application/octet-stream;base64,AAEC/w==')!.bytes)).toEqual([0, 1, 2, 255]);
    expect(Array.from(decodeDataUri('data:application/gltf-buffer,%00%01A')!.bytes)).toEqual([0, 1, 65]);
    expect(decodeDataUri('data:application/octet-stream;base64,@@@@')).toBeNull();
    expect(decodeDataUri('data:nocomma')).toBeNull();
  });

  it('resolves resource URLs like a browser, also against relative bases', () => {
    expect(resolveUrl('https://a.test/m/x/scene.gltf', '../t/img.png')).toBe('https://a.test/m/t/img.png');
    expect(resolveUrl('models/box/scene.gltf', 'scene.bin')).toBe('models/box/scene.bin');
    expect(resolveUrl('models/box/scene.gltf', '../shared/a.png')).toBe('models/shared/a.png');
    expect(resolveUrl('/m/scene.gltf', 'b%20c.bin')).toBe('/m/b%20c.bin');
  });
});

describe('base64 through Uint8Array.fromBase64', () => {
  const holder = Uint8Array as unknown as { fromBase64?: unknown };
  afterEach(() => {
    delete holder.fromBase64;
    vi.resetModules();
  });

  /** uri.ts as loaded on an engine that has fromBase64 (a stand-in that records its calls). */
  async function withNative() {
    const calls: string[] = [];
    holder.fromBase64 = (s: string, o: { alphabet: 'base64' | 'base64url' }) => {
      calls.push(o.alphabet);
      return new Uint8Array(Buffer.from(s, o.alphabet));
    };
    vi.resetModules();
    const { decodeDataUri: decode } = await import('../../../src/gltf/uri');
    return { decode, calls };
  }

  it('uses the engine decoder where there is one, in the alphabet the string uses', async () => {
    const { decode, calls } = await withNative();
    expect(Array.from(decode('data:application/octet-stream;base64,AAEC/w==')!.bytes)).toEqual([0, 1, 2, 255]);
    expect(Array.from(decode('data:application/octet-stream;base64,AAEC_w==')!.bytes)).toEqual([0, 1, 2, 255]);
    expect(calls).toEqual(['base64', 'base64url']);
  });

  it('decodes a string mixing both alphabets itself', async () => {
    const { decode, calls } = await withNative();
    expect(Array.from(decode('data:application/octet-stream;base64,+_8=')!.bytes)).toEqual([251, 255]);
    expect(calls).toEqual([]);
  });
});
