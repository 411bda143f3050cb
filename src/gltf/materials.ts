// gltf-transform Materials → MaterialDesc, with texture references resolved to entries of
// Asset.images (one per Texture, however many materials share it) and glTF defaults filled in.

import { ImageUtils } from '@gltf-transform/core';
import type { Document, Material, Texture, TextureInfo } from '@gltf-transform/core';
import type { EmissiveStrength, PBRSpecularGlossiness, Transform } from '@gltf-transform/extensions';
import type { AlphaMode, ImageDesc, MaterialDesc, SamplerDesc, TextureRef, Vec2, Vec3, Vec4 } from './asset';

// Extension values are not schema-checked before reading; fall back to defaults when odd.
const num = (v: unknown, fallback: number): number => (typeof v === 'number' && Number.isFinite(v) ? v : fallback);
function vec<T extends number[]>(v: unknown, fallback: T): T {
  const ok = Array.isArray(v) && v.length === fallback.length && v.every((x) => typeof x === 'number' && Number.isFinite(x));
  return (ok ? [...(v as number[])] : [...fallback]) as T;
}

/** What the browser decodes for Patina (KTX2 and the rest are left out, with a warning). */
const DECODABLE = new Set(['image/png', 'image/jpeg', 'image/webp', 'image/avif']);

const LINEAR = 9729;
const LINEAR_MIPMAP_LINEAR = 9987;
const REPEAT = 10497;

export interface ConvertedMaterials {
  materials: MaterialDesc[];
  images: ImageDesc[];
  /** Material object → index into `materials`, for PrimitiveDesc.material. */
  index: Map<Material, number>;
}

export function convertMaterials(doc: Document, warnings: string[]): ConvertedMaterials {
  const root = doc.getRoot();
  const textures = root.listTextures();
  const images: ImageDesc[] = [];
  const imageIndex = new Map<Texture, number | null>();
  const undecodable: string[] = [];
  const highTexCoord = new Set<string>();
  const specGloss: string[] = [];

  const image = (texture: Texture): number | null => {
    if (imageIndex.has(texture)) return imageIndex.get(texture)!;
    const i = textures.indexOf(texture);
    const name = texture.getURI() || texture.getName() || `image ${i}`;
    const bytes = texture.getImage();
    // Sniffed type wins: declared mimeTypes are often wrong ("texture.png" holding a JPEG), the
    // bytes never are. ImageUtils knows PNG and JPEG, and WebP and AVIF once their extensions
    // are registered (read.ts does that before this runs).
    const mimeType = (bytes && ImageUtils.getMimeType(bytes)) || texture.getMimeType() || '';
    let result: number | null = null;
    if (bytes && bytes.length && DECODABLE.has(mimeType)) {
      result = images.length;
      images.push({ name, mimeType, bytes });
    } else undecodable.push(name);
    imageIndex.set(texture, result);
    return result;
  };

  const ref = (texture: Texture | null, info: TextureInfo | null, materialName: string): TextureRef | null => {
    if (!texture || !info) return null;
    const img = image(texture);
    if (img === null) return null;
    const transform = info.getExtension<Transform>('KHR_texture_transform');
    let texCoord = transform?.getTexCoord() ?? info.getTexCoord();
    if (texCoord > 1) {
      highTexCoord.add(materialName);
      texCoord = 0;
    }
    const sampler: SamplerDesc = {
      magFilter: info.getMagFilter() ?? LINEAR,
      minFilter: info.getMinFilter() ?? LINEAR_MIPMAP_LINEAR,
      wrapS: info.getWrapS() ?? REPEAT,
      wrapT: info.getWrapT() ?? REPEAT,
    };
    return {
      image: img,
      texCoord,
      sampler,
      transform: transform
        ? {
            offset: vec<Vec2>(transform.getOffset(), [0, 0]),
            rotation: num(transform.getRotation(), 0),
            scale: vec<Vec2>(transform.getScale(), [1, 1]),
          }
        : null,
    };
  };

  const index = new Map<Material, number>();
  const materials = root.listMaterials().map((m, i): MaterialDesc => {
    index.set(m, i);
    const name = m.getName() || `material ${i}`;
    const desc: MaterialDesc = {
      name,
      baseColorFactor: [...m.getBaseColorFactor()] as Vec4,
      baseColorTexture: ref(m.getBaseColorTexture(), m.getBaseColorTextureInfo(), name),
      metallicFactor: m.getMetallicFactor(),
      roughnessFactor: m.getRoughnessFactor(),
      metallicRoughnessTexture: ref(m.getMetallicRoughnessTexture(), m.getMetallicRoughnessTextureInfo(), name),
      normalTexture: ref(m.getNormalTexture(), m.getNormalTextureInfo(), name),
      normalScale: m.getNormalScale(),
      occlusionTexture: ref(m.getOcclusionTexture(), m.getOcclusionTextureInfo(), name),
      occlusionStrength: m.getOcclusionStrength(),
      emissiveFactor: [...m.getEmissiveFactor()] as Vec3,
      emissiveTexture: ref(m.getEmissiveTexture(), m.getEmissiveTextureInfo(), name),
      emissiveStrength: num(m.getExtension<EmissiveStrength>('KHR_materials_emissive_strength')?.getEmissiveStrength(), 1),
      alphaMode: (['OPAQUE', 'MASK', 'BLEND'].includes(m.getAlphaMode()) ? m.getAlphaMode() : 'OPAQUE') as AlphaMode,
      alphaCutoff: m.getAlphaCutoff(),
      doubleSided: m.getDoubleSided(),
    };
    const sg = m.getExtension<PBRSpecularGlossiness>('KHR_materials_pbrSpecularGlossiness');
    if (sg) {
      // Approximation: diffuse as base colour on a dielectric; glossiness inverts to roughness.
      // Specular colour and the specular-glossiness texture have no metal-rough equivalent.
      specGloss.push(name);
      desc.baseColorFactor = vec<Vec4>(sg.getDiffuseFactor(), [1, 1, 1, 1]);
      desc.baseColorTexture = ref(sg.getDiffuseTexture(), sg.getDiffuseTextureInfo(), name);
      desc.metallicFactor = 0;
      desc.roughnessFactor = 1 - num(sg.getGlossinessFactor(), 1);
      desc.metallicRoughnessTexture = null;
    }
    return desc;
  });

  if (specGloss.length) {
    warnings.push(
      `${nameList(specGloss)} ${specGloss.length === 1 ? 'uses' : 'use'} the retired specular-glossiness workflow (KHR_materials_pbrSpecularGlossiness); shown approximately as metal-roughness.`,
    );
  }
  if (undecodable.length) {
    warnings.push(`${nameList(undecodable, 'Image')} ${undecodable.length === 1 ? 'is' : 'are'} not PNG, JPEG, WebP or AVIF and ${undecodable.length === 1 ? 'was' : 'were'} not used.`);
  }
  if (highTexCoord.size) {
    warnings.push(`${nameList([...highTexCoord])} ${highTexCoord.size === 1 ? 'uses' : 'use'} a third UV set or higher, which Patina does not support; the first UV set was used instead.`);
  }
  return { materials, images, index };
}

/** `Material "a"`, `Materials "a" and "b"`, `Materials "a", "b" and 3 more`. */
export function nameList(names: string[], noun = 'Material'): string {
  const q = names.map((n) => `"${n}"`);
  if (q.length === 1) return `${noun} ${q[0]}`;
  const shown = q.length > 3 ? [...q.slice(0, 2), `${q.length - 2} more`] : q;
  return `${noun}s ${shown.slice(0, -1).join(', ')} and ${shown[shown.length - 1]}`;
}
