#version 300 es
// Contact-shadow depth pass: opacity 1 − height for the part nearest the floor, so what touches
// the floor is darkest and what floats higher fades out (model-viewer's Shadow.ts writes
// alpha = 1 − depth the same way). The blur pass softens it afterwards.

precision highp float;

in float v_height;
out vec4 o_shadow;

void main() {
  float s = 1.0 - clamp(v_height, 0.0, 1.0);
  o_shadow = vec4(s * s, 0.0, 0.0, 1.0); // squared: the dark core hugs the contact
}
