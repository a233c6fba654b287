#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec4 vertexColor;

uniform mat4 viewProjection;

out vec4 color;

void main() {
    color = vertexColor;
    gl_Position = viewProjection * vec4(position, 1.0);
}
