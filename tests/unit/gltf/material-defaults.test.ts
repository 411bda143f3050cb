// Cosmetic material faults load with the glTF default and a warning; they never refuse a file.

import { describe, expect, it } from 'vitest';
import { withMaterialDefaults } from '../../../src/gltf/material-defaults';
import { enc, loadAsset, triangleGltf } from '../helpers/gltf';

/** The triangle with one material whose JSON is `material` (raw, so it can break the schema). */
async function loadWithMaterial(material: Record<string, unknown>, json = '') {
  const g = triangleGltf();
  g.json.materials = [{ name: 'Odd', ...material }];
  g.json.meshes[0].primitives[0].material = 0;
  const file = g.file();
  // JSON has no Infinity: a number too large for a double (1e999) is how a file gets one.
  const text = new TextDecoder().decode(file.bytes).replace('"__HUGE__"', json);
  return loadAsset([{ name: file.name, bytes: enc(text) }]);
}

describe('withMaterialDefaults', () => {
  it('draws an unknown alphaMode as OPAQUE, with a warning naming the material and the value', async () => {
    const asset = await loadWithMaterial({ alphaMode: 'SHINY' });
    expect(asset.materials[0].alphaMode).toBe('OPAQUE');
    expect(asset.warnings).toContain('Material "Odd" has an invalid alphaMode ("SHINY"); Patina used the default OPAQUE instead.');
  });

  it('reads a doubleSided that is not a boolean as false', async () => {
    const asset = await loadWithMaterial({ doubleSided: 'yes' });
    expect(asset.materials[0].doubleSided).toBe(false);
    expect(asset.warnings.join(' ')).toContain('invalid doubleSided ("yes"); Patina used the default false');
  });

  it('replaces non-finite and mis-sized factors by their defaults', async () => {
    const asset = await loadWithMaterial({ pbrMetallicRoughness: { metallicFactor: '__HUGE__', baseColorFactor: [1, 0, 0] }, emissiveFactor: [1, 1, 1] }, '1e999');
    const m = asset.materials[0];
    expect(m.metallicFactor).toBe(1);
    expect(m.baseColorFactor).toEqual([1, 1, 1, 1]);
    expect(m.emissiveFactor).toEqual([1, 1, 1]); // valid: kept
    expect(asset.warnings).toContain('Material "Odd" has an invalid pbrMetallicRoughness.metallicFactor (Infinity); Patina used the default 1 instead.');
    expect(asset.warnings.join(' ')).toContain('invalid pbrMetallicRoughness.baseColorFactor ([1,0,0]); Patina used the default [1, 1, 1, 1]');
  });

  it('treats a pbrMetallicRoughness that is not an object as absent', async () => {
    const asset = await loadWithMaterial({ pbrMetallicRoughness: 7 });
    expect(asset.materials[0].roughnessFactor).toBe(1);
    expect(asset.warnings.join(' ')).toContain('invalid pbrMetallicRoughness (7); Patina used the glTF defaults instead.');
  });

  it('reads a texCoord that names no UV set as 0, in core slots and extension slots alike', () => {
    const warnings: string[] = [];
    const [m] = withMaterialDefaults(
      [{ name: 'T', normalTexture: { index: 0, texCoord: -1 }, extensions: { KHR_materials_pbrSpecularGlossiness: { diffuseTexture: { index: 0, texCoord: 0.5 } } } } as never],
      warnings,
    );
    expect(m.normalTexture).toEqual({ index: 0 });
    expect(m.extensions).toEqual({ KHR_materials_pbrSpecularGlossiness: { diffuseTexture: { index: 0 } } });
    expect(warnings).toEqual([
      'Material "T" has an invalid normalTexture.texCoord (-1); Patina used the default 0 instead.',
      'Material "T" has an invalid KHR_materials_pbrSpecularGlossiness.diffuseTexture.texCoord (0.5); Patina used the default 0 instead.',
    ]);
  });

  it('gives one warning per kind of fault, naming the materials that have it', () => {
    const warnings: string[] = [];
    withMaterialDefaults([{ name: 'a', alphaMode: 'X' } as never, { alphaMode: 'Y' } as never, { name: 'c' }], warnings);
    expect(warnings).toEqual(['Materials "a" and "material 1" have an invalid alphaMode (e.g. "X"); Patina used the default OPAQUE instead.']);
  });

  it('leaves valid materials and the original JSON untouched', () => {
    const warnings: string[] = [];
    const input = [
      { name: 'ok', alphaMode: 'MASK', alphaCutoff: 0.2, doubleSided: true, normalTexture: { index: 0, scale: 2, texCoord: 1 } },
      { alphaMode: 'BAD', emissiveTexture: { index: 0, texCoord: 'one' } },
    ];
    const out = withMaterialDefaults(input as never, warnings);
    expect(out[0]).toEqual(input[0]);
    expect(out[1]).toEqual({ emissiveTexture: { index: 0 } });
    expect(input[1]).toEqual({ alphaMode: 'BAD', emissiveTexture: { index: 0, texCoord: 'one' } });
    expect(warnings).toHaveLength(2);
  });
});
