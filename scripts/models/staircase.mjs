// Industrial staircase (thesis Figure 21): grating treads with a checker-plate nosing between two
// channel stringers, posts bolted to the stringers, round-tube handrails (top and knee rail) with
// bent ends, and round-headed bolts at every tread end and post foot. Flat steel has hard edges;
// tubes, posts and bolt heads are smooth. Built ascending along +X (width along Z, floor y = 0),
// then turned about Y so that Patina's default home camera (from +Z, eye at the model's mid height,
// which the handrails lift above most treads) looks up the flight from the front-left and sees
// the tread tops without a per-model camera.
import { Mesh, xf } from './mesh.mjs';
import { box, extrudePolygon } from './primitives.mjs';
import { bolt, roundCorners, tube } from './tube.mjs';
import { quatAxisAngle } from './gltf.mjs';

/** Box of `size` rotated by `angle` about Z, centred at `center`. */
const slopedBox = (size, center, angle) => box(size, { uvScale: 1 }).transformed(xf.mul(xf.translate(center), xf.rotZ(angle)));

/** One grating tread spanning x ∈ [x0, x1], top at yTop, z ∈ [−w/2, w/2]. */
function tread(x0, x1, yTop, w) {
  const out = new Mesh();
  const barH = 0.03, barT = 0.006, pitch = 0.022;
  const frameT = 0.008;
  const cx = (x0 + x1) / 2, depth = x1 - x0;
  // Side plates (bolted to the stringers) and the back bar.
  for (const s of [-1, 1]) {
    out.append(box([depth, 0.06, frameT], { center: [cx, yTop - 0.03, s * (w / 2 - frameT / 2)], uvScale: 1 }));
  }
  out.append(box([0.008, barH, w - 2 * frameT], { center: [x0 + 0.004, yTop - barH / 2, 0], uvScale: 1 }));
  // Nosing: a checker-plate angle at the front edge (top plate with raised diamonds, and a lip).
  const noseD = 0.05, plate = 0.006;
  const xn = x1 - noseD / 2;
  out.append(box([noseD, plate, w - 2 * frameT], { center: [xn, yTop - plate / 2, 0], uvScale: 1 }));
  out.append(box([plate, 0.05, w - 2 * frameT], { center: [x1 - plate / 2, yTop - 0.025, 0], uvScale: 1 }));
  for (let z = -w / 2 + 0.04; z < w / 2 - 0.03; z += 0.045) {
    for (const [dx, dz] of [[-0.012, 0], [0.012, 0.022]]) {
      const lug = box([0.022, 0.002, 0.006], { uvScale: 1 })
        .transformed(xf.chain(xf.translate([xn + dx, yTop + 0.001, z + dz]), xf.rotY(dx < 0 ? 0.6 : -0.6)));
      out.append(lug);
    }
  }
  // Bearing bars front to back, with cross rods flush on top: the open grating.
  const gx0 = x0 + 0.008, gx1 = x1 - noseD;
  for (let z = -w / 2 + frameT + pitch / 2; z < w / 2 - frameT; z += pitch) {
    out.append(box([gx1 - gx0, barH, barT], { center: [(gx0 + gx1) / 2, yTop - barH / 2, z], uvScale: 1 }));
  }
  for (let x = gx0 + 0.035; x < gx1 - 0.01; x += 0.04) {
    out.append(box([0.006, 0.006, w - 2 * frameT], { center: [x, yTop - 0.003, 0], uvScale: 1 }));
  }
  return out;
}

/**
 * The staircase as instanced parts: one tread, one bolt and one post assembly are stored once and
 * placed by nodes (like the robot), so 12 treads and 76 bolts cost the file one of each.
 * @returns {{ meshes: Record<string, Mesh>, root: import('./gltf.mjs').NodeSpec }}
 */
export function staircaseModel({ steps = 12 } = {}) {
  const rise = 0.18, run = 0.26, width = 1.0;
  const slope = rise / run, angle = Math.atan(slope), cosA = Math.cos(angle);
  const frame = new Mesh();
  const nodes = [];
  const place = (name, mesh, translation, rotation) => nodes.push({ name: `${name}_${nodes.length}`, mesh, translation, ...(rotation ? { rotation } : {}) });
  const boltTowards = (side) => quatAxisAngle([1, 0, 0], (side * Math.PI) / 2); // +Y → ±Z

  // Channel stringers: a web plate whose top edge runs above the tread noses (y = slope·x + bTop),
  // cut level with the floor and plumb at the top, plus a top and a bottom flange along the slope.
  const webT = 0.01, flangeW = 0.07, flangeT = 0.01, depth = 0.26;
  const bTop = rise + 0.05;
  const bBot = bTop - depth / cosA;
  const xTop = steps * run;
  const web = [[0, 0], [-bBot / slope, 0], [xTop, slope * xTop + bBot], [xTop, slope * xTop + bTop], [0, bTop]];
  const innerW = width - 2 * webT;
  for (const side of [-1, 1]) {
    const zw = side * (width / 2 - webT / 2);
    frame.append(extrudePolygon(web, { z0: zw - webT / 2, z1: zw + webT / 2, uvScale: 1 }));
    const zf = side * (width / 2 - flangeW / 2);
    const topLen = xTop / cosA, botX0 = -bBot / slope;
    const botLen = (xTop - botX0) / cosA;
    const n = [-Math.sin(angle), Math.cos(angle)]; // the slope's upward normal: flanges sit inside the web's edges
    frame.append(slopedBox([topLen, flangeT, flangeW],
      [xTop / 2 - n[0] * flangeT / 2, slope * (xTop / 2) + bTop - n[1] * flangeT / 2, zf], angle));
    frame.append(slopedBox([botLen, flangeT, flangeW],
      [(botX0 + xTop) / 2 + n[0] * flangeT / 2, slope * ((botX0 + xTop) / 2) + bBot + n[1] * flangeT / 2, zf], angle));
  }

  // Treads: step i spans x ∈ [i·run, (i+1)·run + nosing], top at (i+1)·rise; each end bolted
  // through the web with two bolts on the outside face.
  const nosing = 0.03;
  const treadMesh = tread(0, run + nosing, 0, innerW);
  for (let i = 0; i < steps; i++) {
    const x0 = i * run, x1 = (i + 1) * run + nosing;
    const yTop = (i + 1) * rise;
    place('tread', 'tread', [x0, yTop, 0]);
    for (const side of [-1, 1]) {
      for (const x of [x0 + 0.07, x1 - 0.09]) place('bolt', 'bolt', [x, yTop - 0.03, side * width / 2], boltTowards(side));
    }
  }
  // Landing plate behind the top step.
  frame.append(box([0.5, 0.01, width], { center: [xTop + 0.25 + nosing, steps * rise - 0.005, 0], uvScale: 1 }));

  // Posts on the outside of the stringers, each on a base plate with two bolts.
  const postR = 0.024, railR = 0.021, railH = 0.95;
  const stringerTopAt = (x) => slope * x + bTop;
  const postXs = [];
  for (let i = 0; i < steps; i += 3) postXs.push((i + 0.5) * run);
  postXs.push(xTop - 0.1);
  // Post assembly for the +Z side, origin on the web's outer face; the −Z side is it turned 180° about Y.
  const postLen = 0.16 + railH, post = new Mesh();
  post.append(box([0.09, 0.18, 0.012], { center: [0, 0.07, 0.006], uvScale: 1 }));
  post.append(tube([[0, 0, 0.012 + postR], [0, postLen, 0.012 + postR]], { radius: postR, sides: 24 }));
  for (const side of [-1, 1]) {
    const zOut = side * width / 2;
    const z = zOut + side * (0.012 + postR);
    for (const x of postXs) {
      const y0 = stringerTopAt(x) - 0.16;
      place('post', 'post', [x, y0, zOut], side < 0 ? quatAxisAngle([0, 1, 0], Math.PI) : undefined);
      for (const dy of [0.02, 0.12]) place('bolt', 'bolt', [x - 0.028, y0 + dy, zOut + side * 0.012], boltTowards(side));
    }
    // Handrail: a return bent down at the foot, a horizontal start, up the slope, a horizontal run
    // over the landing and a return bent down at the top; the knee rail runs below it.
    const xa = postXs[0], xb = postXs[postXs.length - 1];
    const yA = stringerTopAt(xa) + railH, yB = stringerTopAt(xb) + railH;
    const top = roundCorners([
      [xa - 0.25, yA - 0.25, z], [xa - 0.25, yA, z], [xa, yA, z], [xb, yB, z], [xb + 0.45, yB, z], [xb + 0.45, yB - 0.3, z],
    ], 0.09, 12);
    frame.append(tube(top, { radius: railR * 1.6, sides: 32 }));
    const knee = roundCorners([[xa, yA - railH / 2, z], [xb, yB - railH / 2, z], [xb + 0.45, yB - railH / 2, z]], 0.08, 12);
    frame.append(tube(knee, { radius: railR, sides: 24 }));
  }
  return {
    meshes: { frame, tread: treadMesh, post, bolt: bolt([0, 0, 0], [0, 1, 0], { segments: 16, rings: 5 }) },
    // Ascend away from the viewer and to the right (see the header).
    root: { name: 'staircase', rotation: quatAxisAngle([0, 1, 0], (55 * Math.PI) / 180), children: [{ name: 'frame', mesh: 'frame' }, ...nodes] },
  };
}
