// noise/simplex.glsl -- 3D simplex noise snoise(v) and its analytic gradient.
//
// Purpose
//   Ashima Arts' textureless 3D simplex noise, as in glsl-noise simplex/3d.glsl: cheaper than
//   classic noise in 3D (4 corners instead of 8), with no axis-aligned artefacts. snoiseGrad
//   returns the value and its exact first derivatives. Test-only (tests/glsl, not shipped):
//   no app shader uses simplex noise; it stays checked against glsl-noise and its CPU mirror
//   (tests/e2e/noise-parity.spec.ts) so a study can adopt it by moving the file back.
//
// Functions
//   float snoise(vec3 v)
//     in:  v  noise-space position (period 289 along the skewed lattice)
//     out: noise value, roughly in [-1, 1] (extrema about +-1.04), mean 0.
//     Body verbatim from the reference (tests/unit/glsl/noise/simplex.test.ts compares it with
//     node_modules/glsl-noise/simplex/3d.glsl, whitespace and comments ignored).
//   vec4 snoiseGrad(vec3 v)
//     out: vec4(value, d/dx, d/dy, d/dz); .x is computed by the same operations as snoise(v).
//     With x_k = v - corner_k, m_k = max(0.6 - |x_k|^2, 0) and g_k the corner gradients,
//       value = 42 * sum_k m_k^4 (g_k . x_k)
//       grad  = 42 * sum_k [ m_k^4 g_k - 8 m_k^3 (g_k . x_k) x_k ]
//     (the same derivative as Gustavson's later webgl-noise snoise(v, out gradient), which uses
//     0.5 and 105 instead of this version's 0.6 and 42).
//   Caveat of the reference kept for parity: with the kernel radius^2 0.6 a corner's kernel
//   has not quite reached 0 when the corner leaves the simplex, so the noise has small jumps
//   (up to about 5e-3) across simplex faces; the gradient is exact inside each simplex.
//
// Time: animate with snoise(p + offset) or snoise(vec3(p.xy, p.z + t)).
//
// Author / credit
//   snoise: Ian McEwan, Ashima Arts (maintainer ijm, lastmod 20110822), with Stefan Gustavson,
//   as published in the npm package glsl-noise. snoiseGrad: Patina, derived from that code.
// Licence of the algorithm / code: MIT -- Copyright (C) 2011 Ashima Arts
//   (node_modules/glsl-noise/LICENSE). Simplex noise: K. Perlin, "Noise hardware", SIGGRAPH
//   2001 course notes; S. Gustavson, "Simplex noise demystified", 2005.
// Reference
//   S. Gustavson, I. McEwan, "Efficient computational noise in GLSL", JGT 16(2), 2012;
//   https://github.com/ashima/webgl-noise (noise3D.glsl).
//
// Needs noise/common.glsl (included). GLSL ES 3.00; no state, no uniforms, no in/out.
// Mirror: src/math/noise.ts (snoise, snoiseGrad) -- change both together.

#ifndef NOISE_SIMPLEX_GLSL
#define NOISE_SIMPLEX_GLSL

#include "noise/common.glsl"

// Simplex noise (glsl-noise simplex/3d.glsl, verbatim)
float snoise(vec3 v)
  {
  const vec2  C = vec2(1.0/6.0, 1.0/3.0) ;
  const vec4  D = vec4(0.0, 0.5, 1.0, 2.0);

// First corner
  vec3 i  = floor(v + dot(v, C.yyy) );
  vec3 x0 =   v - i + dot(i, C.xxx) ;

// Other corners
  vec3 g = step(x0.yzx, x0.xyz);
  vec3 l = 1.0 - g;
  vec3 i1 = min( g.xyz, l.zxy );
  vec3 i2 = max( g.xyz, l.zxy );

  //   x0 = x0 - 0.0 + 0.0 * C.xxx;
  //   x1 = x0 - i1  + 1.0 * C.xxx;
  //   x2 = x0 - i2  + 2.0 * C.xxx;
  //   x3 = x0 - 1.0 + 3.0 * C.xxx;
  vec3 x1 = x0 - i1 + C.xxx;
  vec3 x2 = x0 - i2 + C.yyy; // 2.0*C.x = 1/3 = C.y
  vec3 x3 = x0 - D.yyy;      // -1.0+3.0*C.x = -0.5 = -D.y

// Permutations
  i = mod289(i);
  vec4 p = permute( permute( permute(
             i.z + vec4(0.0, i1.z, i2.z, 1.0 ))
           + i.y + vec4(0.0, i1.y, i2.y, 1.0 ))
           + i.x + vec4(0.0, i1.x, i2.x, 1.0 ));

// Gradients: 7x7 points over a square, mapped onto an octahedron.
// The ring size 17*17 = 289 is close to a multiple of 49 (49*6 = 294)
  float n_ = 0.142857142857; // 1.0/7.0
  vec3  ns = n_ * D.wyz - D.xzx;

  vec4 j = p - 49.0 * floor(p * ns.z * ns.z);  //  mod(p,7*7)

  vec4 x_ = floor(j * ns.z);
  vec4 y_ = floor(j - 7.0 * x_ );    // mod(j,N)

  vec4 x = x_ *ns.x + ns.yyyy;
  vec4 y = y_ *ns.x + ns.yyyy;
  vec4 h = 1.0 - abs(x) - abs(y);

  vec4 b0 = vec4( x.xy, y.xy );
  vec4 b1 = vec4( x.zw, y.zw );

  //vec4 s0 = vec4(lessThan(b0,0.0))*2.0 - 1.0;
  //vec4 s1 = vec4(lessThan(b1,0.0))*2.0 - 1.0;
  vec4 s0 = floor(b0)*2.0 + 1.0;
  vec4 s1 = floor(b1)*2.0 + 1.0;
  vec4 sh = -step(h, vec4(0.0));

  vec4 a0 = b0.xzyw + s0.xzyw*sh.xxyy ;
  vec4 a1 = b1.xzyw + s1.xzyw*sh.zzww ;

  vec3 p0 = vec3(a0.xy,h.x);
  vec3 p1 = vec3(a0.zw,h.y);
  vec3 p2 = vec3(a1.xy,h.z);
  vec3 p3 = vec3(a1.zw,h.w);

//Normalise gradients
  vec4 norm = taylorInvSqrt(vec4(dot(p0,p0), dot(p1,p1), dot(p2, p2), dot(p3,p3)));
  p0 *= norm.x;
  p1 *= norm.y;
  p2 *= norm.z;
  p3 *= norm.w;

// Mix final noise value
  vec4 m = max(0.6 - vec4(dot(x0,x0), dot(x1,x1), dot(x2,x2), dot(x3,x3)), 0.0);
  m = m * m;
  return 42.0 * dot( m*m, vec4( dot(p0,x0), dot(p1,x1),
                                dot(p2,x2), dot(p3,x3) ) );
  }

// Simplex noise and its gradient: vec4(snoise(v), grad snoise(v)).
vec4 snoiseGrad(vec3 v)
  {
  const vec2  C = vec2(1.0/6.0, 1.0/3.0) ;
  const vec4  D = vec4(0.0, 0.5, 1.0, 2.0);

// First corner
  vec3 i  = floor(v + dot(v, C.yyy) );
  vec3 x0 =   v - i + dot(i, C.xxx) ;

// Other corners
  vec3 g = step(x0.yzx, x0.xyz);
  vec3 l = 1.0 - g;
  vec3 i1 = min( g.xyz, l.zxy );
  vec3 i2 = max( g.xyz, l.zxy );

  //   x0 = x0 - 0.0 + 0.0 * C.xxx;
  //   x1 = x0 - i1  + 1.0 * C.xxx;
  //   x2 = x0 - i2  + 2.0 * C.xxx;
  //   x3 = x0 - 1.0 + 3.0 * C.xxx;
  vec3 x1 = x0 - i1 + C.xxx;
  vec3 x2 = x0 - i2 + C.yyy; // 2.0*C.x = 1/3 = C.y
  vec3 x3 = x0 - D.yyy;      // -1.0+3.0*C.x = -0.5 = -D.y

// Permutations
  i = mod289(i);
  vec4 p = permute( permute( permute(
             i.z + vec4(0.0, i1.z, i2.z, 1.0 ))
           + i.y + vec4(0.0, i1.y, i2.y, 1.0 ))
           + i.x + vec4(0.0, i1.x, i2.x, 1.0 ));

// Gradients: 7x7 points over a square, mapped onto an octahedron.
// The ring size 17*17 = 289 is close to a multiple of 49 (49*6 = 294)
  float n_ = 0.142857142857; // 1.0/7.0
  vec3  ns = n_ * D.wyz - D.xzx;

  vec4 j = p - 49.0 * floor(p * ns.z * ns.z);  //  mod(p,7*7)

  vec4 x_ = floor(j * ns.z);
  vec4 y_ = floor(j - 7.0 * x_ );    // mod(j,N)

  vec4 x = x_ *ns.x + ns.yyyy;
  vec4 y = y_ *ns.x + ns.yyyy;
  vec4 h = 1.0 - abs(x) - abs(y);

  vec4 b0 = vec4( x.xy, y.xy );
  vec4 b1 = vec4( x.zw, y.zw );

  //vec4 s0 = vec4(lessThan(b0,0.0))*2.0 - 1.0;
  //vec4 s1 = vec4(lessThan(b1,0.0))*2.0 - 1.0;
  vec4 s0 = floor(b0)*2.0 + 1.0;
  vec4 s1 = floor(b1)*2.0 + 1.0;
  vec4 sh = -step(h, vec4(0.0));

  vec4 a0 = b0.xzyw + s0.xzyw*sh.xxyy ;
  vec4 a1 = b1.xzyw + s1.xzyw*sh.zzww ;

  vec3 p0 = vec3(a0.xy,h.x);
  vec3 p1 = vec3(a0.zw,h.y);
  vec3 p2 = vec3(a1.xy,h.z);
  vec3 p3 = vec3(a1.zw,h.w);

//Normalise gradients
  vec4 norm = taylorInvSqrt(vec4(dot(p0,p0), dot(p1,p1), dot(p2, p2), dot(p3,p3)));
  p0 *= norm.x;
  p1 *= norm.y;
  p2 *= norm.z;
  p3 *= norm.w;

// Mix final noise value, and its gradient (Patina)
  vec4 m0 = max(0.6 - vec4(dot(x0,x0), dot(x1,x1), dot(x2,x2), dot(x3,x3)), 0.0);
  vec4 m2 = m0 * m0;
  vec4 m4 = m2 * m2;
  vec4 pdotx = vec4(dot(p0,x0), dot(p1,x1), dot(p2,x2), dot(p3,x3));
  // d/dv m_k^4 = 4 m_k^3 * (-2 x_k); the clamp at 0 is C3, so no special case.
  vec4 temp = m2 * m0 * pdotx;
  vec3 gradient = -8.0 * (temp.x * x0 + temp.y * x1 + temp.z * x2 + temp.w * x3);
  gradient += m4.x * p0 + m4.y * p1 + m4.z * p2 + m4.w * p3;
  return 42.0 * vec4(dot(m4, pdotx), gradient);
  }

#endif // NOISE_SIMPLEX_GLSL
