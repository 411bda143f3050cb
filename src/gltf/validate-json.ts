// Structural checks on the raw glTF JSON, run before gltf-transform sees it. gltf-transform
// trusts its input: a dangling index becomes a TypeError deep inside the reader, an accessor
// past the end of its buffer becomes a RangeError or silently reads garbage, and a node loop
// hangs any traversal. Here every such problem becomes a ModelError that names the object.

import { LIMITS, ModelError } from './asset';
import { declaredExtensions, READABLE } from './extensions';
import { COMPONENT_SIZE, TYPE_SIZE } from './gltf-json';
import type { AccessorJson, BufferViewJson, GltfJson, MeshJson, TextureInfoJson } from './gltf-json';
import { formatBytes } from './file-size';

const SINGULAR: Record<string, string> = {
  buffers: 'buffer',
  bufferViews: 'bufferView',
  accessors: 'accessor',
  images: 'image',
  textures: 'texture',
  samplers: 'sampler',
  materials: 'material',
  meshes: 'mesh',
  nodes: 'node',
  scenes: 'scene',
  skins: 'skin',
  animations: 'animation',
  cameras: 'camera',
};

const isInt = (v: unknown): v is number => typeof v === 'number' && Number.isInteger(v);
const isObj = (v: unknown): v is Record<string, unknown> => typeof v === 'object' && v !== null && !Array.isArray(v);

function quoted(name: unknown): string {
  return typeof name === 'string' && name ? ` "${name}"` : '';
}

/** Parses "2.0" → [2, 0]; null when not a version string. */
function parseVersion(v: unknown): [number, number] | null {
  const m = typeof v === 'string' ? /^(\d+)\.(\d+)$/.exec(v) : null;
  return m ? [Number(m[1]), Number(m[2])] : null;
}

export function checkStructure(file: string, json: GltfJson, warnings: string[]): void {
  const invalid = (msg: string) => new ModelError(file, msg, 'INVALID');

  // Version first: a glTF 1.0 file fails every other check for an unhelpful reason.
  const version = parseVersion(json.asset?.version);
  if (!version) throw invalid(`has no valid asset.version (found ${JSON.stringify(json.asset?.version ?? null)})`);
  if (version[0] !== 2) throw invalid(`is a glTF ${json.asset!.version as string} file; Patina reads glTF 2.0 only`);
  const minVersion = json.asset?.minVersion === undefined ? null : parseVersion(json.asset.minVersion);
  if (minVersion && (minVersion[0] > 2 || minVersion[1] > 0)) {
    throw invalid(`needs glTF ${json.asset!.minVersion as string} features; Patina reads glTF 2.0`);
  }
  if (version[1] > 0) {
    warnings.push(`The file says glTF ${json.asset!.version as string}; it was read as glTF 2.0.`);
  }

  for (const key of ['extensionsUsed', 'extensionsRequired'] as const) {
    const list = json[key];
    if (list !== undefined && (!Array.isArray(list) || list.some((e) => typeof e !== 'string'))) {
      throw invalid(`"${key}" must be a list of extension names`);
    }
  }

  // Every top-level array must be an array of objects.
  const len: Record<string, number> = {};
  for (const key of Object.keys(SINGULAR)) {
    const list = json[key];
    if (list === undefined) {
      len[key] = 0;
      continue;
    }
    if (!Array.isArray(list)) throw invalid(`"${key}" must be an array`);
    list.forEach((item, i) => {
      if (!isObj(item)) throw invalid(`${SINGULAR[key]} ${i} is not an object`);
    });
    len[key] = list.length;
  }

  /** Checks that `value` indexes into json[key]; `what` names the referrer. */
  const ref = (value: unknown, key: string, what: string, required = false): void => {
    if (value === undefined) {
      if (required) throw invalid(`${what} has no ${SINGULAR[key]}`);
      return;
    }
    if (!isInt(value) || value < 0 || value >= len[key]) {
      const have = len[key] === 1 ? `1 ${SINGULAR[key]}` : `${len[key]} ${key}`;
      throw invalid(`${what} refers to ${SINGULAR[key]} ${JSON.stringify(value)}, which does not exist (the file has ${have})`);
    }
  };
  const intField = (value: unknown, what: string, min: number, max = Infinity): void => {
    if (value !== undefined && (!isInt(value) || value < min || value > max)) {
      throw invalid(`${what} is ${JSON.stringify(value)}; it must be a whole number${max === Infinity ? ` ≥ ${min}` : ` from ${min} to ${max}`}`);
    }
  };
  function byteLength(value: unknown, what: string): asserts value is number {
    if (!isInt(value) || value < 1) throw invalid(`${what} has byteLength ${JSON.stringify(value ?? null)}; it must be a whole number ≥ 1`);
  }
  const numbers = (value: unknown, n: number, what: string): void => {
    if (value === undefined) return;
    if (!Array.isArray(value) || value.length !== n || value.some((x) => typeof x !== 'number' || !Number.isFinite(x))) {
      throw invalid(`${what} must be ${n} finite numbers`);
    }
  };
  const used = declaredExtensions(json);
  const componentTypes = new Set([5120, 5121, 5122, 5123, 5125, 5126]);
  if (used.has('KHR_accessor_float64')) componentTypes.add(5130);
  if (used.has('KHR_accessor_float16')) componentTypes.add(5131);

  (json.buffers ?? []).forEach((b, i) => {
    if (b.uri !== undefined && typeof b.uri !== 'string') throw invalid(`buffer ${i} has a uri that is not a string`);
    byteLength(b.byteLength, `buffer ${i}`);
  });

  (json.bufferViews ?? []).forEach((v, i) => {
    const what = `bufferView ${i}`;
    ref(v.buffer, 'buffers', what, true);
    intField(v.byteOffset, `${what} byteOffset`, 0);
    byteLength(v.byteLength, what);
    if (v.byteStride !== undefined && (!isInt(v.byteStride) || v.byteStride < 4 || v.byteStride > 252 || v.byteStride % 4)) {
      throw invalid(`${what} has byteStride ${JSON.stringify(v.byteStride)}; it must be a multiple of 4 from 4 to 252`);
    }
    const meshopt = v.extensions?.EXT_meshopt_compression;
    if (isObj(meshopt)) {
      ref(meshopt.buffer, 'buffers', `${what} (EXT_meshopt_compression)`, true);
      intField(meshopt.byteOffset, `${what} EXT_meshopt_compression byteOffset`, 0);
      intField(meshopt.byteLength, `${what} EXT_meshopt_compression byteLength`, 0);
      if (!isInt(meshopt.count) || meshopt.count < 1 || !isInt(meshopt.byteStride) || meshopt.byteStride < 1) {
        throw invalid(`${what} EXT_meshopt_compression needs a whole-number count and byteStride`);
      }
      if (meshopt.count * meshopt.byteStride > LIMITS.maxFileBytes) {
        throw new ModelError(file, `${what} would decompress to ${formatBytes(meshopt.count * meshopt.byteStride)}; Patina loads files up to ${formatBytes(LIMITS.maxFileBytes)}`, 'TOO_LARGE');
      }
      // The decoder writes count × byteStride bytes; accessors are checked against byteLength.
      if (meshopt.count * meshopt.byteStride < v.byteLength) {
        throw invalid(`${what} decompresses to ${meshopt.count * meshopt.byteStride} bytes but declares ${v.byteLength}`);
      }
    }
  });

  (json.accessors ?? []).forEach((a, i) => {
    const what = `accessor ${i}`;
    ref(a.bufferView, 'bufferViews', what);
    intField(a.byteOffset, `${what} byteOffset`, 0);
    if (!componentTypes.has(a.componentType as number)) {
      throw invalid(`${what} has unknown componentType ${JSON.stringify(a.componentType ?? null)}`);
    }
    if (typeof a.type !== 'string' || !(a.type in TYPE_SIZE)) {
      throw invalid(`${what} has unknown type ${JSON.stringify(a.type ?? null)}`);
    }
    if (!isInt(a.count) || a.count < 1) throw invalid(`${what} has count ${JSON.stringify(a.count ?? null)}; it must be ≥ 1`);
    // Without a bufferView the reader allocates count × element bytes of zeros: cap it like a file.
    const bytes = a.count * TYPE_SIZE[a.type] * (COMPONENT_SIZE[a.componentType as number] ?? 8);
    if (a.bufferView === undefined && bytes > LIMITS.maxFileBytes) {
      throw new ModelError(file, `${what} would need ${formatBytes(bytes)}; Patina loads files up to ${formatBytes(LIMITS.maxFileBytes)}`, 'TOO_LARGE');
    }
    if (a.sparse !== undefined) {
      const s = a.sparse;
      if (!isObj(s) || !isObj(s.indices) || !isObj(s.values)) throw invalid(`${what} has an incomplete sparse section`);
      if (!isInt(s.count) || s.count < 1 || s.count > a.count) {
        throw invalid(`${what} has sparse count ${JSON.stringify(s.count ?? null)}; it must be from 1 to the accessor count ${a.count}`);
      }
      ref(s.indices.bufferView, 'bufferViews', `${what} sparse indices`, true);
      ref(s.values.bufferView, 'bufferViews', `${what} sparse values`, true);
      intField(s.indices.byteOffset, `${what} sparse indices byteOffset`, 0);
      intField(s.values.byteOffset, `${what} sparse values byteOffset`, 0);
      if (![5121, 5123, 5125].includes(s.indices.componentType as number)) {
        throw invalid(`${what} sparse indices must be unsigned byte, short or int`);
      }
    }
  });

  (json.images ?? []).forEach((img, i) => {
    if (img.uri !== undefined && typeof img.uri !== 'string') throw invalid(`image ${i} has a uri that is not a string`);
    ref(img.bufferView, 'bufferViews', `image ${i}`);
    if (img.uri === undefined && img.bufferView === undefined) throw invalid(`image ${i} has neither a uri nor a bufferView`);
  });

  (json.textures ?? []).forEach((t, i) => {
    ref(t.source, 'images', `texture ${i}`);
    ref(t.sampler, 'samplers', `texture ${i}`);
    // EXT_texture_webp and EXT_texture_avif put the image index in an extension.
    for (const [name, ext] of Object.entries(t.extensions ?? {})) {
      if (isObj(ext) && READABLE.has(name)) ref(ext.source, 'images', `texture ${i} (${name})`);
    }
  });

  (json.materials ?? []).forEach((m, i) => {
    const what = `material ${i}${quoted(m.name)}`;
    const info = (ti: TextureInfoJson | undefined, slot: string) => {
      if (ti === undefined) return;
      if (!isObj(ti)) throw invalid(`${what} ${slot} is not an object`);
      ref(ti.index, 'textures', `${what} ${slot}`, true); // texCoord: material-defaults.ts
    };
    // Factors, alphaMode, doubleSided, texCoord are cosmetic: material-defaults.ts falls back and warns.
    const pbr = isObj(m.pbrMetallicRoughness) ? m.pbrMetallicRoughness : {};
    info(pbr.baseColorTexture, 'baseColorTexture');
    info(pbr.metallicRoughnessTexture, 'metallicRoughnessTexture');
    info(m.normalTexture, 'normalTexture');
    info(m.occlusionTexture, 'occlusionTexture');
    info(m.emissiveTexture, 'emissiveTexture');
    // Material extensions name their textures "*Texture"; the ones Patina does not read are
    // never looked at by the reader, so a bad index there cannot hurt.
    for (const [name, ext] of Object.entries(m.extensions ?? {})) {
      if (!isObj(ext) || !READABLE.has(name)) continue;
      for (const [key, value] of Object.entries(ext)) {
        if (/Texture$/.test(key)) info(value as TextureInfoJson, `${name}.${key}`);
      }
    }
  });

  checkMeshes(file, json.meshes ?? [], json.accessors ?? [], ref);

  // Nodes: references, transform arrays, and a strict tree (one parent each, no loops).
  const nodes = json.nodes ?? [];
  const parent = new Array<number>(nodes.length).fill(-1);
  nodes.forEach((n, i) => {
    const what = `node ${i}${quoted(n.name)}`;
    ref(n.mesh, 'meshes', what);
    ref(n.skin, 'skins', what);
    ref(n.camera, 'cameras', what);
    numbers(n.matrix, 16, `${what} matrix`);
    numbers(n.translation, 3, `${what} translation`);
    numbers(n.rotation, 4, `${what} rotation`);
    numbers(n.scale, 3, `${what} scale`);
    if (n.children === undefined) return;
    if (!Array.isArray(n.children)) throw invalid(`${what} children must be an array`);
    for (const c of n.children) {
      ref(c, 'nodes', `${what} children`);
      if (c === i) throw invalid(`${what} lists itself as a child`);
      if (parent[c as number] >= 0) {
        throw invalid(`node ${c} is a child of both node ${parent[c as number]} and node ${i}; a node can have only one parent`);
      }
      parent[c as number] = i;
    }
  });
  const state = new Uint8Array(nodes.length); // 0 unvisited, 1 on current chain, 2 known to reach a root
  for (let i = 0; i < nodes.length; i++) {
    const chain: number[] = [];
    let n = i;
    while (n >= 0 && state[n] === 0) {
      state[n] = 1;
      chain.push(n);
      n = parent[n];
    }
    if (n >= 0 && state[n] === 1) throw invalid(`the node hierarchy has a loop (node ${n} is its own ancestor)`);
    for (const c of chain) state[c] = 2;
  }

  (json.scenes ?? []).forEach((s, i) => {
    if (s.nodes === undefined) return;
    if (!Array.isArray(s.nodes)) throw invalid(`scene ${i} nodes must be an array`);
    for (const n of s.nodes) {
      ref(n, 'nodes', `scene ${i}`);
      if (parent[n as number] >= 0) {
        throw invalid(`scene ${i} lists node ${n} as a root, but it is a child of node ${parent[n as number]}`);
      }
    }
  });
  ref(json.scene, 'scenes', 'the default "scene"');

  (json.skins ?? []).forEach((s, i) => {
    if (!Array.isArray(s.joints) || s.joints.length === 0) throw invalid(`skin ${i} has no joints list`);
    for (const j of s.joints) ref(j, 'nodes', `skin ${i} joints`);
    ref(s.inverseBindMatrices, 'accessors', `skin ${i} inverseBindMatrices`);
    ref(s.skeleton, 'nodes', `skin ${i} skeleton`);
  });

  (json.animations ?? []).forEach((a, i) => {
    const samplers = Array.isArray(a.samplers) ? a.samplers : [];
    samplers.forEach((s, j) => {
      if (!isObj(s)) throw invalid(`animation ${i} sampler ${j} is not an object`);
      ref(s.input, 'accessors', `animation ${i} sampler ${j} input`, true);
      ref(s.output, 'accessors', `animation ${i} sampler ${j} output`, true);
    });
    (Array.isArray(a.channels) ? a.channels : []).forEach((c, j) => {
      if (!isObj(c) || !isObj(c.target)) throw invalid(`animation ${i} channel ${j} has no target`);
      if (!isInt(c.sampler) || c.sampler < 0 || c.sampler >= samplers.length) {
        throw invalid(`animation ${i} channel ${j} refers to sampler ${JSON.stringify(c.sampler ?? null)}, which does not exist`);
      }
      ref(c.target.node, 'nodes', `animation ${i} channel ${j} target`);
    });
  });
}

function checkMeshes(
  file: string,
  meshes: MeshJson[],
  accessors: AccessorJson[],
  ref: (value: unknown, key: string, what: string, required?: boolean) => void,
): void {
  const invalid = (msg: string) => new ModelError(file, msg, 'INVALID');
  // Types the flattener relies on; anything else would be read with the wrong stride.
  const expected: [RegExp, string[]][] = [
    [/^POSITION$/, ['VEC3']],
    [/^NORMAL$/, ['VEC3']],
    [/^TANGENT$/, ['VEC4']],
    [/^TEXCOORD_\d+$/, ['VEC2']],
    [/^COLOR_\d+$/, ['VEC3', 'VEC4']],
  ];
  meshes.forEach((mesh, m) => {
    const meshName = `mesh ${m}${quoted(mesh.name)}`;
    if (!Array.isArray(mesh.primitives) || mesh.primitives.length === 0) throw invalid(`${meshName} has no primitives`);
    mesh.primitives.forEach((p, j) => {
      const what = mesh.primitives!.length > 1 ? `${meshName} primitive ${j}` : meshName;
      if (!isObj(p)) throw invalid(`${what} is not an object`);
      if (p.attributes !== undefined && !isObj(p.attributes)) throw invalid(`${what} attributes must be an object`);
      for (const [semantic, index] of Object.entries(p.attributes ?? {})) {
        ref(index, 'accessors', `${semantic} of ${what}`, true);
        const type = accessors[index as number].type as string;
        const rule = expected.find(([re]) => re.test(semantic));
        if (rule && !rule[1].includes(type)) {
          throw invalid(`${semantic} of ${what} must be ${rule[1].join(' or ')} but accessor ${index} is ${type}`);
        }
      }
      ref(p.indices, 'accessors', `indices of ${what}`);
      if (p.indices !== undefined) {
        const a = accessors[p.indices as number];
        if (a.type !== 'SCALAR' || ![5121, 5123, 5125].includes(a.componentType as number)) {
          throw invalid(`indices of ${what} must be unsigned byte, short or int scalars, but accessor ${p.indices} is ${componentName(a.componentType)} ${a.type as string}`);
        }
      }
      ref(p.material, 'materials', what);
      if (p.mode !== undefined && (!isInt(p.mode) || p.mode < 0 || p.mode > 6)) {
        throw invalid(`${what} has unknown mode ${JSON.stringify(p.mode)}`);
      }
      if (p.targets !== undefined) {
        if (!Array.isArray(p.targets)) throw invalid(`${what} targets must be an array`);
        p.targets.forEach((t, k) => {
          if (!isObj(t)) throw invalid(`${what} morph target ${k} is not an object`);
          for (const [semantic, index] of Object.entries(t)) ref(index, 'accessors', `${semantic} of ${what} morph target ${k}`, true);
        });
      }
      const draco = (p.extensions as Record<string, unknown> | undefined)?.KHR_draco_mesh_compression;
      if (isObj(draco)) {
        ref(draco.bufferView, 'bufferViews', `${what} (KHR_draco_mesh_compression)`, true);
        if (!isObj(draco.attributes)) throw invalid(`${what} KHR_draco_mesh_compression has no attributes map`);
        for (const [semantic, id] of Object.entries(draco.attributes)) {
          // The decoder fills the primitive's accessor of the same semantic; it must exist.
          if (!isInt(id) || p.attributes?.[semantic] === undefined) {
            throw invalid(`${what} KHR_draco_mesh_compression lists ${semantic}, which the primitive does not have`);
          }
        }
      }
    });
  });
}

function componentName(ct: unknown): string {
  const names: Record<number, string> = {
    5120: 'byte',
    5121: 'unsigned byte',
    5122: 'short',
    5123: 'unsigned short',
    5125: 'unsigned int',
    5126: 'float',
    5130: 'double',
    5131: 'half-float',
  };
  return names[ct as number] ?? String(ct);
}

/** Where each accessor is used, for messages like `accessor 3 (POSITION of mesh "Box")`. */
function accessorUses(json: GltfJson): Map<number, string> {
  const uses = new Map<number, string>();
  const add = (i: unknown, what: string) => {
    if (isInt(i) && !uses.has(i)) uses.set(i, what);
  };
  (json.meshes ?? []).forEach((mesh, m) => {
    const name = typeof mesh.name === 'string' && mesh.name ? `mesh "${mesh.name}"` : `mesh ${m}`;
    (mesh.primitives ?? []).forEach((p, j) => {
      const what = (mesh.primitives ?? []).length > 1 ? `${name} primitive ${j}` : name;
      for (const [semantic, index] of Object.entries(p.attributes ?? {})) add(index, `${semantic} of ${what}`);
      add(p.indices, `indices of ${what}`);
    });
  });
  (json.skins ?? []).forEach((s, i) => add(s.inverseBindMatrices, `inverse bind matrices of skin ${i}`));
  (json.animations ?? []).forEach((a, i) =>
    (a.samplers ?? []).forEach((s) => {
      add(s.input, `input of animation ${i}`);
      add(s.output, `output of animation ${i}`);
    }),
  );
  return uses;
}

/**
 * Byte-range checks, once the buffers' real sizes are known. `bufferLengths[i]` is the number
 * of bytes actually available for buffer i, or null when it has no data (GLB placeholder).
 */
export function checkBounds(file: string, json: GltfJson, bufferLengths: (number | null)[], warnings: string[]): void {
  const oob = (msg: string) => new ModelError(file, msg, 'OUT_OF_BOUNDS');
  const buffers = json.buffers ?? [];
  const bufferName = (i: number) => {
    const uri = buffers[i].uri;
    return typeof uri === 'string' && !/^data:/i.test(uri) ? `buffer ${i} (${uri})` : `buffer ${i}`;
  };

  buffers.forEach((b, i) => {
    const actual = bufferLengths[i];
    const declared = b.byteLength as number;
    if (actual === null) return; // placeholder; an error only if a bufferView reads it
    if (actual < declared) {
      throw new ModelError(
        file,
        `${bufferName(i)} should be ${formatBytes(declared)} but has only ${formatBytes(actual)} (truncated, or the wrong file)`,
        'INVALID',
      );
    }
    // GLB pads its BIN chunk to 4 bytes; more than that is unusual but harmless.
    if (actual > declared + 3) {
      warnings.push(`${bufferName(i)} has ${actual - declared} more bytes than its declared byteLength; they were ignored.`);
    }
  });

  const viewLength = (json.bufferViews ?? []).map((v: BufferViewJson, i) => {
    const offset = (v.byteOffset as number | undefined) ?? 0;
    const length = v.byteLength as number;
    const meshopt = v.extensions?.EXT_meshopt_compression as Record<string, unknown> | undefined;
    // A meshopt view's own buffer may be an empty fallback; its data comes from the extension.
    const [buffer, start, size, label] = isObj(meshopt)
      ? [meshopt.buffer as number, (meshopt.byteOffset as number | undefined) ?? 0, meshopt.byteLength as number, ' (compressed data)']
      : [v.buffer as number, offset, length, ''];
    const available = bufferLengths[buffer];
    if (available === null) {
      if (isObj(meshopt)) return length;
      throw new ModelError(file, `bufferView ${i} uses ${bufferName(buffer)}, which has no data (no uri and no GLB BIN chunk)`, 'INVALID');
    }
    // Bytes past the declared byteLength are padding, not data (and available ≥ declared here).
    const limit = buffers[buffer].byteLength as number;
    if (start + size > limit) {
      throw oob(`bufferView ${i}${label} covers bytes ${start}–${start + size} but ${bufferName(buffer)} has ${limit}`);
    }
    return length;
  });

  const uses = accessorUses(json);
  (json.accessors ?? []).forEach((a, i) => {
    const what = `accessor ${i}${uses.has(i) ? ` (${uses.get(i)})` : ''}`;
    const componentSize = COMPONENT_SIZE[a.componentType as number] ?? (a.componentType === 5130 ? 8 : 2);
    const elementSize = componentSize * TYPE_SIZE[a.type as string];
    const count = a.count as number;
    if (a.bufferView !== undefined) {
      const view = (json.bufferViews ?? [])[a.bufferView as number];
      const stride = (view.byteStride as number | undefined) ?? elementSize;
      if (stride < elementSize) {
        throw new ModelError(
          file,
          `${what} has ${elementSize}-byte elements but bufferView ${a.bufferView} has byteStride ${stride}`,
          'INVALID',
        );
      }
      const start = (a.byteOffset as number | undefined) ?? 0;
      const end = start + (count - 1) * stride + elementSize;
      const have = viewLength[a.bufferView as number];
      if (end > have) throw oob(`${what} reads bytes ${start}–${end} but bufferView ${a.bufferView} has ${have}`);
    }
    if (a.sparse) {
      const s = a.sparse;
      const n = s.count as number;
      const idxEnd = ((s.indices!.byteOffset as number | undefined) ?? 0) + n * COMPONENT_SIZE[s.indices!.componentType as number];
      const valEnd = ((s.values!.byteOffset as number | undefined) ?? 0) + n * elementSize;
      const idxHave = viewLength[s.indices!.bufferView as number];
      const valHave = viewLength[s.values!.bufferView as number];
      if (idxEnd > idxHave) throw oob(`${what} sparse indices read bytes up to ${idxEnd} but bufferView ${s.indices!.bufferView} has ${idxHave}`);
      if (valEnd > valHave) throw oob(`${what} sparse values read bytes up to ${valEnd} but bufferView ${s.values!.bufferView} has ${valHave}`);
    }
  });
}
