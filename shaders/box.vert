#version 330 core
// One instance per box: the unit cube [-1, 1]^3 scaled by the half extents and posed.
layout(location = 0) in vec3 cubePosition;
layout(location = 1) in vec3 cubeNormal;
layout(location = 2) in mat4 boxModel;  // pose · diag(half extents); uses locations 2..5
layout(location = 6) in vec4 boxColor;

uniform mat4 viewProjection;

out vec3 worldNormal;
out vec4 color;

void main() {
    // A face normal lies along one cube axis, so the scaled axis keeps its direction.
    worldNormal = normalize(mat3(boxModel) * cubeNormal);
    color = boxColor;
    gl_Position = viewProjection * boxModel * vec4(cubePosition, 1.0);
}
