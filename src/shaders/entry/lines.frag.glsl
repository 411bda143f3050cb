#version 300 es
// Point and line primitives: unlit, the material's base colour (factor × texture × COLOR_0),
// as the glTF Sample Viewer shows lines without normals. Points are drawn round. The alpha mode
// as for triangles (glTF 2.0 §3.9.4): OPAQUE ignores alpha, MASK cuts at u_alphaCutoff, BLEND
// blends. No procedural layers: they need a surface (the page says so for files of points and
// lines only).

precision highp float;

#include "common/color.glsl"

#ifdef HAS_UV0
in vec2 v_uv0;
#endif
#ifdef HAS_COLOR_0
in vec4 v_color;
#endif

uniform vec4 u_baseColorFactor;
#ifdef HAS_BASECOLOR_MAP
uniform sampler2D u_baseColorMap;
#endif
uniform bool u_roundPoints;
uniform float u_alphaCutoff;

out vec4 fragColor;

void main() {
  if (u_roundPoints && length(gl_PointCoord - 0.5) > 0.5) discard;
  vec4 c = u_baseColorFactor;
#ifdef HAS_COLOR_0
  c *= v_color;
#endif
#if defined(HAS_BASECOLOR_MAP) && defined(HAS_UV0)
  c *= texture(u_baseColorMap, v_uv0); // an sRGB texture: decoded to linear by the sampler
#endif
#if ALPHA_MODE == ALPHA_MODE_MASK
  if (c.a < u_alphaCutoff) discard;
#endif
#if ALPHA_MODE != ALPHA_MODE_BLEND
  c.a = 1.0;
#endif
  fragColor = vec4(linearToSrgb(c.rgb) * c.a, c.a); // premultiplied, as the mesh pass
}
