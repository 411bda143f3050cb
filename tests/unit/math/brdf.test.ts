// Physics checks for src/math/brdf.ts, the CPU mirror of src/shaders/brdf/*.glsl and
// common/{color,tonemap}.glsl: normalisation, energy, reciprocity, limits, known values. That the
// GLSL computes the same numbers is tests/e2e/brdf-parity.spec.ts (on the GPU); the chunks'
// structure is tests/unit/shaders/.
import { mulberry32 as rng } from '../../random';
import { describe, expect, it } from 'vitest';
import {
  INV_PI,
  TONEMAP_ACES,
  TONEMAP_NONE,
  TONEMAP_PBR_NEUTRAL,
  TONEMAP_REINHARD,
  blinnPhong,
  cookTorrance,
  distributionGGX,
  f0Metallic,
  fresnelSchlick,
  geometrySchlickGGX,
  geometrySmith,
  linearToSrgb,
  shininessFromRoughness,
  srgbToLinear,
  toneMap,
  toneMapACES,
  toneMapPbrNeutral,
  toneMapReinhard,
  type RGB,
} from '../../../src/math/brdf';

type V3 = [number, number, number];

const N: V3 = [0, 0, 1];
const WHITE: V3 = [1, 1, 1];
const BLACK: V3 = [0, 0, 0];
const ROUGHNESSES = [0.2, 0.35, 0.5, 0.8, 1.0];

const deg = (d: number): number => (d * Math.PI) / 180;
/** Unit view vector at polar angle `thetaDeg` from N, in the xz-plane. */
const viewAt = (thetaDeg: number): V3 => [Math.sin(deg(thetaDeg)), 0, Math.cos(deg(thetaDeg))];


/** Uniform random direction on the upper hemisphere with cosθ ≥ minCos. */
function randomUpper(r: () => number, minCos: number): V3 {
  const z = minCos + (1 - minCos) * r();
  const s = Math.sqrt(1 - z * z);
  const phi = 2 * Math.PI * r();
  return [s * Math.cos(phi), s * Math.sin(phi), z];
}

/**
 * Midpoint quadrature over the hemisphere around N in (θ, φ), with θ = (π/2)·s² so that samples
 * are concentrated near θ = 0 (sharp GGX lobes: roughness 0.2 ⇒ α = 0.04). Integrates
 * g(dir) dω = g · sinθ dθ dφ, with dθ = π·s ds.
 */
function integrateHemisphere(g: (dir: V3) => number, nTheta: number, nPhi: number): number {
  let sum = 0;
  const dPhi = (2 * Math.PI) / nPhi;
  for (let i = 0; i < nTheta; i++) {
    const s = (i + 0.5) / nTheta;
    const theta = (Math.PI / 2) * s * s;
    const dTheta = (Math.PI * s) / nTheta;
    const st = Math.sin(theta);
    const ct = Math.cos(theta);
    for (let j = 0; j < nPhi; j++) {
      const phi = (j + 0.5) * dPhi;
      sum += g([st * Math.cos(phi), st * Math.sin(phi), ct]) * st * dTheta * dPhi;
    }
  }
  return sum;
}

/**
 * Directional albedo E(V) = ∫ f_r(V, L) (n·L) dω_L = ∫ cookTorrance(N, V, L, …) dω_L, computed in
 * half-vector space (where the GGX lobe is always centred on N, whatever V is):
 * L = reflect(−V, H), dω_L = 4 (V·H) dω_H. Directions with V·H ≤ 0 or n·L ≤ 0 contribute 0.
 */
function directionalAlbedo(V: V3, albedo: V3, metallic: number, roughness: number, channel = 0): number {
  return integrateHemisphere(
    (H) => {
      const VdotH = V[0] * H[0] + V[1] * H[1] + V[2] * H[2];
      if (VdotH <= 0) return 0;
      const L: V3 = [2 * VdotH * H[0] - V[0], 2 * VdotH * H[1] - V[1], 2 * VdotH * H[2] - V[2]];
      if (L[2] <= 0) return 0;
      return cookTorrance(N, V, L, albedo, metallic, roughness)[channel]! * 4 * VdotH;
    },
    1200,
    96,
  );
}

describe('Fresnel (Schlick 1994)', () => {
  it('F(VdotH = 1) is exactly F0', () => {
    for (const f0 of [[0.04, 0.04, 0.04], [0.95, 0.64, 0.54], [0, 0, 0], [1, 1, 1]] as V3[]) {
      expect(fresnelSchlick(1, f0)).toEqual(f0);
    }
  });

  it('F → 1 as VdotH → 0 and is monotone in between', () => {
    const f0: V3 = [0.04, 0.5, 0.9];
    const at0 = fresnelSchlick(0, f0);
    for (const c of at0) expect(c).toBeCloseTo(1, 12);
    for (const c of fresnelSchlick(1e-4, f0)) expect(c).toBeGreaterThan(0.999);
    let prev = fresnelSchlick(1, f0);
    for (let x = 0.99; x >= 0; x -= 0.01) {
      const cur = fresnelSchlick(x, f0);
      for (let i = 0; i < 3; i++) expect(cur[i]!).toBeGreaterThanOrEqual(prev[i]!);
      prev = cur;
    }
  });

  it('F0_metallic blends from 4% dielectric to the albedo', () => {
    expect(f0Metallic([0.2, 0.5, 0.9], 0)).toEqual([0.04, 0.04, 0.04]);
    const metal = f0Metallic([0.2, 0.5, 0.9], 1);
    metal.forEach((c, i) => expect(c).toBeCloseTo([0.2, 0.5, 0.9][i]!, 12));
    expect(f0Metallic([1, 1, 1], 0.5)[0]).toBeCloseTo(0.52, 12);
  });
});

describe('GGX distribution (Walter et al. 2007)', () => {
  for (const roughness of ROUGHNESSES) {
    it(`∫ D(h)(n·h) dω = 1 within 1 % (roughness ${roughness})`, () => {
      const integral = integrateHemisphere((h) => distributionGGX(h[2], roughness) * h[2], 20000, 8);
      expect(Math.abs(integral - 1)).toBeLessThan(0.01);
    });
  }

  it('uses alpha = roughness² (peak value 1/(π α²) at NdotH = 1)', () => {
    for (const r of ROUGHNESSES) {
      const alpha = r * r;
      expect(distributionGGX(1, r)).toBeCloseTo(1 / (Math.PI * alpha * alpha), 6);
    }
    // roughness 1 ⇒ α = 1 ⇒ D is the constant 1/π.
    for (const c of [0, 0.3, 0.7, 1]) expect(distributionGGX(c, 1)).toBeCloseTo(INV_PI, 9);
  });
});

describe('Smith–Schlick geometry term', () => {
  it('G1 is 0 at grazing, 1 at normal incidence, and G ≤ 1', () => {
    expect(geometrySchlickGGX(0, 0.3)).toBe(0);
    expect(geometrySchlickGGX(1, 0.3)).toBeCloseTo(1, 12);
    for (const r of ROUGHNESSES) {
      expect(geometrySmith(1, 1, r)).toBeCloseTo(1, 12);
      for (let v = 0.05; v <= 1; v += 0.05) {
        for (let l = 0.05; l <= 1; l += 0.05) {
          const g = geometrySmith(v, l, r);
          expect(g).toBeGreaterThan(0);
          expect(g).toBeLessThanOrEqual(1 + 1e-12);
        }
      }
    }
  });

  it('is symmetric in V and L, grows with NdotX and falls with roughness', () => {
    for (const r of ROUGHNESSES) {
      for (let v = 0.05; v <= 1; v += 0.05) {
        for (let l = 0.05; l <= 1; l += 0.05) expect(geometrySmith(v, l, r)).toBe(geometrySmith(l, v, r));
        expect(geometrySmith(v, 1, r)).toBeLessThanOrEqual(geometrySmith(Math.min(1, v + 0.05), 1, r));
        expect(geometrySmith(v, 1, Math.min(1, r + 0.1))).toBeLessThanOrEqual(geometrySmith(v, 1, r));
      }
    }
  });

  it("approximates the exact Smith G1 for GGX at Karis' remapped α = ((roughness + 1)/2)² (within 0.1)", () => {
    // Exact Smith masking for GGX (Walter et al. 2007, eq. 34; Heitz 2014): 2x / (x + √(α² + (1 − α²)x²)).
    // Schlick's G1 with k = α/2 fits it; UE4's direct-light remap evaluates it at α = ((r + 1)/2)².
    // Measured max |Schlick − exact| over x: 0.089 (r 0.2), 0.073 (0.35), 0.057 (0.5), 0.023 (0.8), 0 (1);
    // at the unremapped α = r² the fit is much worse (0.65 at r 0.2), so a wrong remap fails here.
    const exactG1 = (x: number, alpha: number): number => (2 * x) / (x + Math.sqrt(alpha * alpha + (1 - alpha * alpha) * x * x));
    for (const r of ROUGHNESSES) {
      let remapped = 0;
      let plain = 0;
      for (let x = 0.01; x <= 1; x += 0.01) {
        const g = geometrySmith(x, 1, r); // G1(NdotL = 1) = 1 for any k: this is G1(x)
        remapped = Math.max(remapped, Math.abs(g - exactG1(x, ((r + 1) / 2) ** 2)));
        plain = Math.max(plain, Math.abs(g - exactG1(x, r * r)));
      }
      expect(remapped, `roughness ${r}`).toBeLessThan(0.1);
      if (r < 1) expect(plain, `roughness ${r}`).toBeGreaterThan(remapped + 0.05);
    }
  });
});

describe('Cook–Torrance (LearnOpenGL, PBR/Lighting)', () => {
  it('returns 0 for lights below the horizon', () => {
    expect(cookTorrance(N, viewAt(20), [0, 0.6, -0.8], WHITE, 0, 0.5)).toEqual([0, 0, 0]);
    expect(cookTorrance(N, viewAt(20), [1, 0, 0], WHITE, 1, 0.5)).toEqual([0, 0, 0]);
  });

  it('a smooth metal peaks at the mirror direction, and the peak widens with roughness', () => {
    // f_r over the light angle in the plane of V and N. Rougher lobes peak a little off-specular
    // (G and F grow towards grazing L): measured 32° at roughness 0.5, so 0.5 only counts for the width.
    const V = viewAt(30);
    const lightAt = (deg_: number): V3 => [-Math.sin(deg(deg_)), 0, Math.cos(deg(deg_))]; // other side of N
    const angles = Array.from({ length: 171 }, (_, i) => -85 + i);
    const widths: number[] = [];
    for (const roughness of [0.2, 0.35, 0.5]) {
      const shade = angles.map((a) => cookTorrance(N, V, lightAt(a), WHITE, 1, roughness)[0] / Math.cos(deg(a)));
      const peak = Math.max(...shade);
      if (roughness < 0.5) expect(angles[shade.indexOf(peak)], `roughness ${roughness}`).toBe(30);
      widths.push(shade.filter((f) => f > peak / 2).length);
    }
    expect(widths[0]).toBeLessThan(widths[1]);
    expect(widths[1]).toBeLessThan(widths[2]);
  });

  it('metals tint the highlight with their albedo, dielectrics keep it white', () => {
    // At V = L = N: H = N, F = F0, so a metal (F0 = albedo, no diffuse) shades ∝ albedo …
    const albedo: V3 = [0.9, 0.5, 0.2];
    const metal = cookTorrance(N, N, N, albedo, 1, 0.4);
    for (let i = 1; i < 3; i++) expect(metal[i]! / metal[0]!).toBeCloseTo(albedo[i]! / albedo[0]!, 9);
    // … and a black dielectric has only its grey F0 = 0.04 specular.
    const black = cookTorrance(N, viewAt(20), viewAt(-35), BLACK, 0, 0.4);
    expect(black[0]).toBeGreaterThan(0);
    expect(black[1]).toBe(black[0]);
    expect(black[2]).toBe(black[0]);
    // Metallic removes the diffuse term: with the specular lobe far away (V, L at ±60°, roughness 0.2),
    // the metal is near black where the dielectric keeps its albedo/π · NdotL look.
    const off = cookTorrance(N, viewAt(60), [0, Math.sin(deg(60)), Math.cos(deg(60))], WHITE, 1, 0.2)[0];
    const diffuse = cookTorrance(N, viewAt(60), [0, Math.sin(deg(60)), Math.cos(deg(60))], WHITE, 0, 0.2)[0];
    expect(off).toBeLessThan(0.02);
    expect(diffuse).toBeGreaterThan(0.1);
  });

  it('is reciprocal: f_r(V, L) = f_r(L, V) for random directions', () => {
    const r = rng(12345);
    for (let n = 0; n < 500; n++) {
      const V = randomUpper(r, 0.05);
      const L = randomUpper(r, 0.05);
      const albedo: V3 = [r(), r(), r()];
      const metallic = r();
      const roughness = 0.05 + 0.95 * r();
      const fVL = cookTorrance(N, V, L, albedo, metallic, roughness).map((c) => c / L[2]);
      const fLV = cookTorrance(N, L, V, albedo, metallic, roughness).map((c) => c / V[2]);
      for (let i = 0; i < 3; i++) {
        expect(Math.abs(fVL[i]! - fLV[i]!)).toBeLessThanOrEqual(1e-9 * Math.max(1, Math.abs(fVL[i]!)));
      }
    }
  });

  describe('white furnace: directional albedo ∫ f_r cosθ_L dω_L', () => {
    // Metal, albedo 1 ⇒ F0 = 1 ⇒ F ≡ 1: only D·G remain. Schlick's G with k = (r+1)²/8 is not the
    // exact Smith term (it darkens), and single scattering loses energy anyway, so E ≤ 1.
    const METAL_VIEWS = [0, 30, 60, 75, 85];
    for (const roughness of ROUGHNESSES) {
      it(`metal F = 1, roughness ${roughness}: E(V) ≤ 1 at views ${METAL_VIEWS.join('/')}°`, () => {
        for (const v of METAL_VIEWS) {
          const e = directionalAlbedo(viewAt(v), WHITE, 1, roughness);
          expect(e).toBeGreaterThan(0);
          expect(e).toBeLessThanOrEqual(1 + 1e-3);
        }
      });
    }

    it('metal F = 1, roughness 0.2, normal view: E > 0.9 (a near-mirror keeps almost all energy)', () => {
      const e = directionalAlbedo(viewAt(0), WHITE, 1, 0.2);
      expect(e).toBeGreaterThan(0.9);
      expect(e).toBeLessThanOrEqual(1 + 1e-3);
    });

    it('metal F = 1, roughness 1, normal view: E matches the closed form ∫ D G (n·h) over θ_h < 45°', () => {
      // α = 1 ⇒ D = 1/π; at V = N, L = reflect(−N, H) has θ_L = 2θ_H, and k = 0.5 ⇒ G1(x) = 2x/(1+x).
      // E = ∫_0^{π/4} 2π · (1/π) · G1(1)·G1(cos 2θ) · cos θ sin θ dθ (minus the tiny EPSILON effect).
      let ref = 0;
      const n = 200000;
      for (let i = 0; i < n; i++) {
        const t = ((i + 0.5) / n) * (Math.PI / 4);
        const c2 = Math.cos(2 * t);
        ref += 2 * ((2 * c2) / (1 + c2)) * Math.cos(t) * Math.sin(t) * (Math.PI / 4 / n);
      }
      const e = directionalAlbedo(viewAt(0), WHITE, 1, 1);
      expect(Math.abs(e - ref)).toBeLessThan(2e-3);
    });

    // Dielectric (metallic 0, white albedo, F0 = 0.04): LearnOpenGL's kD = (1 − F(v·h)) is an
    // approximation, so energy is conserved only away from grazing view angles. Measured with this
    // quadrature: E ≤ 0.9998 for views ≤ 50° at every roughness, and for roughness ≥ 0.5 at every
    // view angle; smooth surfaces at grazing views gain energy (≈ +5% at roughness 0.2, 75–80°).
    const DIELECTRIC_VIEWS = [0, 15, 30, 45];
    for (const roughness of ROUGHNESSES) {
      it(`dielectric, roughness ${roughness}: E(V) ≤ 1 at views ${DIELECTRIC_VIEWS.join('/')}°`, () => {
        for (const v of DIELECTRIC_VIEWS) {
          const e = directionalAlbedo(viewAt(v), WHITE, 0, roughness);
          expect(e).toBeGreaterThan(0.95);
          expect(e).toBeLessThanOrEqual(1 + 1e-3);
        }
      });
    }

    it('dielectric, roughness ≥ 0.5: E(V) ≤ 1 at grazing views too (60/75/85°)', () => {
      for (const roughness of [0.5, 0.8, 1.0]) {
        for (const v of [60, 75, 85]) {
          expect(directionalAlbedo(viewAt(v), WHITE, 0, roughness)).toBeLessThanOrEqual(1 + 1e-3);
        }
      }
    });

    it('dielectric, smooth, grazing: the known LearnOpenGL excess stays bounded (< 6%)', () => {
      for (const roughness of [0.2, 0.35]) {
        for (const v of [60, 75, 80, 85]) {
          expect(directionalAlbedo(viewAt(v), WHITE, 0, roughness)).toBeLessThan(1.06);
        }
      }
    });
  });

  it('energy split, dielectric white: diffuse ≤ 1 − F0, specular ≥ F0 · (metal specular), sum ≤ 1', () => {
    for (const v of [0, 45]) {
      for (const roughness of [0.2, 0.5, 1.0]) {
        const V = viewAt(v);
        // albedo 0, metallic 0 ⇒ F0 = 0.04 and no diffuse: the dielectric specular lobe alone.
        const specular = directionalAlbedo(V, BLACK, 0, roughness);
        const total = directionalAlbedo(V, WHITE, 0, roughness);
        const diffuse = total - specular;
        const metal = directionalAlbedo(V, WHITE, 1, roughness);
        expect(diffuse).toBeGreaterThan(0.85);
        expect(diffuse).toBeLessThanOrEqual(1 - 0.04 + 1e-3); // kD = 1 − F ≤ 1 − F0
        expect(specular).toBeGreaterThanOrEqual(0.04 * metal - 1e-6); // F ≥ F0
        expect(specular).toBeLessThan(metal);
        expect(diffuse + specular).toBeLessThanOrEqual(1 + 1e-3);
      }
    }
  });
});

describe('Blinn–Phong (thesis comparison, not energy-conserving)', () => {
  it('classic terms: albedo·NdotL + specularStrength·NdotH^n, 0 below the horizon', () => {
    blinnPhong(N, N, N, [0.5, 0.25, 0.1], 32, 0.7).forEach((c, i) => expect(c).toBeCloseTo([1.2, 0.95, 0.8][i]!, 12));
    expect(blinnPhong(N, viewAt(10), [0, 0, -1], WHITE, 32, 1)).toEqual([0, 0, 0]);
    const V = viewAt(40);
    const L: V3 = [0, Math.sin(deg(20)), Math.cos(deg(20))];
    const h = Math.hypot(V[0] + L[0], V[1] + L[1], V[2] + L[2]);
    const NdotH = (V[2] + L[2]) / h;
    expect(blinnPhong(N, V, L, [0.3, 0.3, 0.3], 16, 0.5)[0]).toBeCloseTo(0.3 * L[2] + 0.5 * NdotH ** 16, 12);
  });

  it('is deliberately not normalised: white diffuse reflects π, not 1', () => {
    const e = integrateHemisphere((L) => blinnPhong(N, N, L, WHITE, 64, 0)[0], 400, 32);
    expect(e).toBeCloseTo(Math.PI, 3);
  });

  it('shininessFromRoughness = 2/max(r⁴, 1e-4) − 2, clamped to [1, 2048], decreasing', () => {
    expect(shininessFromRoughness(0.5)).toBeCloseTo(30, 9);
    expect(shininessFromRoughness(1)).toBe(1);
    expect(shininessFromRoughness(0)).toBe(2048);
    let prev = Infinity;
    for (let r = 0; r <= 1; r += 0.01) {
      const s = shininessFromRoughness(r);
      expect(s).toBeLessThanOrEqual(prev);
      expect(s).toBeGreaterThanOrEqual(1);
      expect(s).toBeLessThanOrEqual(2048);
      prev = s;
    }
  });
});

describe('tone mapping', () => {
  const gray = (x: number): V3 => [x, x, x];
  const ops: [string, (c: V3) => RGB][] = [
    ['Reinhard', toneMapReinhard],
    ['ACES', toneMapACES],
    ['PBR Neutral', toneMapPbrNeutral],
  ];

  it.each(ops)('%s maps 0 → 0 and is monotone (gray and coloured ramps)', (_name, op) => {
    expect(op([0, 0, 0])).toEqual([0, 0, 0]);
    for (const tint of [[1, 1, 1], [1, 0.5, 0.1], [0.05, 0.3, 1]] as V3[]) {
      let prev = op([0, 0, 0]);
      for (let i = 1; i <= 4000; i++) {
        const x = (i / 4000) ** 3 * 200; // dense near 0, up to 200
        const cur = op([tint[0] * x, tint[1] * x, tint[2] * x]);
        for (let c = 0; c < 3; c++) expect(cur[c]!).toBeGreaterThanOrEqual(prev[c]! - 1e-12);
        prev = cur;
      }
    }
  });

  it('Reinhard(1) = 0.5 and Reinhard stays below 1', () => {
    expect(toneMapReinhard(gray(1))).toEqual([0.5, 0.5, 0.5]);
    expect(toneMapReinhard(gray(1e6))[0]).toBeLessThan(1);
  });

  it('ACES: very large input ≤ 1 (and saturates to 1), mid-gray in a sane range', () => {
    for (const c of toneMapACES(gray(1e6))) {
      expect(c).toBeLessThanOrEqual(1);
      expect(c).toBeGreaterThan(0.99);
    }
    for (const c of toneMapACES([1e4, 10, 0.5])) expect(c).toBeLessThanOrEqual(1);
    const mid = toneMapACES(gray(0.18))[0];
    expect(mid).toBeGreaterThan(0.1);
    expect(mid).toBeLessThan(0.3);
  });

  it('PBR Neutral: identity minus a small offset below startCompression (0.76)', () => {
    // min channel ≥ 0.08 ⇒ exact shift by −0.04 while the peak stays below 0.8 − 0.04 after it.
    for (const c of [[0.1, 0.2, 0.3], [0.5, 0.5, 0.5], [0.79, 0.4, 0.09]] as V3[]) {
      const out = toneMapPbrNeutral(c);
      out.forEach((o, i) => expect(o).toBeCloseTo(c[i]! - 0.04, 12));
    }
    // Everywhere below the knee the change is at most the 0.04 offset.
    for (let x = 0; x < 0.76; x += 0.001) {
      expect(Math.abs(toneMapPbrNeutral(gray(x))[0] - x)).toBeLessThanOrEqual(0.04 + 1e-12);
    }
    // Highlights compress towards (but never above) 1.
    expect(toneMapPbrNeutral(gray(100))[0]).toBeLessThan(1);
    expect(toneMapPbrNeutral(gray(100))[0]).toBeGreaterThan(0.99);
  });

  it('reference values (independent NumPy evaluation of the Khronos / Hill reference code)', () => {
    const close = (got: RGB, want: V3): void => got.forEach((g, i) => expect(g).toBeCloseTo(want[i]!, 9));
    close(toneMapPbrNeutral([3, 1, 0.5]), [0.9763934426229508, 0.46795069791994065, 0.3408400117441882]);
    close(toneMapPbrNeutral([0.9, 0.3, 0.02]), [0.8411034482758621, 0.272777423274407, 0.0075586116070613454]);
    close(toneMapACES([0.18, 0.18, 0.18]), [0.10559124722893051, 0.10559124722893057, 0.10559019131645825]);
    close(toneMapACES([1, 0.5, 0.1]), [0.6388706820294097, 0.3838670460535018, 0.08220005358350266]);
    close(toneMapACES([4, 2, 1]), [0.928132447742561, 0.8110373439230668, 0.6699071744727977]);
  });

  it('toneMap multiplies by exposure and dispatches on the TONEMAP mode (default Reinhard)', () => {
    const c: V3 = [0.3, 0.9, 2.5];
    const e: V3 = [0.6, 1.8, 5];
    expect(toneMap(c, 2, TONEMAP_NONE)).toEqual(e);
    expect(toneMap(c, 2)).toEqual(toneMapReinhard(e));
    expect(toneMap(c, 2, TONEMAP_REINHARD)).toEqual(toneMapReinhard(e));
    expect(toneMap(c, 2, TONEMAP_ACES)).toEqual(toneMapACES(e));
    expect(toneMap(c, 2, TONEMAP_PBR_NEUTRAL)).toEqual(toneMapPbrNeutral(e));
  });
});

describe('sRGB transfer (IEC 61966-2-1)', () => {
  it('round-trips within 1e-6 both ways', () => {
    for (let i = 0; i <= 10000; i++) {
      const x = i / 10000;
      expect(Math.abs(srgbToLinear(linearToSrgb(x)) - x)).toBeLessThan(1e-6);
      expect(Math.abs(linearToSrgb(srgbToLinear(x)) - x)).toBeLessThan(1e-6);
    }
  });

  it('known values and a continuous piecewise join', () => {
    expect(linearToSrgb(0.5)).toBeCloseTo(0.7354, 4);
    expect(srgbToLinear(0.5)).toBeCloseTo(0.214, 3);
    expect(linearToSrgb(0)).toBe(0);
    expect(linearToSrgb(1)).toBeCloseTo(1, 12);
    expect(srgbToLinear(1)).toBeCloseTo(1, 12);
    expect(linearToSrgb(0.002)).toBeCloseTo(0.002 * 12.92, 12); // linear segment
    expect(Math.abs(linearToSrgb(0.0031308) - linearToSrgb(0.0031308 + 1e-9))).toBeLessThan(1e-6);
    expect(Math.abs(srgbToLinear(0.04045) - srgbToLinear(0.04045 + 1e-9))).toBeLessThan(1e-6);
  });
});

describe('cookTorranceTerms (brdf/terms.glsl)', () => {
  it('diffuse + specular is cookTorrance; k_d = (1 − F)(1 − metallic); D and G are the named functions', async () => {
    const { cookTorranceTerms, cookTorrance, distributionGGX, geometrySmith } = await import('../../../src/math/brdf');
    const N: [number, number, number] = [0, 0, 1];
    const V: [number, number, number] = [0.3, 0, Math.sqrt(1 - 0.09)];
    for (const L of [[0, 0.6, 0.8], [-0.6, 0, 0.8], [0.8, 0, -0.6]] as [number, number, number][]) {
      for (const metallic of [0, 0.5, 1]) {
        const t = cookTorranceTerms(N, V, L, [0.7, 0.5, 0.3], metallic, 0.4);
        const ct = cookTorrance(N, V, L, [0.7, 0.5, 0.3], metallic, 0.4);
        for (let i = 0; i < 3; i++) {
          expect(t.diffuse[i] + t.specular[i]).toBeCloseTo(ct[i], 12);
          expect(t.kd[i]).toBeCloseTo((1 - t.F[i]) * (1 - metallic), 12);
        }
        expect(t.D).toBeCloseTo(distributionGGX(t.NdotH, 0.4), 12);
        expect(t.G).toBeCloseTo(geometrySmith(t.NdotV, t.NdotL, 0.4), 12);
      }
    }
  });
});
