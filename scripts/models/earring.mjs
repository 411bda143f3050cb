// Earring: a torus hoop facing +Z, a small loop threaded on the bottom of the hoop (perpendicular
// to it), and a teardrop pendant hanging from the loop. Centred near the origin.
import { Mesh, xf } from './mesh.mjs';
import { revolve, torus } from './primitives.mjs';

/** Teardrop around +Y: rounded bottom at y = 0, point at y = height, widest radius ≈ width/2. */
function teardrop({ height = 0.5, width = 0.3, steps = 40, segments = 48 } = {}) {
  // r(t) = a·sin t·sin(t/2), y(t) = h·(1 + cos t)/2 for t from π (bottom) to 0 (tip).
  const a = (width / 2) / (4 / (3 * Math.sqrt(3))); // max of sin t·sin(t/2) is 4/(3√3)
  const pts = [];
  for (let i = 0; i <= steps; i++) {
    const t = Math.PI * (1 - i / steps);
    const r = i === 0 || i === steps ? 0 : a * Math.sin(t) * Math.sin(t / 2);
    pts.push([r, (height * (1 + Math.cos(t))) / 2]);
  }
  return revolve([pts], { segments });
}

export function earringMesh() {
  const R = 0.6, r = 0.06; // hoop
  const Rl = 0.11, rl = 0.022; // connecting loop
  const out = new Mesh();
  // Hoop in the XY plane (axis Z).
  out.append(torus({ R, r, segments: 96, sides: 32 }), xf.rotX(Math.PI / 2));
  // Loop in the YZ plane (axis X), resting on the hoop wire at its lowest point.
  const loopY = -R + r - (Rl - rl) + 0.004;
  out.append(torus({ R: Rl, r: rl, segments: 48, sides: 16 }), xf.mul(xf.translate([0, loopY, 0]), xf.rotZ(Math.PI / 2)));
  // Pendant: tip tucked into the bottom of the loop wire.
  const h = 0.55;
  const tipY = loopY - Rl + rl * 0.5;
  out.append(teardrop({ height: h, width: 0.32 }), xf.translate([0, tipY - h, 0]));
  return out;
}
