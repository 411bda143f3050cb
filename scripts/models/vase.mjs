// Vase: a baluster profile revolved around +Y, with a wall thickness, a rounded lip, an inside wall
// and a closed bottom (inside floor and outside foot), so the surface is watertight.
import { revolve } from './primitives.mjs';

/** Centripetal-free uniform Catmull-Rom through 2D points, `samples` points per span. */
function catmullRom(points, samples) {
  const out = [];
  const P = [points[0], ...points, points[points.length - 1]];
  for (let i = 1; i + 2 < P.length; i++) {
    const [p0, p1, p2, p3] = [P[i - 1], P[i], P[i + 1], P[i + 2]];
    for (let s = 0; s < samples; s++) {
      const t = s / samples, t2 = t * t, t3 = t2 * t;
      out.push([0, 1].map((k) => 0.5 * (2 * p1[k] + (-p0[k] + p2[k]) * t
        + (2 * p0[k] - 5 * p1[k] + 4 * p2[k] - p3[k]) * t2 + (-p0[k] + 3 * p1[k] - 3 * p2[k] + p3[k]) * t3)));
    }
  }
  out.push(points[points.length - 1]);
  return out;
}

/** Unit outward normals (dy, −dr) of a polyline walked with the solid on its left. */
function polyNormals(pts) {
  return pts.map((_, k) => {
    const a = pts[Math.max(0, k - 1)], b = pts[Math.min(pts.length - 1, k + 1)];
    const dr = b[0] - a[0], dy = b[1] - a[1], l = Math.hypot(dr, dy);
    return [dy / l, -dr / l];
  });
}

export function vaseMesh({ segments = 64 } = {}) {
  const thickness = 0.035;
  const floorY = 0.08; // inside floor height
  // Outer wall, bottom to top: foot, belly, neck, flared mouth (units: about 2 tall).
  const outer = catmullRom([
    [0.3, 0.0], [0.34, 0.06], [0.5, 0.3], [0.62, 0.7], [0.55, 1.1], [0.36, 1.42],
    [0.25, 1.66], [0.27, 1.86], [0.36, 2.0],
  ], 8);
  const nOut = polyNormals(outer);
  // Lip: half circle over the top, joining the outer wall to its inward offset.
  const top = outer[outer.length - 1], nTop = nOut[nOut.length - 1];
  const tTop = [-nTop[1], nTop[0]]; // tangent pointing up along the outer wall
  const c = [top[0] - nTop[0] * thickness / 2, top[1] - nTop[1] * thickness / 2];
  const lip = [];
  const lipSteps = 10;
  for (let i = 1; i < lipSteps; i++) {
    const a = (i / lipSteps) * Math.PI;
    const d = [Math.cos(a) * nTop[0] + Math.sin(a) * tTop[0], Math.cos(a) * nTop[1] + Math.sin(a) * tTop[1]];
    lip.push([c[0] + d[0] * thickness / 2, c[1] + d[1] * thickness / 2, d[0], d[1]]);
  }
  // Inside wall: the outer wall offset inwards, walked top to bottom, clipped at the floor.
  const inner = [];
  for (let k = outer.length - 1; k >= 0; k--) {
    const p = [outer[k][0] - nOut[k][0] * thickness, outer[k][1] - nOut[k][1] * thickness];
    if (p[1] >= floorY) { inner.push([p[0], p[1], -nOut[k][0], -nOut[k][1]]); continue; }
    const prev = inner[inner.length - 1];
    const t = (prev[1] - floorY) / (prev[1] - p[1]);
    inner.push([prev[0] + (p[0] - prev[0]) * t, floorY, -nOut[k][0], -nOut[k][1]]);
    break;
  }
  const floorEdge = inner[inner.length - 1];
  const wall = [
    ...outer.map((p, k) => [p[0], p[1], nOut[k][0], nOut[k][1]]),
    ...lip,
    ...inner,
  ];
  // Foot crease: the outer wall starts with its own normal, the bottom is a separate run.
  const runs = [
    [[0, 0], [outer[0][0] * 0.5, 0], [outer[0][0], 0]], // outside bottom, centre → rim
    wall, // outer wall, lip, inside wall
    [[floorEdge[0], floorY], [floorEdge[0] * 0.5, floorY], [0, floorY]], // inside floor, rim → centre
  ];
  return revolve(runs, { segments });
}
