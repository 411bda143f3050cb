// The validator's report: it checks exactly the files the loader read, downloading nothing a
// second time, and its findings become a few sentences.

import { describe, expect, it } from 'vitest';
import { loadModel } from '../../../src/gltf/load';
import { summarise, validatorWarnings } from '../../../src/gltf/validator-report';
import { sceneFiles, site } from '../helpers/gltf';

const BASE = 'https://example.test/models/box/';

async function servedScene() {
  const { json, resources } = await sceneFiles();
  return site({
    [`${BASE}scene.gltf`]: JSON.stringify(json),
    [`${BASE}scene.bin`]: resources['scene.bin'],
    'https://example.test/models/shared/tex.png': resources['../shared/tex.png'],
  });
}

describe('validatorWarnings', () => {
  it('validates a URL model and its resources without downloading anything twice', async () => {
    const { fetch, requested } = await servedScene();
    const { files } = await loadModel(`${BASE}scene.gltf`, { fetch });
    expect(requested).toHaveLength(3);
    const asked: string[] = [];
    const counted = { ...files, resolve: (uri: string, what: string) => (asked.push(uri), files.resolve(uri, what)) };
    const found = await validatorWarnings(counted);
    // The validator did read both resources (through the loader's resolver) …
    expect(asked.sort()).toEqual(['../shared/tex.png', 'scene.bin']);
    expect(found.join(' ')).not.toMatch(/IO_ERROR/);
    // … and the network saw each file once.
    expect([...requested].sort()).toEqual([`${BASE}scene.bin`, `${BASE}scene.gltf`, 'https://example.test/models/shared/tex.png']);
  });

  it('reports what the loader let through, e.g. an unknown alphaMode drawn as OPAQUE', async () => {
    const { json, resources } = await sceneFiles();
    (json.materials![0] as Record<string, unknown>).alphaMode = 'SHINY';
    const { fetch } = site({
      [`${BASE}scene.gltf`]: JSON.stringify(json),
      [`${BASE}scene.bin`]: resources['scene.bin'],
      'https://example.test/models/shared/tex.png': resources['../shared/tex.png'],
    });
    const { asset, files } = await loadModel(`${BASE}scene.gltf`, { fetch });
    expect(asset.materials[0].alphaMode).toBe('OPAQUE');
    const found = await validatorWarnings(files);
    expect(found[0]).toMatch(/^validator: 1 error /);
    expect(found.join(' ')).toMatch(/VALUE_NOT_IN_LIST at \/materials\/0\/alphaMode: /);
  });
});

describe('summarise', () => {
  const issue = (code: string, severity: number, pointer?: string) => ({ code, message: `about ${code}`, severity, pointer });

  it('leaves out information and hints, and says nothing for a clean report', () => {
    expect(summarise({ issues: { numErrors: 0, numWarnings: 0, messages: [issue('UNUSED_OBJECT', 2)] } })).toEqual([]);
  });

  it('puts errors first, one sentence per code, counting repeats', () => {
    const out = summarise({
      issues: { numErrors: 2, numWarnings: 1, messages: [issue('W1', 1, '/a'), issue('E1', 0, '/b'), issue('E1', 0, '/c')] },
    });
    expect(out).toEqual(['validator: 2 errors and 1 warning — E1 at /b: about E1 (+1 more)', 'validator: W1 at /a: about W1']);
  });
});
