#version 300 es
// Contact-shadow depth pass, drawn with the mesh vertex stage (entry/mesh.vert.glsl, so a skinned
// or animated model casts the shadow of its pose) under an orthographic camera from below the
// floor (render/floor/floor.ts contactShadowCamera): the depth test keeps, per texel, the part of
// the model nearest the floor, as model-viewer's Shadow.ts. Its opacity is 1 − its height above
// the floor in units of u_shadowHeight, so what touches the floor is darkest and what floats
// higher fades out (model-viewer writes alpha = 1 − depth the same way). The blur softens it.

precision highp float;

in vec3 v_worldPosition;
uniform vec4 u_floor; // (centreX, floorY, centreZ, halfSize)
uniform float u_shadowHeight;
out vec4 o_shadow;

void main() {
  float s = 1.0 - clamp((v_worldPosition.y - u_floor.y) / u_shadowHeight, 0.0, 1.0);
  o_shadow = vec4(s * s, 0.0, 0.0, 1.0); // squared: the dark core hugs the contact
}
