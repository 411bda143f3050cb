// Generating one UV atlas for a set of meshes with xatlas (issue 12). Environment-free: it drives an
// xatlasjs `Api` object, which is the real thing in Node (tests) and a comlink proxy of the one in
// the xatlas worker in the browser (index.ts), so every call is awaited.
//
// xatlas (Jonathan Young, MIT; a fork of thekla_atlas, Castaño 2010) segments the meshes into charts,
// flattens each (LSCM, Lévy et al. 2002) and packs them; its output UVs are normalised to the atlas
// size, v growing with the texel row, which is glTF's orientation (v = 0 at the image's first row).

import { joinPieces, MAX_PIECE_TRIANGLES, splitIntoPieces, type AtlasInputMesh, type AtlasOutputMesh, type PieceResult } from './chunks';

type Awaitable<T> = T | Promise<T>;

export interface XatlasSize {
  width: number;
  height: number;
  atlasCount: number;
  texelsPerUnit: number;
}

export interface XatlasMeshOut {
  index: ArrayLike<number>;
  oldIndexes: ArrayLike<number>;
  vertex: { coords1: ArrayLike<number> };
}

/** The part of xatlasjs' `Api` (dist/node/api.mjs; the same class runs in its worker) this module uses. */
export interface XatlasApi {
  createAtlas(): Awaitable<void>;
  addMesh(indexes: Uint16Array, vertices: Float32Array, normals: Float32Array | null, coords: null, meshObj: number,
    useNormals: boolean, useCoords: boolean, scale: number): Awaitable<{ meshId: number } | null>;
  generateAtlas(chartOptions: object, packOptions: object, returnMeshes: boolean): Awaitable<unknown>;
  getAtlas(): Awaitable<XatlasSize & { meshes: XatlasMeshOut[] }>;
  destroyAtlas(): Awaitable<void>;
  xatlas: { packCharts(packOptions: object): Awaitable<void>; getAtlas(): Awaitable<XatlasSize> };
}

export interface AtlasOptions {
  /** Atlas size in texels (the bake's texture size): width and height come out at most this. */
  resolution: number;
  /** Texels between charts at that size (room for the bake's edge dilation). */
  padding: number;
  /** Triangles per xatlas mesh (at most, and by default, MAX_PIECE_TRIANGLES); smaller only to test the splitting. */
  maxPieceTriangles?: number;
}

export interface AtlasResult {
  /** The atlas' size in texels; UVs span [0,1] over it (aspect may differ from 1: bake it into any texture). */
  width: number;
  height: number;
  meshes: AtlasOutputMesh[];
}

/**
 * xatlas' progress categories (xatlas.h ProgressCategory: AddMesh, ComputeCharts, PackCharts,
 * BuildOutputMeshes; computing charts includes flattening them), with their share of the whole job
 * (measured: charts take ~95 % of a 100k-triangle sphere's time).
 */
export const ATLAS_STAGES: readonly { label: string; weight: number }[] = [
  { label: 'Adding meshes', weight: 0.02 },
  { label: 'Finding charts', weight: 0.9 },
  { label: 'Packing charts', weight: 0.06 },
  { label: 'Building meshes', weight: 0.02 },
];

/** Repacks allowed when xatlas' own texel-density estimate misses the resolution. */
const MAX_REPACKS = 8;

/** Turns xatlas' (category, percent) callbacks into one monotonic fraction of the whole job. */
export function atlasProgress(onProgress: (fraction: number, label: string) => void): (category: number, percent: number) => void {
  let last = 0;
  return (category, percent) => {
    const stage = ATLAS_STAGES[category];
    if (!stage) return;
    const before = ATLAS_STAGES.slice(0, category).reduce((s, x) => s + x.weight, 0);
    last = Math.max(last, Math.min(1, before + (stage.weight * Math.min(100, Math.max(0, percent))) / 100));
    onProgress(last, stage.label);
  };
}

export async function runAtlas(api: XatlasApi, meshes: readonly AtlasInputMesh[], opts: AtlasOptions, aborted: () => boolean = () => false): Promise<AtlasResult> {
  if (!(opts.resolution >= 16)) throw new RangeError(`resolution must be at least 16 texels, got ${opts.resolution}`);
  if (!(opts.padding >= 0)) throw new RangeError(`padding must be 0 or more texels, got ${opts.padding}`);
  const pieceSize = Math.min(MAX_PIECE_TRIANGLES, opts.maxPieceTriangles ?? MAX_PIECE_TRIANGLES);
  const pieces = splitIntoPieces(meshes, pieceSize).filter((p) => p.indices.length > 0);
  if (pieces.length === 0) throw new RangeError('generateAtlas: no triangles');
  const check = (): void => {
    if (aborted()) throw new DOMException('UV atlas generation was aborted', 'AbortError');
  };
  await api.createAtlas();
  try {
    for (let i = 0; i < pieces.length; i++) {
      check();
      const p = pieces[i];
      const added = await api.addMesh(p.indices, p.positions, p.normals, null, i, p.normals !== null, false, 1);
      if (!added) throw new Error(`xatlas refused mesh ${p.mesh} (piece ${i})`);
    }
    check();
    const pack = { padding: Math.round(opts.padding), resolution: Math.round(opts.resolution), bilinear: true, blockAlign: false };
    await api.generateAtlas({}, pack, false);
    let size = await api.xatlas.getAtlas();
    // xatlas estimates the texel density from the resolution and may miss: more than one atlas
    // (charts would overlap in UV space) or one larger than asked. Repack at a scaled density.
    for (let k = 0; k < MAX_REPACKS && !fits(size, opts.resolution); k++) {
      check();
      const shrink = size.atlasCount > 1 ? 0.7 : (0.98 * opts.resolution) / Math.max(size.width, size.height);
      await api.xatlas.packCharts({ ...DEFAULT_PACK, ...pack, resolution: 0, texelsPerUnit: size.texelsPerUnit * shrink });
      size = await api.xatlas.getAtlas();
    }
    if (!fits(size, opts.resolution)) throw new Error(`xatlas could not pack the charts into one ${opts.resolution}² atlas`);
    check();
    const atlas = await api.getAtlas();
    const results: PieceResult[] = atlas.meshes.map((m) => ({ xref: m.oldIndexes, indices: m.index, uvs: m.vertex.coords1 }));
    return { width: size.width, height: size.height, meshes: joinPieces(meshes.length, pieces, results) };
  } finally {
    // Not awaited when aborted: the browser has terminated the worker, whose replies never come.
    if (aborted()) void Promise.resolve(api.destroyAtlas()).catch(() => undefined);
    else await api.destroyAtlas();
  }
}

function fits(size: XatlasSize, resolution: number): boolean {
  return size.atlasCount === 1 && size.width <= resolution && size.height <= resolution;
}

/** xatlas' PackOptions defaults (what xatlasjs' defaultPackOptions returns); packCharts takes the whole struct. */
const DEFAULT_PACK = {
  bilinear: true, blockAlign: false, bruteForce: false, createImage: false, maxChartSize: 0, padding: 0, resolution: 0,
  rotateCharts: true, rotateChartsToAxis: true, texelsPerUnit: 0,
};
