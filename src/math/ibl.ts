// CPU mirror of the image-based light (src/shaders/environment/*.glsl, lighting/ibl.glsl):
// the same sampling, prefilter, split-sum LUT, multiple-scattering compensation and SH9
// irradiance, on one colour channel, for the physics tests. Change both together.
//
// Citations (the GLSL chunk headers have the full list):
//   GGX importance sampling, split sum:  Karis 2013, "Real Shading in Unreal Engine 4"
//   Filtered importance sampling:        Křivánek and Colbert 2008, GPU Gems 3 ch. 20
//   Multiple scattering:                 Fdez-Agüera 2019, JCGT 8(1)
//   SH9 irradiance:                      Ramamoorthi and Hanrahan 2001

import { distributionGGX, geometrySchlickGGX, PI } from './brdf';

export type Vec3 = [number, number, number];
/** Radiance of one channel per unit direction. */
export type Radiance = (d: Readonly<Vec3>) => number;

const dot = (a: Readonly<Vec3>, b: Readonly<Vec3>): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const normalize = (a: Readonly<Vec3>): Vec3 => {
  const l = Math.hypot(a[0], a[1], a[2]);
  return [a[0] / l, a[1] / l, a[2] / l];
};
/** v mirrored about the unit half vector h: 2 (v·h) h − v. */
const reflectAbout = (v: Readonly<Vec3>, h: Readonly<Vec3>): Vec3 => {
  const k = 2 * dot(v, h);
  return [k * h[0] - v[0], k * h[1] - v[1], k * h[2] - v[2]];
};
const cross = (a: Readonly<Vec3>, b: Readonly<Vec3>): Vec3 => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];

// --- environment/sampling.glsl ----------------------------------------------------------

/** Point i of n of the Hammersley set: (i / n, bit-reversed i / 2³²). */
export function hammersley(i: number, n: number): [number, number] {
  let b = i >>> 0;
  b = ((b << 16) | (b >>> 16)) >>> 0;
  b = (((b & 0x55555555) << 1) | ((b & 0xaaaaaaaa) >>> 1)) >>> 0;
  b = (((b & 0x33333333) << 2) | ((b & 0xcccccccc) >>> 2)) >>> 0;
  b = (((b & 0x0f0f0f0f) << 4) | ((b & 0xf0f0f0f0) >>> 4)) >>> 0;
  b = (((b & 0x00ff00ff) << 8) | ((b & 0xff00ff00) >>> 8)) >>> 0;
  return [i / n, b * 2.3283064365386963e-10];
}

/** A GGX half vector around N (pdf D(h)·(n·h)). */
export function importanceSampleGgx(xi: readonly [number, number], N: Readonly<Vec3>, alpha: number): Vec3 {
  const phi = 2 * PI * xi[0];
  const cosTheta = Math.sqrt((1 - xi[1]) / (1 + (alpha * alpha - 1) * xi[1]));
  const sinTheta = Math.sqrt(Math.max(0, 1 - cosTheta * cosTheta));
  const up: Vec3 = Math.abs(N[2]) < 0.999 ? [0, 0, 1] : [1, 0, 0];
  const tx = normalize(cross(up, N));
  const ty = cross(N, tx);
  const h = [sinTheta * Math.cos(phi), sinTheta * Math.sin(phi), cosTheta];
  return normalize([0, 1, 2].map((k) => tx[k] * h[0] + ty[k] * h[1] + N[k] * h[2]) as Vec3);
}

// --- environment/brdf-lut.glsl ----------------------------------------------------------

/** The split-sum scale and bias (A, B) of F0 at n·v and roughness (k = α/2). */
export function integrateSplitSum(NdotV: number, roughness: number, count: number): [number, number] {
  const V: Vec3 = [Math.sqrt(1 - NdotV * NdotV), 0, NdotV];
  const N: Vec3 = [0, 0, 1];
  const alpha = roughness * roughness;
  const k = alpha / 2;
  let a = 0;
  let b = 0;
  for (let i = 0; i < count; i++) {
    const H = importanceSampleGgx(hammersley(i, count), N, alpha);
    const L = reflectAbout(V, H);
    const NdotL = L[2];
    if (NdotL <= 0) continue;
    const NdotH = Math.max(H[2], 0);
    const VdotH = Math.max(dot(V, H), 0);
    const G = geometrySchlickGGX(NdotV, k) * geometrySchlickGGX(NdotL, k);
    const Gvis = (G * VdotH) / (NdotH * NdotV);
    const Fc = Math.pow(1 - VdotH, 5);
    a += (1 - Fc) * Gvis;
    b += Fc * Gvis;
  }
  return [a / count, b / count];
}

// --- lighting/ibl.glsl --------------------------------------------------------------------

export interface IblWeights {
  /** Multiplies the prefiltered radiance: F_ss E_ss (the split sum). */
  specular: number;
  /** Multiplies the irradiance / π: F_ms E_ms (multiple scattering) + k_D (diffuse). */
  irradiance: number;
}

/**
 * The weights of environmentLight() for one channel: albedo, metallic, roughness, n·v and the
 * LUT's (A, B). `multiScatter: false` gives the plain split sum (no F_ms E_ms term).
 */
export function environmentWeights(
  albedo: number, metallic: number, roughness: number, NdotV: number, ab: readonly [number, number], multiScatter = true,
): IblWeights {
  const F0 = 0.04 + (albedo - 0.04) * metallic;
  const Fr = Math.max(1 - roughness, F0) - F0;
  const kS = F0 + Fr * Math.pow(1 - NdotV, 5);
  const FssEss = kS * ab[0] + ab[1];
  const Ems = 1 - (ab[0] + ab[1]);
  const Favg = F0 + (1 - F0) / 21;
  const FmsEms = multiScatter ? (Ems * FssEss * Favg) / (1 - Favg * Ems) : 0;
  const kD = albedo * (1 - metallic) * (1 - FssEss - FmsEms);
  return { specular: FssEss, irradiance: FmsEms + kD };
}

// --- a cube map with box-filtered mips (what the GPU's source cube holds) -------------------

/** environment/cube-face.glsl: the direction of (u, v) ∈ [-1, 1]² on face 0..5 (+X −X +Y −Y +Z −Z). */
export function cubeFaceDirection(face: number, u: number, v: number): Vec3 {
  const d: Vec3[] = [[1, -v, -u], [-1, -v, u], [u, 1, v], [u, -1, -v], [u, -v, 1], [-u, -v, -1]];
  return normalize(d[face]);
}

/** The face and (u, v) a direction selects (OpenGL ES 3.0 §3.8.10). */
function cubeFaceOf(d: Readonly<Vec3>): { face: number; u: number; v: number } {
  const [x, y, z] = d;
  const ax = Math.abs(x), ay = Math.abs(y), az = Math.abs(z);
  if (ax >= ay && ax >= az) return x > 0 ? { face: 0, u: -z / ax, v: -y / ax } : { face: 1, u: z / ax, v: -y / ax };
  if (ay >= az) return y > 0 ? { face: 2, u: x / ay, v: z / ay } : { face: 3, u: x / ay, v: -z / ay };
  return z > 0 ? { face: 4, u: x / az, v: -y / az } : { face: 5, u: -x / az, v: -y / az };
}

export class CubeMap {
  /** levels[l][face] is a size_l × size_l array of one channel. */
  readonly levels: Float32Array[][] = [];

  constructor(readonly size: number, radiance: Radiance) {
    const base: Float32Array[] = [];
    for (let face = 0; face < 6; face++) {
      const t = new Float32Array(size * size);
      for (let y = 0; y < size; y++)
        for (let x = 0; x < size; x++) t[y * size + x] = radiance(cubeFaceDirection(face, ((x + 0.5) / size) * 2 - 1, ((y + 0.5) / size) * 2 - 1));
      base.push(t);
    }
    this.levels.push(base);
    for (let s = size >> 1; s >= 1; s >>= 1) {
      const prev = this.levels[this.levels.length - 1];
      this.levels.push(prev.map((p) => {
        const t = new Float32Array(s * s);
        for (let y = 0; y < s; y++)
          for (let x = 0; x < s; x++) {
            const i = 2 * y * 2 * s + 2 * x;
            t[y * s + x] = (p[i] + p[i + 1] + p[i + 2 * s] + p[i + 2 * s + 1]) / 4; // generateMipmap's 2 × 2 box
          }
        return t;
      }));
    }
  }

  /** Bilinear within a face (clamped at its edges), linear between levels: textureLod. */
  sample(d: Readonly<Vec3>, lod: number): number {
    const l = Math.min(Math.max(lod, 0), this.levels.length - 1);
    const l0 = Math.floor(l);
    const l1 = Math.min(l0 + 1, this.levels.length - 1);
    const f = l - l0;
    const a = this.sampleLevel(d, l0);
    return f > 0 ? a + (this.sampleLevel(d, l1) - a) * f : a;
  }

  private sampleLevel(d: Readonly<Vec3>, level: number): number {
    const s = this.size >> level;
    const { face, u, v } = cubeFaceOf(d);
    const t = this.levels[level][face];
    const fx = Math.min(Math.max(((u + 1) / 2) * s - 0.5, 0), s - 1);
    const fy = Math.min(Math.max(((v + 1) / 2) * s - 0.5, 0), s - 1);
    const x0 = Math.floor(fx), y0 = Math.floor(fy);
    const x1 = Math.min(x0 + 1, s - 1), y1 = Math.min(y0 + 1, s - 1);
    const ax = fx - x0, ay = fy - y0;
    const top = t[y0 * s + x0] * (1 - ax) + t[y0 * s + x1] * ax;
    const bottom = t[y1 * s + x0] * (1 - ax) + t[y1 * s + x1] * ax;
    return top * (1 - ay) + bottom * ay;
  }
}

// --- environment/prefilter.glsl -----------------------------------------------------------

/** The prefiltered radiance around R: GGX samples reading the mip of their solid angle (filtered importance sampling). */
export function prefilter(source: CubeMap, R: Readonly<Vec3>, roughness: number, count: number): number {
  if (roughness <= 0) return source.sample(R, 0);
  return ggxConvolve((L, pdf) => {
    const texelSolidAngle = (4 * PI) / (6 * source.size * source.size);
    const sampleSolidAngle = 1 / (count * pdf + 1e-6);
    return source.sample(L, Math.max(0.5 * Math.log2(sampleSolidAngle / texelSolidAngle), 0));
  }, R, roughness, count);
}

/** The same convolution by brute force: `count` samples of the radiance itself, no mips (the reference). */
export function prefilterReference(radiance: Radiance, R: Readonly<Vec3>, roughness: number, count = 4096): number {
  return ggxConvolve((L) => radiance(L), R, roughness, count);
}

function ggxConvolve(read: (L: Vec3, pdf: number) => number, R: Readonly<Vec3>, roughness: number, count: number): number {
  const alpha = roughness * roughness;
  let sum = 0;
  let weight = 0;
  for (let i = 0; i < count; i++) {
    const H = importanceSampleGgx(hammersley(i, count), R, alpha);
    const NdotH = dot(R, H);
    const L = reflectAbout(R, H);
    const NdotL = dot(R, L);
    if (NdotL <= 0) continue;
    sum += read(L, distributionGGX(NdotH, roughness) * 0.25) * NdotL;
    weight += NdotL;
  }
  return sum / Math.max(weight, 1e-6);
}

// --- environment/sh9.glsl, entry/environment-sh.frag.glsl, lighting/ibl.glsl (shIrradiance) ---

export function shBasis(i: number, n: Readonly<Vec3>): number {
  const [x, y, z] = n;
  return [0.282095, 0.488603 * y, 0.488603 * z, 0.488603 * x, 1.092548 * x * y, 1.092548 * y * z, 0.315392 * (3 * z * z - 1), 1.092548 * x * z, 0.546274 * (x * x - y * y)][i];
}

/** The nine irradiance coefficients of a cube level (quadrature over its texels, cosine lobe applied per band). */
export function shProject(source: CubeMap, level: number): number[] {
  const s = source.size >> level;
  const texel = 2 / s;
  const sum = new Array<number>(9).fill(0);
  let total = 0;
  for (let face = 0; face < 6; face++)
    for (let y = 0; y < s; y++)
      for (let x = 0; x < s; x++) {
        const u = (x + 0.5) * texel - 1, v = (y + 0.5) * texel - 1;
        const d = cubeFaceDirection(face, u, v);
        const r2 = 1 + u * u + v * v;
        const dw = (texel * texel) / (r2 * Math.sqrt(r2));
        const L = source.levels[level][face][y * s + x];
        for (let i = 0; i < 9; i++) sum[i] += L * shBasis(i, d) * dw;
        total += dw;
      }
  return sum.map((c, i) => ((c * 4 * PI) / total) * (i === 0 ? 1 : i < 4 ? 2 / 3 : 0.25));
}

/** E(n)/π from the coefficients (clamped at 0). */
export function shIrradiance(sh: readonly number[], n: Readonly<Vec3>): number {
  let e = 0;
  for (let i = 0; i < 9; i++) e += sh[i] * shBasis(i, n);
  return Math.max(e, 0);
}
