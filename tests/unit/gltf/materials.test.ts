// gltf-transform Materials → MaterialDesc.

import { Document } from '@gltf-transform/core';
import { KHRMaterialsEmissiveStrength, KHRMaterialsPBRSpecularGlossiness, KHRTextureTransform } from '@gltf-transform/extensions';
import { describe, expect, it } from 'vitest';
import { PNG_1x1, cubeDocument, expectClose, io, loadAsset, triangleGltf } from '../helpers/gltf';

describe('materials', () => {
  it('reads KHR_texture_transform, KHR_materials_emissive_strength and sampler settings', async () => {
    const doc = new Document();
    const buf = doc.createBuffer();
    const pos = doc.createAccessor().setType('VEC3').setBuffer(buf).setArray(new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]));
    const texture = doc.createTexture('t').setImage(PNG_1x1).setMimeType('image/png');
    const transform = doc.createExtension(KHRTextureTransform).createTransform().setOffset([0.5, 0.25]).setRotation(0.3).setScale([2, 3]).setTexCoord(1);
    const strength = doc.createExtension(KHRMaterialsEmissiveStrength).createEmissiveStrength().setEmissiveStrength(4);
    const material = doc
      .createMaterial('Glow')
      .setBaseColorTexture(texture)
      .setEmissiveTexture(texture)
      .setEmissiveFactor([1, 0.5, 0])
      .setAlphaMode('MASK')
      .setAlphaCutoff(0.3)
      .setDoubleSided(true)
      .setExtension('KHR_materials_emissive_strength', strength);
    material.getBaseColorTextureInfo()!.setExtension('KHR_texture_transform', transform);
    material.getEmissiveTextureInfo()!.setMagFilter(9728).setMinFilter(9728).setWrapS(33071).setWrapT(33648);
    const prim = doc.createPrimitive().setAttribute('POSITION', pos).setMaterial(material);
    doc.createScene().addChild(doc.createNode().setMesh(doc.createMesh().addPrimitive(prim)));
    const asset = await loadAsset([{ name: 'm.glb', bytes: await io().writeBinary(doc) }]);

    const m = asset.materials[0];
    expect(m.name).toBe('Glow');
    expect(m.emissiveStrength).toBe(4);
    expect(m.emissiveFactor).toEqual([1, 0.5, 0]);
    expect(m.alphaMode).toBe('MASK');
    expect(m.alphaCutoff).toBeCloseTo(0.3, 6);
    expect(m.doubleSided).toBe(true);
    expect(m.baseColorTexture!.texCoord).toBe(1); // from the transform's texCoord override
    expect(m.baseColorTexture!.transform!.offset).toEqual([0.5, 0.25]);
    expect(m.baseColorTexture!.transform!.rotation).toBeCloseTo(0.3, 6);
    expect(m.baseColorTexture!.transform!.scale).toEqual([2, 3]);
    expect(m.baseColorTexture!.sampler).toEqual({ magFilter: 9729, minFilter: 9987, wrapS: 10497, wrapT: 10497 });
    expect(m.emissiveTexture!.transform).toBeNull();
    expect(m.emissiveTexture!.sampler).toEqual({ magFilter: 9728, minFilter: 9728, wrapS: 33071, wrapT: 33648 });
    // One image for the one Texture, however many slots use it.
    expect(asset.images).toHaveLength(1);
    expect(m.emissiveTexture!.image).toBe(0);
    expect(asset.warnings.join(' ')).toMatch(/lacks? the UV set/); // TEXCOORD_1 is used but absent
  });

  it('maps KHR_materials_pbrSpecularGlossiness approximately, with a warning', async () => {
    const doc = cubeDocument();
    const sg = doc.createExtension(KHRMaterialsPBRSpecularGlossiness).createPBRSpecularGlossiness().setDiffuseFactor([0.2, 0.4, 0.6, 1]).setGlossinessFactor(0.25);
    const material = doc.createMaterial('Old').setExtension('KHR_materials_pbrSpecularGlossiness', sg);
    doc.getRoot().listMeshes()[0].listPrimitives()[0].setMaterial(material);
    const asset = await loadAsset([{ name: 'sg.glb', bytes: await io().writeBinary(doc) }]);
    const m = asset.materials[0];
    expectClose([m.baseColorFactor], [[0.2, 0.4, 0.6, 1]]);
    expect(m.metallicFactor).toBe(0);
    expect(m.roughnessFactor).toBeCloseTo(0.75, 6);
    expect(asset.warnings.join(' ')).toContain('specular-glossiness');
  });

  it('uses -1 for primitives without a material', async () => {
    const asset = await loadAsset([triangleGltf().file()]);
    expect(asset.primitives[0].material).toBe(-1);
    expect(asset.materials).toEqual([]);
  });
});

describe('image types', () => {
  /** The triangle with a base-colour texture whose image is `bytes`, declared as `mimeType`. */
  function textured(bytes: Uint8Array, mimeType: string) {
    const g = triangleGltf();
    const uv = g.accessor({ bufferView: g.view(new Float32Array([0, 0, 1, 0, 0, 1])), componentType: 5126, count: 3, type: 'VEC2' });
    g.json.meshes[0].primitives[0].attributes.TEXCOORD_0 = uv;
    g.json.images = [{ bufferView: g.view(bytes), mimeType }];
    g.json.textures = [{ source: 0 }];
    g.json.materials = [{ pbrMetallicRoughness: { baseColorTexture: { index: 0 } } }];
    g.json.meshes[0].primitives[0].material = 0;
    return g.glb();
  }

  it('trusts the bytes over the declared mimeType', async () => {
    const asset = await loadAsset([textured(PNG_1x1, 'image/jpeg')]);
    expect(asset.images.map((i) => i.mimeType)).toEqual(['image/png']);
  });

  it('leaves out images the browser cannot decode for Patina, with a warning', async () => {
    const ktx2 = new Uint8Array([0xab, 0x4b, 0x54, 0x58, 0x20, 0x32, 0x30, 0xbb, 0x0d, 0x0a, 0x1a, 0x0a]);
    const asset = await loadAsset([textured(ktx2, 'image/ktx2')]);
    expect(asset.images).toEqual([]);
    expect(asset.materials[0].baseColorTexture).toBeNull();
    expect(asset.warnings.join(' ')).toContain('is not PNG, JPEG, WebP or AVIF and was not used');
  });
});
