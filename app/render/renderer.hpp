// Draws a DrawList seen by a Camera into the current GL 3.3 core context (viewer window or
// headless OSMesa target). Boxes are instanced unit cubes, shaded Lambert + ambient; lines unlit.
#pragma once

#include <memory>

#include "render/draw_list.hpp"

namespace rfem::render {

/// A rectangle of the current framebuffer in pixels, GL convention (origin bottom-left).
struct Viewport {
    int x = 0, y = 0;
    int width = 1, height = 1;
};

struct RenderOptions {
    bool lit = true;    ///< false: boxes in their exact colour (flat), for pixel-exact tests.
    bool clear = true;  ///< Clear the viewport to DrawList::background (colour and depth) first.
    float ambient = 0.35f;  ///< Share of a box's colour that does not depend on the light, [0, 1].
};

class Renderer {
public:
    /// Compiles the shaders and creates the buffers in the current context (glad loaded).
    /// Throws std::runtime_error with the GLSL log on failure. Use it only in that context.
    Renderer();
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    /// Draws `list` into `viewport` of the bound framebuffer. Leaves depth test on, blending off,
    /// the viewport set; the scissor is restored.
    void draw(const DrawList& list, const Camera& camera, const Viewport& viewport,
              const RenderOptions& options = {});

private:
    struct Gpu;
    std::unique_ptr<Gpu> gpu_;
};

}  // namespace rfem::render
