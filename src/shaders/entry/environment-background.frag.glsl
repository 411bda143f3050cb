#version 300 es
// The environment behind the model (backgroundMode=environment): the direction through each
// pixel, looked up in a rough mip of the prefiltered cube (blurred so it does not compete with
// the model), then the same intensity, exposure, tone mapping and sRGB encoding as the mesh.
//   u_inverseViewProjection clip → world, u_cameraPosition, u_viewport (x, y, width, height),
//   u_environmentRotation world → environment frame, u_backgroundLod the mip read.

precision highp float;

#include "common/color.glsl"
#include "common/tonemap.glsl"

uniform samplerCube u_environmentSpecular;
uniform mat4 u_inverseViewProjection;
uniform vec3 u_cameraPosition;
uniform vec4 u_viewport;
uniform mat3 u_environmentRotation;
uniform float u_backgroundLod;
uniform float u_environmentIntensity;
uniform float u_exposure;

out vec4 fragColor;

void main() {
  vec2 ndc = (gl_FragCoord.xy - u_viewport.xy) / u_viewport.zw * 2.0 - 1.0;
  vec4 far = u_inverseViewProjection * vec4(ndc, 1.0, 1.0);
  vec3 d = normalize(far.xyz / far.w - u_cameraPosition);
  vec3 c = textureLod(u_environmentSpecular, u_environmentRotation * d, u_backgroundLod).rgb * u_environmentIntensity;
  fragColor = vec4(linearToSrgb(toneMap(c, u_exposure)), 1.0);
}
