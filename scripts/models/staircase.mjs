// Industrial staircase: steel tread plates between two sloped stringers, with posts and sloped
// handrails (top rail and knee rail) on both sides. Ascends along +X; centred on Z; floor at y = 0.
import { Mesh, xf } from './mesh.mjs';
import { box, cylinder, cylinderBetween, extrudePolygon } from './primitives.mjs';

export function staircaseMesh({ steps = 10 } = {}) {
  const rise = 0.18, run = 0.26, width = 1.0;
  const treadThick = 0.04, nosing = 0.02;
  const stringerThick = 0.05, stringerDepth = 0.28; // measured perpendicular to the slope
  const slope = rise / run;
  const cosA = run / Math.hypot(rise, run);
  const out = new Mesh();
  const uv = 1; // UVs in metres

  // Treads: step i spans x ∈ [i·run − nosing, (i+1)·run], top at (i+1)·rise.
  const innerW = width - 2 * stringerThick;
  for (let i = 0; i < steps; i++) {
    const x0 = i * run - nosing, x1 = (i + 1) * run;
    const yTop = (i + 1) * rise;
    out.append(box([x1 - x0, treadThick, innerW], { center: [(x0 + x1) / 2, yTop - treadThick / 2, 0], uvScale: uv }));
  }

  // Stringers: the top edge runs a little above the tread noses, y = slope·x + bTop; the bottom edge
  // is parallel, stringerDepth below (perpendicular). Cut level with the floor and plumb at the top.
  const bTop = rise + 0.06;
  const bBot = bTop - stringerDepth / cosA;
  const xTop = steps * run;
  const stringerPoly = [
    [0, 0],
    [-bBot / slope, 0],
    [xTop, slope * xTop + bBot],
    [xTop, slope * xTop + bTop],
    [0, bTop],
  ];
  for (const side of [-1, 1]) {
    const zc = side * (width / 2 - stringerThick / 2);
    out.append(extrudePolygon(stringerPoly, { z0: zc - stringerThick / 2, z1: zc + stringerThick / 2, uvScale: uv }));
  }

  // Short landing plate behind the top step.
  out.append(box([0.5, treadThick, width], { center: [xTop + 0.25, steps * rise - treadThick / 2, 0], uvScale: uv }));

  // Handrails: posts on the outside faces of the stringers, a sloped top rail and a knee rail.
  const postR = 0.022, railR = 0.028, railH = 0.9;
  const postXs = [];
  for (let i = 0; i < steps; i += 3) postXs.push((i + 0.5) * run);
  if (postXs[postXs.length - 1] < xTop - run) postXs.push(xTop - 0.5 * run);
  const stringerTopAt = (x) => slope * x + bTop;
  for (const side of [-1, 1]) {
    const z = side * (width / 2 + postR);
    for (const x of postXs) {
      const y0 = stringerTopAt(x) - 0.12; // bolted to the stringer side
      out.append(cylinder({ radius: postR, height: railH + 0.12, segments: 16 })
        .transformed(xf.translate([x, y0, z])));
    }
    const xa = postXs[0], xb = postXs[postXs.length - 1];
    const ext = 0.15; // rails overhang the end posts a little
    const dx = ext / Math.hypot(1, slope);
    for (const h of [railH, railH * 0.5]) {
      const a = [xa - dx, stringerTopAt(xa - dx) + h, z];
      const b = [xb + dx, stringerTopAt(xb + dx) + h, z];
      out.append(cylinderBetween(a, b, { radius: h === railH ? railR : postR, segments: 20 }));
    }
  }
  return out;
}
