// Round tubes swept along a polyline with rounded corners (handrails), and round-headed bolts.
// Both are smooth where round (shared ring vertices: welded by construction), hard at flat caps.
import { Mesh, v3, xf } from './mesh.mjs';
import { alignY, revolve } from './primitives.mjs';

const TAU = Math.PI * 2;

/**
 * Replaces every inner corner of `points` by a circular arc of radius `bend` (clipped to half of
 * the shorter neighbouring leg), sampled with `bendSteps` segments.
 */
export function roundCorners(points, bend, bendSteps = 8) {
  const out = [points[0]];
  for (let i = 1; i + 1 < points.length; i++) {
    const p = points[i];
    const a = v3.normalize(v3.sub(points[i - 1], p)), b = v3.normalize(v3.sub(points[i + 1], p));
    const cosT = v3.dot(a, b);
    if (cosT < -0.9999) { out.push(p); continue; } // straight through
    const half = Math.acos(cosT) / 2; // half the inner angle
    const maxLeg = Math.min(v3.len(v3.sub(points[i - 1], p)), v3.len(v3.sub(points[i + 1], p))) / 2;
    const r = Math.min(bend, maxLeg * Math.tan(half));
    const leg = r / Math.tan(half);
    const centre = v3.add(p, v3.scale(v3.normalize(v3.add(a, b)), r / Math.sin(half)));
    const s = v3.add(p, v3.scale(a, leg)), e = v3.add(p, v3.scale(b, leg));
    const rs = v3.sub(s, centre), re = v3.sub(e, centre);
    const ang = Math.acos(Math.max(-1, Math.min(1, v3.dot(v3.normalize(rs), v3.normalize(re)))));
    for (let k = 0; k <= bendSteps; k++) {
      const t = k / bendSteps;
      // Slerp between the two radius vectors (same length r).
      const w0 = Math.sin((1 - t) * ang) / Math.sin(ang), w1 = Math.sin(t * ang) / Math.sin(ang);
      out.push(v3.add(centre, v3.add(v3.scale(rs, w0), v3.scale(re, w1))));
    }
  }
  out.push(points[points.length - 1]);
  return out;
}

/**
 * Closed round tube of radius `radius` along the polyline `path` (≥ 2 points), with flat end caps.
 * The ring frame is parallel-transported, so it does not twist; UV u around, v along (metres).
 */
export function tube(path, { radius = 0.02, sides = 24, caps = true } = {}) {
  const m = new Mesh();
  const n = path.length;
  const tangentAt = (i) => v3.normalize(v3.sub(path[Math.min(n - 1, i + 1)], path[Math.max(0, i - 1)]));
  let t = tangentAt(0);
  let x = v3.normalize(v3.cross(t, Math.abs(t[1]) < 0.9 ? [0, 1, 0] : [1, 0, 0]));
  let along = 0;
  const rings = [];
  for (let i = 0; i < n; i++) {
    const ti = tangentAt(i);
    // Parallel transport: remove from x its component along the new tangent.
    x = v3.normalize(v3.sub(x, v3.scale(ti, v3.dot(x, ti))));
    const y = v3.cross(ti, x);
    if (i > 0) along += v3.len(v3.sub(path[i], path[i - 1]));
    const row = [];
    for (let j = 0; j <= sides; j++) {
      const a = (j / sides) * TAU;
      const d = v3.add(v3.scale(x, Math.cos(a)), v3.scale(y, Math.sin(a)));
      row.push(m.vertex(v3.add(path[i], v3.scale(d, radius)), d, [(j / sides) * TAU * radius, along]));
    }
    rings.push(row);
    t = ti;
  }
  for (let i = 0; i + 1 < n; i++) {
    for (let j = 0; j < sides; j++) {
      // Ring directions run counter-clockwise about the tangent, so this order faces outwards.
      m.quad(rings[i][j], rings[i][j + 1], rings[i + 1][j + 1], rings[i + 1][j]);
    }
  }
  if (caps) {
    for (const [i, sign] of [[0, -1], [n - 1, 1]]) {
      const ti = v3.scale(tangentAt(i), sign);
      const c = m.vertex(path[i], ti, [0, 0]);
      const ring = rings[i].slice(0, sides).map((k) => m.vertex(m.pos(k), ti, [0, 0]));
      for (let j = 0; j < sides; j++) {
        const a = ring[j], b = ring[(j + 1) % sides];
        if (sign > 0) m.tri(c, a, b); else m.tri(c, b, a);
      }
    }
  }
  return m;
}

/**
 * Round-headed bolt with a washer, standing on the surface at `at` with its axis along `axis`
 * (the head points along the axis, away from the surface).
 */
export function bolt(at, axis, { headR = 0.012, washerR = 0.016, washerT = 0.003, segments = 16, rings = 5 } = {}) {
  const profile = [];
  for (let k = 0; k <= rings; k++) {
    const a = (k / rings) * (Math.PI / 2); // dome: from the rim up to the top
    profile.push([k === rings ? 0 : headR * Math.cos(a), washerT + 0.7 * headR * Math.sin(a), Math.cos(a), Math.sin(a) / 0.7]);
  }
  const m = revolve([
    [[0, 0], [washerR, 0]], // washer bottom
    [[washerR, 0], [washerR, washerT]], // washer rim
    [[washerR, washerT], [headR, washerT]], // washer top
    profile,
  ], { segments });
  return m.transformed(xf.mul(xf.translate(at), alignY(axis)));
}
