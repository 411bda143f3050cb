#version 300 es
// Depth pass of the vertex AO: only the depth buffer is written (a depth-only target).

precision highp float;

void main() {}
