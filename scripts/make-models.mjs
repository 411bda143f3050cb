#!/usr/bin/env node
// Generates the built-in demo models as GLB files plus an index.json manifest.
//
//   node scripts/make-models.mjs [--out DIR]      (default DIR: public/models)
//
// Deterministic: the same inputs always give byte-identical files. All geometry is right-handed,
// Y up, counter-clockwise front faces, outward normals; metallic-roughness materials (one per model,
// except the robot's paint and steel and the sphere grid's 49).
import { mkdirSync, writeFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { buildDocument, sceneTriangleCount, toGLB } from './models/gltf.mjs';
import { grid, uvSphere } from './models/primitives.mjs';
import { teapotMesh } from './models/teapot.mjs';
import { vaseMesh } from './models/vase.mjs';
import { staircaseModel } from './models/staircase.mjs';
import { robotModel } from './models/robot.mjs';
import { earringMesh } from './models/earring.mjs';
import { bowlMesh, roundedCubeMesh, sphereGridModel } from './models/shapes.mjs';

const here = dirname(fileURLToPath(import.meta.url));
export const DEFAULT_OUT_DIR = resolve(here, '..', 'public', 'models');

const METAL = [0.9, 0.9, 0.9];

/** Single-mesh, single-node model. */
const single = (id, mesh) => ({ meshes: { [id]: mesh }, root: { name: id, mesh: id } });

/**
 * The models, in manifest order. Each returns { meshes, root } (see models/gltf.mjs).
 * A model with several materials returns them from build() ({ materials, meshMaterials }) instead.
 * @type {{ id: string, label: string, material?: { baseColor: number[], metallic: number, roughness: number, doubleSided?: boolean }, build: () => any }[]}
 */
export const MODELS = [
  {
    id: 'teapot',
    label: 'Utah teapot',
    material: { baseColor: METAL, metallic: 1, roughness: 0.35, doubleSided: true },
    build: () => single('teapot', teapotMesh({ divisions: 12 })),
  },
  {
    id: 'vase',
    label: 'Vase',
    material: { baseColor: [0.8, 0.45, 0.3], metallic: 0, roughness: 0.55 },
    build: () => single('vase', vaseMesh()),
  },
  {
    id: 'staircase',
    label: 'Industrial staircase',
    material: { baseColor: [0.55, 0.56, 0.58], metallic: 0, roughness: 0.6 },
    build: () => staircaseModel(),
  },
  {
    id: 'robot',
    label: 'Robot',
    material: { baseColor: [1, 1, 1], metallic: 0, roughness: 0.45 },
    build: () => robotModel(),
  },
  {
    id: 'earring',
    label: 'Earring',
    material: { baseColor: METAL, metallic: 1, roughness: 0.35 },
    build: () => single('earring', earringMesh()),
  },
  {
    id: 'sphere',
    label: 'Sphere',
    material: { baseColor: [0.8, 0.8, 0.8], metallic: 0, roughness: 0.5 },
    build: () => single('sphere', uvSphere({ radius: 1, segments: 64, rings: 32, tangents: true })),
  },
  {
    id: 'grid',
    label: 'Grid (water)',
    material: { baseColor: [0.1, 0.25, 0.35], metallic: 0, roughness: 0.15 },
    build: () => single('grid', grid({ size: 1, divisions: 128, tangents: true })),
  },
  {
    id: 'rounded-cube',
    label: 'Rounded cube',
    material: { baseColor: [0.8, 0.8, 0.8], metallic: 0, roughness: 0.5 },
    build: () => single('rounded-cube', roundedCubeMesh()),
  },
  {
    id: 'bowl',
    label: 'Bowl',
    material: { baseColor: [0.8, 0.8, 0.8], metallic: 0, roughness: 0.5 },
    build: () => single('bowl', bowlMesh()),
  },
  {
    id: 'sphere-grid',
    label: 'Sphere grid (metallic × roughness)',
    build: () => sphereGridModel(),
  },
];

/**
 * Writes every model and index.json into `outDir`.
 * @param {{ outDir?: string, log?: (msg: string) => void }} [opts]
 * @returns {Promise<{ id: string, label: string, url: string, triangles: number }[]>} the manifest
 */
export async function main({ outDir = DEFAULT_OUT_DIR, log = console.log } = {}) {
  mkdirSync(outDir, { recursive: true });
  const index = [];
  for (const model of MODELS) {
    const { meshes, root, materials, meshMaterials } = model.build();
    const checked = new Set(); // the sphere grid shares one mesh among 49 nodes: check it once
    for (const [key, mesh] of Object.entries(meshes)) {
      if (checked.has(mesh)) continue;
      checked.add(mesh);
      const agree = mesh.windingAgreement();
      if (agree < 0.99) throw new Error(`${model.id}/${key}: winding agrees with normals for only ${(agree * 100).toFixed(1)}%`);
    }
    const doc = buildDocument({
      name: model.id, meshes, root, materials, meshMaterials,
      material: model.material && { name: `${model.id}_material`, ...model.material },
    });
    const glb = await toGLB(doc);
    writeFileSync(join(outDir, `${model.id}.glb`), glb);
    const triangles = sceneTriangleCount(doc);
    index.push({ id: model.id, label: model.label, url: `models/${model.id}.glb`, triangles });
    log(`${model.id}.glb: ${triangles} triangles, ${glb.byteLength} bytes`);
  }
  writeFileSync(join(outDir, 'index.json'), JSON.stringify(index, null, 2) + '\n');
  return index;
}

function parseArgs(argv) {
  const opts = {};
  for (let i = 0; i < argv.length; i++) {
    if (argv[i] === '--out' && argv[i + 1]) opts.outDir = resolve(argv[++i]);
    else if (argv[i].startsWith('--out=')) opts.outDir = resolve(argv[i].slice(6));
    else throw new Error(`unknown argument: ${argv[i]} (usage: make-models.mjs [--out DIR])`);
  }
  return opts;
}

if (process.argv[1] && resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  main(parseArgs(process.argv.slice(2))).catch((err) => {
    console.error(err);
    process.exit(1);
  });
}
