// bump/perturb.glsl -- two ways to turn a height field into a shading normal.
//
// bumpNormalAnalytic(N, g, s): the surface gradient method. g is the height's gradient in a
//   space aligned with the surface frame (object / world space here); its tangential part
//   tilts the normal: N' = normalize(N - s (g - (g.N) N)).
//   Reference: S. Gustavson & I. McEwan, psrdnoise (2022), "bump mapping by gradient";
//   M. Mikkelsen, "Bump Mapping Unparametrized Surfaces on the GPU" (2010).
//
// bumpNormalSurfaceGradient(N, P, dhdx, dhdy, s): the same from screen-space derivatives of
//   the height (used for UV noise space, where the gradient is not in surface units).
//   Reference: Mikkelsen 2010, eq. 2-4.
//
// bumpNormalThesis(N, P, p, hc, hl, hr, hd, hu, s): the thesis' method, literally: neighbours
//   p -/+ dFdx(p), p -/+ dFdy(p) get their height as z, v1 = right - left, v2 = up - down,
//   normal = cross(v1, v2) in the frame (screen x, screen y, N), taken back by the TBN
//   built from dFdx/dFdy of the position. Reference: thesis 3.2.2; ../shared/bench
//   CONTRACT.md section 5 (`corrosion`).

#ifndef BUMP_PERTURB_GLSL
#define BUMP_PERTURB_GLSL

vec3 bumpNormalAnalytic(vec3 N, vec3 g, float strength) {
  vec3 tangential = g - dot(g, N) * N;
  return normalize(N - strength * tangential);
}

vec3 bumpNormalSurfaceGradient(vec3 N, vec3 P, float dhdx, float dhdy, float strength) {
  vec3 sigmaX = dFdx(P);
  vec3 sigmaY = dFdy(P);
  vec3 r1 = cross(sigmaY, N);
  vec3 r2 = cross(N, sigmaX);
  float det = dot(sigmaX, r1);
  vec3 surfaceGradient = (dhdx * r1 + dhdy * r2) / (abs(det) < 1e-20 ? 1e-20 : det);
  return normalize(N - strength * surfaceGradient);
}

// hl/hr: heights at p -/+ dFdx(p); hd/hu: at p -/+ dFdy(p).
vec3 bumpNormalThesis(vec3 N, vec3 P, vec3 p, float hl, float hr, float hd, float hu, float strength) {
  vec3 dpx = dFdx(p);
  vec3 dpy = dFdy(p);
  vec3 tx = vec3(2.0 * length(dpx), 0.0, strength * (hr - hl));
  vec3 ty = vec3(0.0, 2.0 * length(dpy), strength * (hu - hd));
  vec3 ex = dFdx(P);
  vec3 ey = dFdy(P);
  if (dot(ex, ex) < 1e-20 || dot(ey, ey) < 1e-20) return N;
  mat3 tbn = mat3(normalize(ex), normalize(ey), N); // columns; not re-orthogonalised (as the thesis)
  vec3 n = normalize(tbn * cross(tx, ty));
  return dot(n, N) < 0.0 ? -n : n; // mirrored screen frames (back faces) keep the outward side
}

#endif
