// Shared primitive generators: boxes, surfaces of revolution (cylinders, spheres, tori, lathe
// profiles), rounded boxes and flat grids. All return a Mesh with CCW front faces and outward normals.
import { Mesh, v3, xf } from './mesh.mjs';

const TAU = Math.PI * 2;

// Each face: outward normal n and in-face axes u (texture right), v (texture up), with u × v = n.
const BOX_FACES = [
  { n: [1, 0, 0], u: [0, 0, -1], v: [0, 1, 0] },
  { n: [-1, 0, 0], u: [0, 0, 1], v: [0, 1, 0] },
  { n: [0, 1, 0], u: [1, 0, 0], v: [0, 0, -1] },
  { n: [0, -1, 0], u: [1, 0, 0], v: [0, 0, 1] },
  { n: [0, 0, 1], u: [1, 0, 0], v: [0, 1, 0] },
  { n: [0, 0, -1], u: [-1, 0, 0], v: [0, 1, 0] },
];

/**
 * Axis-aligned box with flat per-face normals (24 vertices, 12 triangles).
 * @param {number[]} size [width, height, depth]
 * @param {{ center?: number[], uvScale?: number | null }} [opts]
 *   uvScale null: every face maps to 0..1; a number: UVs are face extents × uvScale (tiling).
 */
export function box(size, { center = [0, 0, 0], uvScale = null } = {}) {
  const m = new Mesh();
  const h = v3.scale(size, 0.5);
  for (const f of BOX_FACES) {
    const ext = (a) => Math.abs(a[0]) * size[0] + Math.abs(a[1]) * size[1] + Math.abs(a[2]) * size[2];
    const su = uvScale == null ? 1 : ext(f.u) * uvScale;
    const sv = uvScale == null ? 1 : ext(f.v) * uvScale;
    const corner = (a, b) => {
      const p = [0, 1, 2].map((k) => center[k] + h[k] * (f.n[k] + a * f.u[k] + b * f.v[k]));
      return m.vertex(p, f.n, [((a + 1) / 2) * su, (1 - (b + 1) / 2) * sv]);
    };
    const i0 = corner(-1, -1), i1 = corner(1, -1), i2 = corner(1, 1), i3 = corner(-1, 1);
    m.quad(i0, i1, i2, i3);
  }
  return m;
}

/**
 * Surface of revolution around +Y. `runs` is a list of smooth profile pieces; each is a list of
 * points [r, y] or [r, y, nr, ny] (explicit 2D normal). Normals are shared inside a run and split
 * between runs (creases). Walk the profile so the solid is on the left: the outward 2D normal is
 * (dy, -dr) for a step (dr, dy). A point is P(φ) = (r sin φ, y, r cos φ), φ = 0 facing +Z.
 * UV: u = φ / 2π (increasing towards +X at the front), v = 1 − arc length / total.
 * @param {number[][][]} runs
 * @param {{ segments?: number, tangents?: boolean }} [opts]
 */
export function revolve(runs, { segments = 48, tangents = false } = {}) {
  const m = new Mesh();
  // Arc length for v.
  let total = 0;
  const runArcs = runs.map((run) => {
    const arcs = [0];
    for (let k = 1; k < run.length; k++) {
      total += Math.hypot(run[k][0] - run[k - 1][0], run[k][1] - run[k - 1][1]);
      arcs.push(total);
    }
    return arcs;
  });
  runs.forEach((run, ri) => {
    const arcs = runArcs[ri];
    const normals2 = run.map((p, k) => {
      if (p.length >= 4) {
        const l = Math.hypot(p[2], p[3]);
        return [p[2] / l, p[3] / l];
      }
      const a = run[Math.max(0, k - 1)], b = run[Math.min(run.length - 1, k + 1)];
      const dr = b[0] - a[0], dy = b[1] - a[1];
      let n = [dy, -dr];
      if (p[0] <= 1e-12) n = [0, Math.sign(-dr) || 1]; // on the axis the normal is the axis
      const l = Math.hypot(n[0], n[1]);
      return [n[0] / l, n[1] / l];
    });
    const rows = run.map((p, k) => {
      const row = [];
      const onAxis = p[0] <= 1e-12;
      const count = onAxis ? segments : segments + 1;
      for (let j = 0; j < count; j++) {
        const u = onAxis ? (j + 0.5) / segments : j / segments;
        const phi = u * TAU;
        const s = Math.sin(phi), c = Math.cos(phi);
        const n2 = normals2[k];
        const pos = [p[0] * s, p[1], p[0] * c];
        const nrm = [n2[0] * s, n2[1], n2[0] * c];
        const v = 1 - (total > 0 ? arcs[k] / total : 0);
        row.push(m.vertex(pos, nrm, [u, v], tangents ? [c, 0, -s, 1] : undefined));
      }
      return { row, onAxis };
    });
    for (let k = 0; k + 1 < rows.length; k++) {
      const A = rows[k], B = rows[k + 1];
      if (A.onAxis && B.onAxis) continue;
      for (let j = 0; j < segments; j++) {
        if (A.onAxis) m.tri(B.row[j], A.row[j], B.row[j + 1]);
        else if (B.onAxis) m.tri(A.row[j], A.row[j + 1], B.row[j]);
        else {
          m.tri(A.row[j], A.row[j + 1], B.row[j]);
          m.tri(B.row[j], A.row[j + 1], B.row[j + 1]);
        }
      }
    }
  });
  return m;
}

/** Closed cylinder (or frustum) along +Y from y = 0 to y = height, with flat caps. */
export function cylinder({ radius = 0.5, radiusTop = radius, height = 1, segments = 32, caps = true } = {}) {
  const runs = [];
  if (caps && radius > 0) runs.push([[0, 0], [radius, 0]]);
  runs.push([[radius, 0], [radiusTop, height]]);
  if (caps && radiusTop > 0) runs.push([[radiusTop, height], [0, height]]);
  return revolve(runs, { segments });
}

/** Right-handed rotation whose local +Y maps to `dir`. */
export function alignY(dir) {
  const y = v3.normalize(dir);
  const helper = Math.abs(y[1]) < 0.9 ? [0, 1, 0] : [1, 0, 0];
  const x = v3.normalize(v3.cross(y, helper));
  const z = v3.cross(x, y);
  return xf.basis(x, y, z);
}

/** Closed cylinder between two points. */
export function cylinderBetween(a, b, { radius = 0.05, segments = 24, caps = true } = {}) {
  const d = v3.sub(b, a);
  const c = cylinder({ radius, height: v3.len(d), segments, caps });
  return c.transformed(xf.mul(xf.translate(a), alignY(d)));
}

/** UV sphere centred at the origin with exact normals, UVs and tangents (optional). */
export function uvSphere({ radius = 1, segments = 64, rings = 32, tangents = false } = {}) {
  const pts = [];
  for (let i = 0; i <= rings; i++) {
    const th = (i / rings) * Math.PI; // from the south pole up
    const s = Math.sin(th), c = -Math.cos(th);
    pts.push([i === 0 || i === rings ? 0 : radius * s, radius * c, s, c]);
  }
  return revolve([pts], { segments, tangents });
}

/** Torus around +Y (ring in the XZ plane), major radius R, tube radius r. */
export function torus({ R = 1, r = 0.25, segments = 64, sides = 24 } = {}) {
  const pts = [];
  for (let k = 0; k <= sides; k++) {
    const a = (k / sides) * TAU;
    pts.push([R + r * Math.cos(a), r * Math.sin(a), Math.cos(a), Math.sin(a)]);
  }
  return revolve([pts], { segments });
}

/**
 * Box with rounded edges and corners (radius `radius`), smooth normals.
 * Built from six subdivided faces whose points are pushed onto the rounded surface.
 */
export function roundedBox(size, { radius = 0.1, bevelSegments = 4, center = [0, 0, 0] } = {}) {
  const h = v3.scale(size, 0.5);
  const r = Math.min(radius, h[0], h[1], h[2]);
  const inner = h.map((x) => x - r);
  // Grid coordinates along an axis of half-extent hk: band [-hk, -inner] subdivided, flat middle, band.
  const axisCoords = (k) => {
    const out = [];
    for (let i = 0; i <= bevelSegments; i++) {
      const ang = (i / bevelSegments) * (Math.PI / 2); // place points evenly in angle on the arc
      out.push(-inner[k] - r * Math.cos(ang));
    }
    for (let i = bevelSegments; i >= 0; i--) {
      const ang = (i / bevelSegments) * (Math.PI / 2);
      out.push(inner[k] + r * Math.cos(ang));
    }
    // Remove the duplicated point where the two bands meet when inner is zero.
    return out.filter((x, i) => i === 0 || Math.abs(x - out[i - 1]) > 1e-9);
  };
  const m = new Mesh();
  for (const f of BOX_FACES) {
    const ku = f.u.findIndex((x) => x !== 0), kv = f.v.findIndex((x) => x !== 0), kn = f.n.findIndex((x) => x !== 0);
    const cu = axisCoords(ku).map((x) => x * f.u[ku]); // ordered along +u
    const cv = axisCoords(kv).map((x) => x * f.v[kv]);
    const idx = [];
    for (let b = 0; b < cv.length; b++) {
      const row = [];
      for (let a = 0; a < cu.length; a++) {
        const p = [0, 0, 0];
        p[ku] = cu[a]; p[kv] = cv[b]; p[kn] = h[kn] * f.n[kn];
        // Project: clamp to the inner box, then push out by r along the offset direction.
        const cl = p.map((x, k) => Math.max(-inner[k], Math.min(inner[k], x)));
        let d = v3.sub(p, cl);
        if (v3.len(d) < 1e-12) d = [...f.n];
        const n = v3.normalize(d);
        const q = v3.add(v3.add(cl, v3.scale(n, r)), center);
        // UVs follow the position across the face, so the flat middle gets most of the texture.
        const uv = [(cu[a] - cu[0]) / (cu[cu.length - 1] - cu[0]), 1 - (cv[b] - cv[0]) / (cv[cv.length - 1] - cv[0])];
        row.push(m.vertex(q, n, uv));
      }
      idx.push(row);
    }
    for (let b = 0; b + 1 < cv.length; b++) {
      for (let a = 0; a + 1 < cu.length; a++) {
        m.quad(idx[b][a], idx[b][a + 1], idx[b + 1][a + 1], idx[b + 1][a]);
      }
    }
  }
  return m.dropDegenerate(1e-14);
}

/** Flat grid in the XZ plane centred at the origin, normals +Y, tangents +X. */
export function grid({ size = 1, divisions = 128, tangents = true } = {}) {
  const m = new Mesh();
  const n = divisions;
  for (let j = 0; j <= n; j++) {
    for (let i = 0; i <= n; i++) {
      const u = i / n, v = j / n;
      m.vertex([(u - 0.5) * size, 0, (v - 0.5) * size], [0, 1, 0], [u, v], tangents ? [1, 0, 0, 1] : undefined);
    }
  }
  const at = (i, j) => j * (n + 1) + i;
  for (let j = 0; j < n; j++) {
    for (let i = 0; i < n; i++) {
      // Seen from +Y, +X is right and +Z is towards the viewer: CCW is (i,j+1) → (i+1,j+1) → (i+1,j) → (i,j).
      m.quad(at(i, j + 1), at(i + 1, j + 1), at(i + 1, j), at(i, j));
    }
  }
  return m;
}

/**
 * Prism: a convex polygon given counter-clockwise in the XY plane, extruded along Z from
 * z0 to z1, with flat per-face normals. UVs are planar, in world units × uvScale.
 * @param {number[][]} poly [[x, y], ...] counter-clockwise
 */
export function extrudePolygon(poly, { z0 = -0.5, z1 = 0.5, uvScale = 1 } = {}) {
  const m = new Mesh();
  const n = poly.length;
  // Front (+Z) cap: polygon as given is CCW seen from +Z. Fan triangulation (convex).
  const front = poly.map(([x, y]) => m.vertex([x, y, z1], [0, 0, 1], [x * uvScale, -y * uvScale]));
  for (let i = 1; i + 1 < n; i++) m.tri(front[0], front[i], front[i + 1]);
  // Back (−Z) cap: reversed order.
  const back = poly.map(([x, y]) => m.vertex([x, y, z0], [0, 0, -1], [-x * uvScale, -y * uvScale]));
  for (let i = 1; i + 1 < n; i++) m.tri(back[0], back[i + 1], back[i]);
  // Sides: edge a→b of a CCW polygon has its outward normal on the right, (dy, −dx).
  let run = 0;
  for (let i = 0; i < n; i++) {
    const a = poly[i], b = poly[(i + 1) % n];
    const len = Math.hypot(b[0] - a[0], b[1] - a[1]);
    if (len < 1e-12) continue;
    const nrm = [(b[1] - a[1]) / len, -(b[0] - a[0]) / len, 0];
    const u0 = run * uvScale, u1 = (run + len) * uvScale;
    const i0 = m.vertex([a[0], a[1], z1], nrm, [u0, 0]);
    const i1 = m.vertex([b[0], b[1], z1], nrm, [u1, 0]);
    const i2 = m.vertex([b[0], b[1], z0], nrm, [u1, (z1 - z0) * uvScale]);
    const i3 = m.vertex([a[0], a[1], z0], nrm, [u0, (z1 - z0) * uvScale]);
    // Seen from outside, with +Z up: a(z1) is top-left… the CCW order is a1, a0, b0, b1.
    m.quad(i0, i3, i2, i1);
    run += len;
  }
  return m;
}
