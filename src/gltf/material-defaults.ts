// Cosmetic faults in a material's JSON (an unknown alphaMode, a doubleSided that is not a
// boolean, a factor that is not a finite number or has the wrong length, a texCoord that names
// no UV set) never refuse a file that can be drawn: the field falls back to the glTF 2.0 default
// (§5.19) and the page says so, as materials.ts already does for extension values. Runs on
// copies, before gltf-transform reads them.

import type { MaterialJson } from './gltf-json';
import { nameList } from './materials';

type Valid = (v: unknown) => boolean;
const finite: Valid = (v) => typeof v === 'number' && Number.isFinite(v);
const finiteList =
  (n: number): Valid =>
  (v) =>
    Array.isArray(v) && v.length === n && v.every(finite);

/** Where a field lives in a material, the test it must pass, and its default as the warning shows it. */
type Holder = 'material' | 'pbrMetallicRoughness' | 'normalTexture' | 'occlusionTexture';
const FIELDS: readonly { holder: Holder; field: string; valid: Valid; fallback: string }[] = [
  { holder: 'pbrMetallicRoughness', field: 'baseColorFactor', valid: finiteList(4), fallback: '[1, 1, 1, 1]' },
  { holder: 'pbrMetallicRoughness', field: 'metallicFactor', valid: finite, fallback: '1' },
  { holder: 'pbrMetallicRoughness', field: 'roughnessFactor', valid: finite, fallback: '1' },
  { holder: 'material', field: 'emissiveFactor', valid: finiteList(3), fallback: '[0, 0, 0]' },
  { holder: 'material', field: 'alphaMode', valid: (v) => v === 'OPAQUE' || v === 'MASK' || v === 'BLEND', fallback: 'OPAQUE' },
  { holder: 'material', field: 'alphaCutoff', valid: finite, fallback: '0.5' },
  { holder: 'material', field: 'doubleSided', valid: (v) => typeof v === 'boolean', fallback: 'false' },
  { holder: 'normalTexture', field: 'scale', valid: finite, fallback: '1' },
  { holder: 'occlusionTexture', field: 'strength', valid: finite, fallback: '1' },
];

const isObj = (v: unknown): v is Record<string, unknown> => typeof v === 'object' && v !== null && !Array.isArray(v);

/** Infinity and NaN by name (JSON.stringify would print null); long values cut short. */
function show(v: unknown): string {
  const one = (x: unknown) => (typeof x === 'number' ? String(x) : (JSON.stringify(x) ?? String(x)));
  const text = Array.isArray(v) ? `[${v.map(one).join(',')}]` : one(v);
  return text.length > 40 ? `${text.slice(0, 37)}…` : text;
}

/** Replaces holder[key] by a shallow copy (when it is an object) and returns it. */
function own(holder: Record<string, unknown>, key: string): Record<string, unknown> | null {
  const value = holder[key];
  if (!isObj(value)) return null;
  holder[key] = { ...value };
  return holder[key] as Record<string, unknown>;
}

/** Every texture slot of a material copy, itself copied: the core five and extensions' "*Texture". */
function textureInfos(material: Record<string, unknown>): [string, Record<string, unknown>][] {
  const out: [string, Record<string, unknown>][] = [];
  const collect = (holder: Record<string, unknown> | null, prefix: string) => {
    for (const key of Object.keys(holder ?? {})) {
      const info = /Texture$/.test(key) ? own(holder!, key) : null;
      if (info) out.push([`${prefix}${key}`, info]);
    }
  };
  collect(material, '');
  collect(isObj(material.pbrMetallicRoughness) ? (material.pbrMetallicRoughness as Record<string, unknown>) : null, 'pbrMetallicRoughness.');
  const extensions = own(material, 'extensions');
  for (const name of Object.keys(extensions ?? {})) collect(own(extensions!, name), `${name}.`);
  return out;
}

/**
 * Copies of `materials` with every invalid cosmetic field removed (so the reader applies the
 * default), and one warning per kind of fault naming the materials that have it.
 */
export function withMaterialDefaults(materials: MaterialJson[], warnings: string[]): MaterialJson[] {
  const faults = new Map<string, { names: string[]; value: unknown; fallback: string }>();
  const note = (key: string, name: string, value: unknown, fallback: string) => {
    const entry = faults.get(key) ?? { names: [], value, fallback };
    entry.names.push(name);
    faults.set(key, entry);
  };
  const out = materials.map((m, i) => {
    const name = typeof m.name === 'string' && m.name ? m.name : `material ${i}`;
    const copy = { ...m } as Record<string, unknown>;
    if (copy.pbrMetallicRoughness !== undefined && !isObj(copy.pbrMetallicRoughness)) {
      note('pbrMetallicRoughness', name, copy.pbrMetallicRoughness, 'the glTF defaults');
      delete copy.pbrMetallicRoughness;
    }
    for (const holder of ['pbrMetallicRoughness', 'normalTexture', 'occlusionTexture'] as const) own(copy, holder);
    for (const { holder, field, valid, fallback } of FIELDS) {
      const target = holder === 'material' ? copy : copy[holder];
      if (!isObj(target) || target[field] === undefined || valid(target[field])) continue;
      note(holder === 'material' ? field : `${holder}.${field}`, name, target[field], `the default ${fallback}`);
      delete target[field];
    }
    // A texCoord that is no set number reads the first UV set (as one above 1 does in materials.ts).
    for (const [slot, info] of textureInfos(copy)) {
      if (info.texCoord === undefined || (Number.isInteger(info.texCoord) && (info.texCoord as number) >= 0)) continue;
      note(`${slot}.texCoord`, name, info.texCoord, 'the default 0');
      delete info.texCoord;
    }
    return copy as MaterialJson;
  });
  for (const [field, { names, value, fallback }] of faults) {
    const one = names.length === 1;
    warnings.push(
      `${nameList(names)} ${one ? 'has' : 'have'} an invalid ${field} (${one ? '' : 'e.g. '}${show(value)}); Patina used ${fallback} instead.`,
    );
  }
  return out;
}
