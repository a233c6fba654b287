#version 330 core
// Lambert + ambient from one directional light; `unlit` gives the exact box colour (tests).
in vec3 worldNormal;
in vec4 color;

uniform vec3 towardsLight;  // unit, world
uniform float ambient;
uniform bool unlit;

out vec4 fragColor;

void main() {
    if (unlit) {
        fragColor = color;
        return;
    }
    float diffuse = max(dot(normalize(worldNormal), towardsLight), 0.0);
    fragColor = vec4(color.rgb * (ambient + (1.0 - ambient) * diffuse), color.a);
}
