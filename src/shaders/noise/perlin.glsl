// noise/perlin.glsl -- classic 3D Perlin noise cnoise(P) and its analytic gradient.
//
// Purpose
//   The noise of the thesis (chapter 1) and of the benchmark contract (CONTRACT.md section 7):
//   Stefan Gustavson's textureless classic 3D noise, plus cnoiseGrad, the same function with
//   its exact first derivatives (bump mapping without finite differences).
//
// Functions
//   float cnoise(vec3 P, vec3 shift)
//     in:  P      noise-space position (lattice spacing 1; period 289 in x, y and z)
//          shift  lattice shift: integers in [0, 289) (the seed, see noise/field.glsl);
//                 vec3(0.0) is glsl-noise's cnoise(P), bit for bit
//     out: noise value, roughly in [-1, 1]: random samples rarely leave [-1.1, 1.1] (max
//          |cnoise| over 10^6 random points: 1.1006), the extrema reach about +-1.13; mean 0,
//          exactly 0 at every integer lattice point, C2 continuous. Clamp if you need [-1, 1].
//     The body is the reference's, character for character, except `floor(P) + shift` in its
//     first statement (tests/unit/shaders/noise/perlin.test.ts compares it with
//     node_modules/glsl-noise/classic/3d.glsl, whitespace and comments ignored;
//     tests/e2e/noise-parity.spec.ts checks bit-identity on the GPU at shift 0).
//   Why the seed is a lattice shift: the noise is periodic with period 289, so moving the
//     integer cell coordinate by an integer vector k before mod289 gives cnoise(P + k) exactly
//     (integers below 2^24 are exact in float32) while fract(P), and with it every bit of the
//     position inside the cell, is untouched. Adding k (or any large offset) to P itself would
//     grow |P| and cost fractional bits: at |P| ~ 4e4 float32 keeps 2^-8 of a cell.
//   vec4 cnoiseGrad(vec3 P, vec3 shift)
//     out: vec4(value, d/dx, d/dy, d/dz). .x is computed by the statements of cnoise (same
//          value). Derivation: inside the lattice cell of P the noise is
//            2.2 * trilinear(n_ijk; u),  n_ijk = dot(g_ijk, fract(P) - ijk),  u = fade(fract(P)),
//          so, with grad n_ijk = g_ijk (constant in the cell) and the product rule,
//            grad = 2.2 * ( trilinear(g_ijk; u) + fadeDerivative(fract(P)) * dT/du ),
//          fadeDerivative(t) = 30 t^2 (t - 1)^2, dT/du_x = n_yz.y - n_yz.x,
//          dT/du_y = mix(n_z.z - n_z.x, n_z.w - n_z.y, u_x), dT/du_z = bilinear(n_ij1 - n_ij0).
//          Costs about 1.5 cnoise; replaces the 4 to 6 cnoise calls of finite differences.
//   vec4 pnoiseGrad(vec3 P, vec3 rep)
//     the periodic noise of glsl-noise (periodic/3d.glsl pnoise: the integer cell taken mod rep
//     before the hash, rep integers) with the same gradient: period rep in x, y and z, and
//     equal to cnoiseGrad(P, 0) wherever floor(P) + 1 < rep componentwise (P >= 0). It fills
//     the tiled volume of the fast noise (render/noise-volume/, noise/tiled.glsl).
//   vec4 latticeNoiseGrad(vec3 Pi0, vec3 Pi1, vec3 Pf0)
//     the part both share, from the corner cells Pi0, Pi1 and fract(P): the statements of
//     cnoise after its first two, unchanged (tests/unit/shaders/noise/perlin.test.ts).
//
// Time: the noise has no time argument; animate with cnoise(p + offset, shift) or
//   cnoise(vec3(p.xy, p.z + t), shift) (the thesis' extra dimension for time, Figure 8).
//
// Author / credit
//   cnoise: Stefan Gustavson (stefan.gustavson@liu.se), version 2011-10-11, with Ian McEwan
//   (Ashima Arts) for the permutation and gradient selection; as published in the npm
//   package glsl-noise, classic/3d.glsl. cnoiseGrad: Patina, derived from that code.
// Licence of the algorithm / code: MIT -- Copyright (C) 2011 Stefan Gustavson
//   (node_modules/glsl-noise/LICENSE). Classic noise: K. Perlin, "An image synthesizer",
//   SIGGRAPH 1985, and "Improving noise", SIGGRAPH 2002 (quintic fade).
// Reference
//   S. Gustavson, I. McEwan, "Efficient computational noise in GLSL", JGT 16(2), 2012;
//   https://github.com/ashima/webgl-noise (classicnoise3D.glsl).
//
// Needs noise/common.glsl (included). GLSL ES 3.00; no state, no uniforms, no in/out.
// Mirror: src/math/noise.ts (cnoise, cnoiseGrad) -- change both together.

#ifndef NOISE_PERLIN_GLSL
#define NOISE_PERLIN_GLSL

#include "noise/common.glsl"

// Classic Perlin noise (glsl-noise classic/3d.glsl, verbatim but for `+ shift`)
float cnoise(vec3 P, vec3 shift)
{
  vec3 Pi0 = floor(P) + shift; // Integer part for indexing
  vec3 Pi1 = Pi0 + vec3(1.0); // Integer part + 1
  Pi0 = mod289(Pi0);
  Pi1 = mod289(Pi1);
  vec3 Pf0 = fract(P); // Fractional part for interpolation
  vec3 Pf1 = Pf0 - vec3(1.0); // Fractional part - 1.0
  vec4 ix = vec4(Pi0.x, Pi1.x, Pi0.x, Pi1.x);
  vec4 iy = vec4(Pi0.yy, Pi1.yy);
  vec4 iz0 = Pi0.zzzz;
  vec4 iz1 = Pi1.zzzz;

  vec4 ixy = permute(permute(ix) + iy);
  vec4 ixy0 = permute(ixy + iz0);
  vec4 ixy1 = permute(ixy + iz1);

  vec4 gx0 = ixy0 * (1.0 / 7.0);
  vec4 gy0 = fract(floor(gx0) * (1.0 / 7.0)) - 0.5;
  gx0 = fract(gx0);
  vec4 gz0 = vec4(0.5) - abs(gx0) - abs(gy0);
  vec4 sz0 = step(gz0, vec4(0.0));
  gx0 -= sz0 * (step(0.0, gx0) - 0.5);
  gy0 -= sz0 * (step(0.0, gy0) - 0.5);

  vec4 gx1 = ixy1 * (1.0 / 7.0);
  vec4 gy1 = fract(floor(gx1) * (1.0 / 7.0)) - 0.5;
  gx1 = fract(gx1);
  vec4 gz1 = vec4(0.5) - abs(gx1) - abs(gy1);
  vec4 sz1 = step(gz1, vec4(0.0));
  gx1 -= sz1 * (step(0.0, gx1) - 0.5);
  gy1 -= sz1 * (step(0.0, gy1) - 0.5);

  vec3 g000 = vec3(gx0.x,gy0.x,gz0.x);
  vec3 g100 = vec3(gx0.y,gy0.y,gz0.y);
  vec3 g010 = vec3(gx0.z,gy0.z,gz0.z);
  vec3 g110 = vec3(gx0.w,gy0.w,gz0.w);
  vec3 g001 = vec3(gx1.x,gy1.x,gz1.x);
  vec3 g101 = vec3(gx1.y,gy1.y,gz1.y);
  vec3 g011 = vec3(gx1.z,gy1.z,gz1.z);
  vec3 g111 = vec3(gx1.w,gy1.w,gz1.w);

  vec4 norm0 = taylorInvSqrt(vec4(dot(g000, g000), dot(g010, g010), dot(g100, g100), dot(g110, g110)));
  g000 *= norm0.x;
  g010 *= norm0.y;
  g100 *= norm0.z;
  g110 *= norm0.w;
  vec4 norm1 = taylorInvSqrt(vec4(dot(g001, g001), dot(g011, g011), dot(g101, g101), dot(g111, g111)));
  g001 *= norm1.x;
  g011 *= norm1.y;
  g101 *= norm1.z;
  g111 *= norm1.w;

  float n000 = dot(g000, Pf0);
  float n100 = dot(g100, vec3(Pf1.x, Pf0.yz));
  float n010 = dot(g010, vec3(Pf0.x, Pf1.y, Pf0.z));
  float n110 = dot(g110, vec3(Pf1.xy, Pf0.z));
  float n001 = dot(g001, vec3(Pf0.xy, Pf1.z));
  float n101 = dot(g101, vec3(Pf1.x, Pf0.y, Pf1.z));
  float n011 = dot(g011, vec3(Pf0.x, Pf1.yz));
  float n111 = dot(g111, Pf1);

  vec3 fade_xyz = fade(Pf0);
  vec4 n_z = mix(vec4(n000, n100, n010, n110), vec4(n001, n101, n011, n111), fade_xyz.z);
  vec2 n_yz = mix(n_z.xy, n_z.zw, fade_xyz.y);
  float n_xyz = mix(n_yz.x, n_yz.y, fade_xyz.x);
  return 2.2 * n_xyz;
}

// The value and gradient of classic noise in the cell with corners Pi0, Pi1 at Pf0 = fract(P):
// cnoise's statements after its cell setup, then the gradient.
vec4 latticeNoiseGrad(vec3 Pi0, vec3 Pi1, vec3 Pf0)
{
  Pi0 = mod289(Pi0);
  Pi1 = mod289(Pi1);
  vec3 Pf1 = Pf0 - vec3(1.0); // Fractional part - 1.0
  vec4 ix = vec4(Pi0.x, Pi1.x, Pi0.x, Pi1.x);
  vec4 iy = vec4(Pi0.yy, Pi1.yy);
  vec4 iz0 = Pi0.zzzz;
  vec4 iz1 = Pi1.zzzz;

  vec4 ixy = permute(permute(ix) + iy);
  vec4 ixy0 = permute(ixy + iz0);
  vec4 ixy1 = permute(ixy + iz1);

  vec4 gx0 = ixy0 * (1.0 / 7.0);
  vec4 gy0 = fract(floor(gx0) * (1.0 / 7.0)) - 0.5;
  gx0 = fract(gx0);
  vec4 gz0 = vec4(0.5) - abs(gx0) - abs(gy0);
  vec4 sz0 = step(gz0, vec4(0.0));
  gx0 -= sz0 * (step(0.0, gx0) - 0.5);
  gy0 -= sz0 * (step(0.0, gy0) - 0.5);

  vec4 gx1 = ixy1 * (1.0 / 7.0);
  vec4 gy1 = fract(floor(gx1) * (1.0 / 7.0)) - 0.5;
  gx1 = fract(gx1);
  vec4 gz1 = vec4(0.5) - abs(gx1) - abs(gy1);
  vec4 sz1 = step(gz1, vec4(0.0));
  gx1 -= sz1 * (step(0.0, gx1) - 0.5);
  gy1 -= sz1 * (step(0.0, gy1) - 0.5);

  vec3 g000 = vec3(gx0.x,gy0.x,gz0.x);
  vec3 g100 = vec3(gx0.y,gy0.y,gz0.y);
  vec3 g010 = vec3(gx0.z,gy0.z,gz0.z);
  vec3 g110 = vec3(gx0.w,gy0.w,gz0.w);
  vec3 g001 = vec3(gx1.x,gy1.x,gz1.x);
  vec3 g101 = vec3(gx1.y,gy1.y,gz1.y);
  vec3 g011 = vec3(gx1.z,gy1.z,gz1.z);
  vec3 g111 = vec3(gx1.w,gy1.w,gz1.w);

  vec4 norm0 = taylorInvSqrt(vec4(dot(g000, g000), dot(g010, g010), dot(g100, g100), dot(g110, g110)));
  g000 *= norm0.x;
  g010 *= norm0.y;
  g100 *= norm0.z;
  g110 *= norm0.w;
  vec4 norm1 = taylorInvSqrt(vec4(dot(g001, g001), dot(g011, g011), dot(g101, g101), dot(g111, g111)));
  g001 *= norm1.x;
  g011 *= norm1.y;
  g101 *= norm1.z;
  g111 *= norm1.w;

  float n000 = dot(g000, Pf0);
  float n100 = dot(g100, vec3(Pf1.x, Pf0.yz));
  float n010 = dot(g010, vec3(Pf0.x, Pf1.y, Pf0.z));
  float n110 = dot(g110, vec3(Pf1.xy, Pf0.z));
  float n001 = dot(g001, vec3(Pf0.xy, Pf1.z));
  float n101 = dot(g101, vec3(Pf1.x, Pf0.y, Pf1.z));
  float n011 = dot(g011, vec3(Pf0.x, Pf1.yz));
  float n111 = dot(g111, Pf1);

  vec3 fade_xyz = fade(Pf0);
  vec4 n_z = mix(vec4(n000, n100, n010, n110), vec4(n001, n101, n011, n111), fade_xyz.z);
  vec2 n_yz = mix(n_z.xy, n_z.zw, fade_xyz.y);
  float n_xyz = mix(n_yz.x, n_yz.y, fade_xyz.x);

  // Gradient (Patina). Inside the cell, n_ijk(P) = dot(g_ijk, Pf0 - ijk) has gradient g_ijk;
  // n_xyz is their trilinear mix with weights fade_xyz = fade(Pf0), so by the product rule
  // grad n_xyz = (same mix of the g_ijk) + fadeDerivative(Pf0) * d(n_xyz)/d(fade_xyz).
  vec3 g_z00 = mix(g000, g001, fade_xyz.z);
  vec3 g_z10 = mix(g100, g101, fade_xyz.z);
  vec3 g_z01 = mix(g010, g011, fade_xyz.z);
  vec3 g_z11 = mix(g110, g111, fade_xyz.z);
  vec3 g_yz0 = mix(g_z00, g_z01, fade_xyz.y);
  vec3 g_yz1 = mix(g_z10, g_z11, fade_xyz.y);
  vec3 g_xyz = mix(g_yz0, g_yz1, fade_xyz.x);
  vec4 dn_z = vec4(n001, n101, n011, n111) - vec4(n000, n100, n010, n110);
  vec2 dn_yz = mix(dn_z.xy, dn_z.zw, fade_xyz.y);
  vec3 dn_dfade = vec3(n_yz.y - n_yz.x,
                       mix(n_z.z - n_z.x, n_z.w - n_z.y, fade_xyz.x),
                       mix(dn_yz.x, dn_yz.y, fade_xyz.x));
  vec3 gradient = g_xyz + fadeDerivative(Pf0) * dn_dfade;
  return 2.2 * vec4(n_xyz, gradient);
}

// Classic Perlin noise and its gradient: vec4(cnoise(P, shift), grad cnoise(P, shift)).
vec4 cnoiseGrad(vec3 P, vec3 shift)
{
  vec3 Pi0 = floor(P) + shift; // Integer part for indexing
  return latticeNoiseGrad(Pi0, Pi0 + vec3(1.0), fract(P));
}

// Periodic noise (glsl-noise pnoise, period rep) and its gradient.
vec4 pnoiseGrad(vec3 P, vec3 rep)
{
  vec3 Pi0 = mod(floor(P), rep); // Integer part, modulo period
  return latticeNoiseGrad(Pi0, mod(Pi0 + vec3(1.0), rep), fract(P));
}

#endif // NOISE_PERLIN_GLSL
