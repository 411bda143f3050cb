// The heavy half of the loader, imported by load.ts only when a model is opened (so it is not
// part of the page's first paint): the main file's bytes → a CPU-side Asset. Reads the
// document (checks, resources, decoders, gltf-transform), converts materials, flattens the
// scene graph into triangle lists and normalises them.

import { ModelError } from './asset';
import type { Asset } from './asset';
import { flatten } from './flatten';
import { convertMaterials } from './materials';
import { normalise } from './normalise';
import { readDocument } from './read';
import { readRig } from './rig';
import { animatedExtent } from '../anim/extent';
import type { OpenedSource } from './sources';
import type { Progress } from './types';

/** Lets the browser paint the progress bar between heavy synchronous steps. */
const breathe = () => new Promise<void>((resolve) => setTimeout(resolve, 0));

export async function buildAsset(opened: OpenedSource, progress: Progress): Promise<Asset> {
  const name = opened.name;
  const warnings = [...opened.warnings];
  const doc = await readDocument(opened, progress, warnings);

  progress(0.85, 'Building meshes');
  await breathe();
  const { materials, images, index } = convertMaterials(doc, warnings);
  const rigInput = readRig(doc, warnings);
  const { primitives, lines } = flatten(doc, name, index, warnings, rigInput);
  warnMissingUvSets(primitives, materials, warnings);
  const rig = rigInput?.rig ?? null;

  progress(0.95, 'Centring model');
  await breathe();
  const extent = rig ? animatedExtent(rig, primitives, lines) : [];
  const bounds = normalise([...primitives, ...lines], extent);
  if (rig) {
    rig.normalisation = { center: bounds.center, scale: bounds.radius > 0 ? 1 / bounds.radius : 1 };
    // The motion's extreme points in the normalised space too: the floor spans the whole motion.
    const s = rig.normalisation.scale;
    for (const a of extent) for (let i = 0; i < a.length; i++) a[i] = (a[i] - bounds.center[i % 3]) * s;
    rig.extent = extent[0] ?? null;
  }

  let triangles = 0;
  let vertices = 0;
  for (const p of primitives) {
    triangles += p.indices.length / 3;
    vertices += p.positions.length / 3;
  }
  // Zero-area triangles draw nothing: showing them would replace the last model with an
  // empty picture (e.g. accessors without data, which glTF reads as zeros).
  if (!primitives.some(hasVisibleTriangle) && lines.length === 0) {
    throw new ModelError(
      name,
      bounds.radius === 0
        ? `contains no triangles to draw (all ${vertices.toLocaleString('en-US')} vertices are at the same point, so every triangle has zero area; often the file has no data for its positions)`
        : 'contains no triangles to draw (every triangle has zero area)',
      'NO_TRIANGLES',
    );
  }
  progress(1, 'Done');
  for (const l of lines) vertices += l.positions.length / 3;
  return { name, primitives, lines, rig: rig && (rig.clips.length || primitives.some((p) => p.deform)) ? rig : null, materials, images, bounds, triangles, vertices, warnings };
}

/** Whether the primitive has a triangle of non-zero area (positions already normalised to a unit sphere). */
function hasVisibleTriangle(p: Asset['primitives'][number]): boolean {
  const a = p.positions;
  const idx = p.indices;
  for (let t = 0; t + 2 < idx.length; t += 3) {
    const i = idx[t] * 3;
    const j = idx[t + 1] * 3;
    const k = idx[t + 2] * 3;
    const ux = a[j] - a[i], uy = a[j + 1] - a[i + 1], uz = a[j + 2] - a[i + 2];
    const vx = a[k] - a[i], vy = a[k + 1] - a[i + 1], vz = a[k + 2] - a[i + 2];
    const cx = uy * vz - uz * vy, cy = uz * vx - ux * vz, cz = ux * vy - uy * vx;
    if (cx * cx + cy * cy + cz * cz > 1e-18) return true;
  }
  return false;
}

/** A texture on TEXCOORD_1 of a primitive that has no TEXCOORD_1 would sample garbage. */
function warnMissingUvSets(primitives: Asset['primitives'], materials: Asset['materials'], warnings: string[]): void {
  const uses = (m: Asset['materials'][number], set: number) =>
    [m.baseColorTexture, m.metallicRoughnessTexture, m.normalTexture, m.occlusionTexture, m.emissiveTexture].some(
      (t) => t !== null && t.texCoord === set,
    );
  const affected = new Set<string>();
  for (const p of primitives) {
    const m = p.material >= 0 ? materials[p.material] : null;
    if (!m) continue;
    if ((uses(m, 0) && !p.uv0) || (uses(m, 1) && !p.uv1)) affected.add(p.name);
  }
  if (affected.size) {
    const names = [...affected].slice(0, 3).map((n) => `"${n}"`).join(', ');
    warnings.push(
      `${affected.size === 1 ? 'Mesh' : 'Meshes'} ${names}${affected.size > 3 ? ` and ${affected.size - 3} more` : ''} ${affected.size === 1 ? 'has textures but lacks' : 'have textures but lack'} the UV set they need; those textures may look wrong.`,
    );
  }
}
