#version 330 core
// Lines are unlit: their colour is their meaning (axes, grid).
in vec4 color;
out vec4 fragColor;

void main() { fragColor = color; }
