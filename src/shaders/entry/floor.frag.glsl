#version 300 es
// The floor as a shadow catcher: premultiplied black with the contact shadow's opacity, blended
// over whatever is behind (the backdrop colour, the blurred environment, or a transparent embed's
// host page), so the floor has no edge of its own and only the shadow shows.

precision highp float;

uniform sampler2D u_contactShadow;
uniform float u_floorShadow; // opacity right under the model

in vec2 v_uv;
out vec4 o_color;

void main() {
  float s = texture(u_contactShadow, v_uv).r * u_floorShadow;
  o_color = vec4(0.0, 0.0, 0.0, s);
}
