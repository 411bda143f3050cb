// The robot's painted-panel texture set, drawn in code: albedo (sRGB), metallic-roughness
// (G = roughness, B = metallic, as glTF wants), occlusion (R) and a tangent-space normal map, all
// from one height field over a part's 0..1 UV square (every robot part maps its surface to it).
// The panel: an inset groove outline with a centre seam, four rivets, a dark accent band, and paint
// worn to bare steel along the grooves; the grooves and the UV ends (where parts meet) get baked AO.
import { PNG } from 'pngjs';

const SIZE = 256;
const PAINT = [0.93, 0.62, 0.12]; // sRGB safety yellow-orange
const ACCENT = [0.18, 0.19, 0.21];
const STEEL = [0.62, 0.63, 0.65];

/** Deterministic lattice hash in [0, 1). */
function hash2(i, j) {
  let h = (i * 374761393 + j * 668265263) | 0;
  h = Math.imul(h ^ (h >>> 13), 1274126177);
  return ((h ^ (h >>> 16)) >>> 0) / 4294967296;
}

/** Smooth value noise with `cells` lattice cells per unit, tiling at 1. */
function valueNoise(u, v, cells) {
  const x = u * cells, y = v * cells;
  const i = Math.floor(x), j = Math.floor(y);
  const fx = x - i, fy = y - j;
  const sx = fx * fx * (3 - 2 * fx), sy = fy * fy * (3 - 2 * fy);
  const at = (a, b) => hash2(((a % cells) + cells) % cells, ((b % cells) + cells) % cells);
  const top = at(i, j) + (at(i + 1, j) - at(i, j)) * sx;
  const bot = at(i, j + 1) + (at(i + 1, j + 1) - at(i, j + 1)) * sx;
  return top + (bot - top) * sy;
}

const smoothstep = (a, b, x) => {
  const t = Math.min(1, Math.max(0, (x - a) / (b - a)));
  return t * t * (3 - 2 * t);
};

const INSET = 0.08, GROOVE = 0.012;
const RIVETS = [[0.15, 0.15], [0.85, 0.15], [0.15, 0.85], [0.85, 0.85]];
const RIVET_R = 0.028;

/** Groove depth 0..1 at (u, v): the inset panel outline plus a seam down the middle. */
function groove(u, v) {
  const inside = u > INSET - GROOVE && u < 1 - INSET + GROOVE && v > INSET - GROOVE && v < 1 - INSET + GROOVE;
  let d = Math.min(Math.abs(v - 0.5) + (u < INSET || u > 1 - INSET ? 1 : 0), 1);
  if (inside) d = Math.min(d, Math.abs(u - INSET), Math.abs(u - (1 - INSET)), Math.abs(v - INSET), Math.abs(v - (1 - INSET)));
  return 1 - smoothstep(0, GROOVE, d);
}

/** Rivet dome height 0..1. */
function rivet(u, v) {
  let h = 0;
  for (const [ru, rv] of RIVETS) {
    const r = Math.hypot(u - ru, v - rv) / RIVET_R;
    if (r < 1) h = Math.max(h, Math.sqrt(1 - r * r));
  }
  return h;
}

/** Height in texels' units of "depth": grooves down, rivets up. */
const height = (u, v) => 0.6 * rivet(u, v) - groove(u, v);

function png(fill) {
  const img = new PNG({ width: SIZE, height: SIZE, colorType: 2, inputHasAlpha: false });
  const data = Buffer.alloc(SIZE * SIZE * 3);
  for (let y = 0; y < SIZE; y++) {
    for (let x = 0; x < SIZE; x++) {
      const rgb = fill((x + 0.5) / SIZE, (y + 0.5) / SIZE);
      const o = 3 * (y * SIZE + x);
      for (let c = 0; c < 3; c++) data[o + c] = Math.round(Math.min(1, Math.max(0, rgb[c])) * 255);
    }
  }
  img.data = data;
  return new Uint8Array(PNG.sync.write(img, { colorType: 2, inputHasAlpha: false, deflateLevel: 9 }));
}

/** 1 where the paint has worn through to steel: along the grooves and rivets, broken up by noise. */
function wear(u, v) {
  const near = Math.max(smoothstep(0.0, 1, groove(u, v) * 1.6), rivet(u, v) > 0 ? 0.5 : 0);
  const n = valueNoise(u, v, 16) * 0.6 + valueNoise(u, v, 48) * 0.4;
  return smoothstep(0.74, 0.8, n + 0.4 * near);
}

const mix = (a, b, t) => a.map((x, i) => x + (b[i] - x) * t);

/** @returns {{ baseColor: Uint8Array, metallicRoughness: Uint8Array, occlusion: Uint8Array, normal: Uint8Array }} */
export function robotTextures() {
  const baseColor = png((u, v) => {
    const band = smoothstep(0.40, 0.405, v) * (1 - smoothstep(0.595, 0.6, v));
    const tint = 0.94 + 0.06 * valueNoise(u, v, 6); // uneven paint
    let c = mix(PAINT, ACCENT, band).map((x) => x * tint);
    c = mix(c, STEEL, wear(u, v));
    return mix(c, [0.08, 0.08, 0.08], 0.7 * groove(u, v));
  });
  const metallicRoughness = png((u, v) => {
    const w = wear(u, v);
    const paintRough = 0.5 + 0.12 * (valueNoise(u, v, 24) - 0.5);
    return [1, paintRough + (0.28 - paintRough) * w, w];
  });
  const occlusion = png((u, v) => {
    const ends = 0.7 + 0.3 * smoothstep(0, 0.12, Math.min(v, 1 - v)); // creases where parts meet
    const ao = (1 - 0.65 * groove(u, v)) * ends;
    return [ao, ao, ao];
  });
  // Normal from the height field by central differences; +u is tangent x, +v (down the image) bitangent y.
  const STRENGTH = 3, e = 1 / SIZE;
  const normal = png((u, v) => {
    const du = (height(u + e, v) - height(u - e, v)) / (2 * e * SIZE);
    const dv = (height(u, v + e) - height(u, v - e)) / (2 * e * SIZE);
    const n = [-STRENGTH * du, -STRENGTH * dv, 1];
    const l = Math.hypot(n[0], n[1], n[2]);
    return n.map((x) => 0.5 + 0.5 * (x / l));
  });
  return { baseColor, metallicRoughness, occlusion, normal };
}
