// Shapes for the placement masks and Figure 10: a rounded cube, a thick-walled bowl with a round
// rim, and LearnOpenGL's 7×7 grid of spheres with one material per sphere.
import { roundedBox, revolve, uvSphere } from './primitives.mjs';

/** Unit cube with rounded edges and corners: smooth fillets, UVs 0..1 per face. */
export function roundedCubeMesh({ radius = 0.18, bevelSegments = 5 } = {}) {
  return roundedBox([1, 1, 1], { radius, bevelSegments });
}

/**
 * Bowl as one smooth surface of revolution: the outer wall (a flat base blending into a quarter
 * ellipse that stands vertical at the rim), a half-round rim, and the inner wall offset inwards
 * by the wall thickness, down to the inner floor. Every join is tangent-continuous, so the whole
 * profile shares normals (no creases); it is closed, so the solid has a positive volume.
 */
export function bowlMesh({ base = 0.3, radius = 1, height = 0.55, wall = 0.06, steps = 28, rimSteps = 12, segments = 56 } = {}) {
  const a = radius - base - wall / 2; // ellipse semi-axis in r, so the rim's centre line ends at radius − wall/2
  const outer = [];
  outer.push([0, 0, 0, -1]);
  for (let k = 1; k <= 6; k++) outer.push([(base * k) / 6, 0, 0, -1]);
  for (let k = 1; k <= steps; k++) {
    const s = (k / steps) * (Math.PI / 2);
    const r = base + a * Math.sin(s), y = height * (1 - Math.cos(s));
    // Outward normal of (a sin s, h(1 − cos s)): (h sin s, −a cos s) rotated… (dy, −dr) ∝ (h sin s, −a cos s).
    const nr = height * Math.sin(s), ny = -a * Math.cos(s);
    const l = Math.hypot(nr, ny);
    outer.push([r, y, nr / l, ny / l]);
  }
  const rimC = [base + a - wall / 2, height];
  const rim = [];
  for (let k = 1; k < rimSteps; k++) {
    const t = (k / rimSteps) * Math.PI;
    rim.push([rimC[0] + (wall / 2) * Math.cos(t), rimC[1] + (wall / 2) * Math.sin(t), Math.cos(t), Math.sin(t)]);
  }
  // Inner wall: the outer wall offset by −wall along its normal, walked back down to the axis.
  const inner = outer.slice().reverse().map(([r, y, nr, ny]) => [Math.max(0, r - wall * nr), y - wall * ny, -nr, -ny]);
  inner[inner.length - 1][0] = 0;
  const run = [...outer, ...rim, ...inner].filter((p, i, all) => i === 0 || Math.hypot(p[0] - all[i - 1][0], p[1] - all[i - 1][1]) > 1e-9);
  return revolve([run], { segments });
}

export const SPHERE_GRID = { rows: 7, columns: 7, spacing: 2.5, albedo: [0.5, 0, 0] };

/**
 * The materials of LearnOpenGL's PBR lighting grid, row-major from the bottom-left: metallic rises
 * with the row (0 at the bottom, 1 at the top), roughness falls with the column (1 at the left,
 * 0.05 at the right; never 0, where a point light's highlight vanishes).
 */
export function sphereGridMaterials() {
  const { rows, columns, albedo } = SPHERE_GRID;
  const out = [];
  for (let r = 0; r < rows; r++) {
    for (let c = 0; c < columns; c++) {
      out.push({
        name: `sphere_r${r}_c${c}`,
        baseColor: albedo,
        metallic: r / (rows - 1),
        roughness: Math.max(0.05, 1 - c / (columns - 1)),
      });
    }
  }
  return out;
}

/** The grid as a model: one sphere mesh shared by 49 nodes, each with its own material. */
export function sphereGridModel() {
  const { rows, columns, spacing } = SPHERE_GRID;
  const sphere = uvSphere({ radius: 1, segments: 40, rings: 20 });
  const mats = sphereGridMaterials();
  const meshes = {}, meshMaterials = {}, materials = {}, children = [];
  mats.forEach((m, i) => {
    const r = Math.floor(i / columns), c = i % columns;
    materials[m.name] = m;
    meshes[m.name] = sphere;
    meshMaterials[m.name] = m.name;
    children.push({ name: m.name, mesh: m.name, translation: [(c - (columns - 1) / 2) * spacing, (r - (rows - 1) / 2) * spacing, 0] });
  });
  return { meshes, meshMaterials, materials, root: { name: 'sphere-grid', children } };
}
