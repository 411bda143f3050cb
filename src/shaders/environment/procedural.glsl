// environment/procedural.glsl -- the procedural environments, as linear HDR radiance per
// direction (no image files). The ENVIRONMENT define picks one (ENVIRONMENT_STUDIO, _SKY, _SUNSET).
//
//   vec3 environmentRadiance(vec3 d)   d unit direction, +Y up; radiance, linear RGB
//   studio: a neutral vertical gradient (dark floor, grey walls, light ceiling) with four soft
//           boxes -- key (front left, high), fill (front right), rim (behind), overhead strip --
//           each an emissive rectangle with a smooth edge (softBox).
//   sky:    a Rayleigh-like zenith-to-horizon gradient, the thesis' fBm clouds (studies/clouds.glsl,
//           thesis Figure 4) projected on a cloud plane d.xz / d.y, a sun disc with a glow, and a
//           dim ground below the horizon.
//   sunset: a warm horizon under a deep blue zenith, a low orange sun, a few fBm cloud streaks.
// Reference: soft boxes as emissive quads, after three.js RoomEnvironment (lights as boxes) and
//   Filament's cmgen studio environments; clouds: thesis chapter 1 (fBm, Figure 4).

#ifndef ENVMAP_PROCEDURAL_GLSL
#define ENVMAP_PROCEDURAL_GLSL

#if ENVIRONMENT == ENVIRONMENT_SKY || ENVIRONMENT == ENVIRONMENT_SUNSET
#include "noise/fractal.glsl"
#include "studies/clouds.glsl"
#endif

// A rectangle of half sizes (hx, hy) in the plane at unit distance along c, facing the origin.
// Radiance `power` inside, a smooth fall-off of width `edge` (plane units) around it.
float softBox(vec3 d, vec3 c, vec3 up, vec2 halfSize, float edge) {
  float along = dot(d, c);
  if (along <= 0.0) return 0.0;
  vec3 q = d / along - c;
  vec3 right = normalize(cross(up, c));
  vec3 top = cross(c, right);
  vec2 xy = abs(vec2(dot(q, right), dot(q, top)));
  vec2 inside = 1.0 - smoothstep(halfSize - edge, halfSize + edge, xy);
  return inside.x * inside.y;
}

vec3 studioEnvironment(vec3 d) {
  float y = d.y;
  vec3 floorColor = vec3(0.06);
  vec3 wallColor = vec3(0.22);
  vec3 ceilingColor = vec3(0.40);
  vec3 c = mix(floorColor, wallColor, smoothstep(-0.35, 0.05, y));
  c = mix(c, ceilingColor, smoothstep(0.2, 0.9, y));
  const vec3 UP = vec3(0.0, 1.0, 0.0);
  c += 9.0 * softBox(d, normalize(vec3(-0.75, 0.55, 0.6)), UP, vec2(0.38, 0.5), 0.08);   // key
  c += 2.5 * softBox(d, normalize(vec3(0.9, 0.15, 0.45)), UP, vec2(0.3, 0.6), 0.1);      // fill
  c += 6.0 * softBox(d, normalize(vec3(0.25, 0.35, -1.0)), UP, vec2(0.12, 0.7), 0.05);   // rim
  c += 4.0 * softBox(d, vec3(0.0, 1.0, 0.0), vec3(0.0, 0.0, 1.0), vec2(0.7, 0.16), 0.05); // overhead strip
  return c;
}

#if ENVIRONMENT == ENVIRONMENT_SKY || ENVIRONMENT == ENVIRONMENT_SUNSET
// The thesis' cloud layer over a sky gradient; `sun` the unit direction to the sun.
vec3 cloudySky(vec3 d, vec3 zenith, vec3 horizon, vec3 cloud, float cover, vec3 sun, vec3 sunColor, float sunSize) {
  float up = max(d.y, 0.0);
  vec3 sky = mix(horizon, zenith, pow(up, 0.45));
  if (d.y > 0.02) {
    vec3 p = vec3(d.x / d.y, 0.0, d.z / d.y) * 0.35;
    float f = fbm(p, 4.0, 0.5, 0.5, 2.0, 5);
    vec3 withClouds = cloudsColor(f, sky, cloud, cover, 0.5);
    sky = mix(sky, withClouds, smoothstep(0.02, 0.25, d.y)); // clouds thin out towards the horizon
  }
  float cosSun = dot(d, sun);
  sky += sunColor * (smoothstep(cos(sunSize * 1.3), cos(sunSize), cosSun) * 40.0 + pow(max(cosSun, 0.0), 64.0) * 1.5);
  vec3 ground = horizon * 0.25;
  return mix(ground, sky, smoothstep(-0.04, 0.0, d.y));
}

vec3 skyEnvironment(vec3 d) {
  vec3 sun = normalize(vec3(-0.5, 0.6, 0.55));
  return cloudySky(d, vec3(0.12, 0.28, 0.75), vec3(0.65, 0.78, 0.95), vec3(1.1), 0.45, sun, vec3(1.0, 0.93, 0.8), 0.04);
}

vec3 sunsetEnvironment(vec3 d) {
  vec3 sun = normalize(vec3(-0.6, 0.1, 0.8)); // low, in front of the default camera
  return cloudySky(d, vec3(0.05, 0.08, 0.25), vec3(1.1, 0.45, 0.15), vec3(0.55, 0.3, 0.3), 0.3, sun, vec3(1.0, 0.55, 0.2), 0.05);
}

#endif

// Only the picked environment's code is compiled (the noise only for the skies).
vec3 environmentRadiance(vec3 d) {
#if ENVIRONMENT == ENVIRONMENT_SKY
  return skyEnvironment(d);
#elif ENVIRONMENT == ENVIRONMENT_SUNSET
  return sunsetEnvironment(d);
#else
  return studioEnvironment(d);
#endif
}

#endif
