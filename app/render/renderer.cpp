#include "render/renderer.hpp"

#include <glad/gl.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

#include "gl_program.hpp"
#include "shader_sources.hpp"

namespace rfem::render {
namespace {

struct CubeVertex {
    float position[3];
    float normal[3];
};

// 6 faces × 2 counter-clockwise triangles of the cube [-1, 1]^3.
std::vector<CubeVertex> unitCube() {
    std::vector<CubeVertex> vertices;
    for (int axis = 0; axis < 3; ++axis) {
        for (int sign : {-1, 1}) {
            const int u = (axis + 1) % 3, v = (axis + 2) % 3;
            const auto corner = [&](float a, float b) {
                CubeVertex c{};
                c.position[axis] = static_cast<float>(sign);
                // orient (u, v) so that u × v points along the outward normal
                c.position[u] = a * static_cast<float>(sign);
                c.position[v] = b;
                c.normal[axis] = static_cast<float>(sign);
                return c;
            };
            const CubeVertex quad[4] = {corner(-1, -1), corner(1, -1), corner(1, 1), corner(-1, 1)};
            for (int i : {0, 1, 2, 0, 2, 3}) vertices.push_back(quad[i]);
        }
    }
    return vertices;
}

struct BoxInstance {
    float model[16];  // column-major pose · diag(half extents)
    float color[4];
};

struct LineVertex {
    float position[3];
    float color[4];
};

std::array<float, 16> toFloat(const Eigen::Matrix4d& m) {
    std::array<float, 16> out{};
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) out[4 * c + r] = static_cast<float>(m(r, c));
    return out;
}

}  // namespace

struct Renderer::Gpu {
    GlProgram boxProgram{"box.vert", shaderSource("box.vert"), "box.frag", shaderSource("box.frag")};
    GlProgram lineProgram{"line.vert", shaderSource("line.vert"), "line.frag", shaderSource("line.frag")};
    GLuint boxVao = 0, cubeBuffer = 0, instanceBuffer = 0;
    GLuint lineVao = 0, lineBuffer = 0;
    GLsizei cubeVertexCount = 0;
    std::vector<BoxInstance> instances;  // reused between frames
    std::vector<LineVertex> lineVertices;

    Gpu() {
        const std::vector<CubeVertex> cube = unitCube();
        cubeVertexCount = static_cast<GLsizei>(cube.size());
        glGenVertexArrays(1, &boxVao);
        glBindVertexArray(boxVao);
        glGenBuffers(1, &cubeBuffer);
        glBindBuffer(GL_ARRAY_BUFFER, cubeBuffer);
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(cube.size() * sizeof(CubeVertex)), cube.data(),
                     GL_STATIC_DRAW);
        glEnableVertexAttribArray(0);
        glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(CubeVertex),
                              reinterpret_cast<void*>(offsetof(CubeVertex, position)));
        glEnableVertexAttribArray(1);
        glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(CubeVertex),
                              reinterpret_cast<void*>(offsetof(CubeVertex, normal)));
        glGenBuffers(1, &instanceBuffer);
        glBindBuffer(GL_ARRAY_BUFFER, instanceBuffer);
        for (GLuint column = 0; column < 4; ++column) {
            glEnableVertexAttribArray(2 + column);
            glVertexAttribPointer(2 + column, 4, GL_FLOAT, GL_FALSE, sizeof(BoxInstance),
                                  reinterpret_cast<void*>(offsetof(BoxInstance, model) + column * 4 * sizeof(float)));
            glVertexAttribDivisor(2 + column, 1);
        }
        glEnableVertexAttribArray(6);
        glVertexAttribPointer(6, 4, GL_FLOAT, GL_FALSE, sizeof(BoxInstance),
                              reinterpret_cast<void*>(offsetof(BoxInstance, color)));
        glVertexAttribDivisor(6, 1);

        glGenVertexArrays(1, &lineVao);
        glBindVertexArray(lineVao);
        glGenBuffers(1, &lineBuffer);
        glBindBuffer(GL_ARRAY_BUFFER, lineBuffer);
        glEnableVertexAttribArray(0);
        glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(LineVertex),
                              reinterpret_cast<void*>(offsetof(LineVertex, position)));
        glEnableVertexAttribArray(1);
        glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(LineVertex),
                              reinterpret_cast<void*>(offsetof(LineVertex, color)));
        glBindVertexArray(0);
    }

    ~Gpu() {
        const GLuint buffers[] = {cubeBuffer, instanceBuffer, lineBuffer};
        const GLuint arrays[] = {boxVao, lineVao};
        glDeleteBuffers(3, buffers);
        glDeleteVertexArrays(2, arrays);
    }
};

Renderer::Renderer() : gpu_(std::make_unique<Gpu>()) {}
Renderer::~Renderer() = default;

void Renderer::draw(const DrawList& list, const Camera& camera, const Viewport& viewport,
                    const RenderOptions& options) {
    Gpu& g = *gpu_;
    glViewport(viewport.x, viewport.y, viewport.width, viewport.height);
    if (options.clear) {
        const GLboolean scissorWasOn = glIsEnabled(GL_SCISSOR_TEST);
        GLint oldScissor[4];
        glGetIntegerv(GL_SCISSOR_BOX, oldScissor);
        glEnable(GL_SCISSOR_TEST);
        glScissor(viewport.x, viewport.y, viewport.width, viewport.height);
        glClearColor(list.background[0], list.background[1], list.background[2], list.background[3]);
        glClearDepth(1.0);
        glDepthMask(GL_TRUE);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glScissor(oldScissor[0], oldScissor[1], oldScissor[2], oldScissor[3]);
        if (!scissorWasOn) glDisable(GL_SCISSOR_TEST);
    }
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_BLEND);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);

    const double aspect = static_cast<double>(viewport.width) / std::max(1, viewport.height);
    const std::array<float, 16> viewProjection = toFloat(camera.projection(aspect) * camera.view());

    if (!list.boxes.empty()) {
        g.instances.resize(list.boxes.size());
        for (size_t i = 0; i < list.boxes.size(); ++i) {
            const Box& box = list.boxes[i];
            Eigen::Matrix4d model = box.pose;
            model.topLeftCorner<3, 3>() = box.pose.topLeftCorner<3, 3>() * box.halfExtents.asDiagonal();
            const std::array<float, 16> m = toFloat(model);
            std::copy(m.begin(), m.end(), g.instances[i].model);
            for (int c = 0; c < 4; ++c) g.instances[i].color[c] = box.color[c];
        }
        glUseProgram(g.boxProgram.id());
        glUniformMatrix4fv(g.boxProgram.uniform("viewProjection"), 1, GL_FALSE, viewProjection.data());
        // a headlight from above the camera's shoulder: faces towards the viewer are lit
        const Eigen::Vector3d towardsLight =
            ((camera.eye() - camera.target).normalized() + Eigen::Vector3d(0.3, 0.2, 0.6)).normalized();
        glUniform3f(g.boxProgram.uniform("towardsLight"), static_cast<float>(towardsLight.x()),
                    static_cast<float>(towardsLight.y()), static_cast<float>(towardsLight.z()));
        glUniform1f(g.boxProgram.uniform("ambient"), options.ambient);
        glUniform1i(g.boxProgram.uniform("unlit"), options.lit ? 0 : 1);
        glBindVertexArray(g.boxVao);
        glBindBuffer(GL_ARRAY_BUFFER, g.instanceBuffer);
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(g.instances.size() * sizeof(BoxInstance)),
                     g.instances.data(), GL_STREAM_DRAW);
        glDrawArraysInstanced(GL_TRIANGLES, 0, g.cubeVertexCount, static_cast<GLsizei>(g.instances.size()));
    }

    if (!list.lines.empty()) {
        g.lineVertices.clear();
        for (const Line& line : list.lines) {
            for (const Eigen::Vector3d* p : {&line.a, &line.b}) {
                LineVertex v{};
                for (int k = 0; k < 3; ++k) v.position[k] = static_cast<float>((*p)[k]);
                for (int c = 0; c < 4; ++c) v.color[c] = line.color[c];
                g.lineVertices.push_back(v);
            }
        }
        glUseProgram(g.lineProgram.id());
        glUniformMatrix4fv(g.lineProgram.uniform("viewProjection"), 1, GL_FALSE, viewProjection.data());
        glBindVertexArray(g.lineVao);
        glBindBuffer(GL_ARRAY_BUFFER, g.lineBuffer);
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(g.lineVertices.size() * sizeof(LineVertex)),
                     g.lineVertices.data(), GL_STREAM_DRAW);
        glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(g.lineVertices.size()));
    }
    glBindVertexArray(0);
    glUseProgram(0);
    glDisable(GL_CULL_FACE);
}

}  // namespace rfem::render
