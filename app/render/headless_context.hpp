// An offscreen OpenGL 3.3 core context by OSMesa: no X server, no GLFW, no DISPLAY.
// Drawing goes to a multisampled framebuffer object; readImage() resolves it.
#pragma once

#include <memory>

#include "render/png_image.hpp"

namespace rfem::render {

class HeadlessContext {
public:
    /// Creates the context, makes it current on this thread, loads GL (glad) and binds a
    /// width×height render target with `samples` MSAA samples (0: none). Throws
    /// std::runtime_error with the reason if OSMesa or the GL version is not up to it.
    HeadlessContext(int width, int height, int samples = 4);
    ~HeadlessContext();
    HeadlessContext(const HeadlessContext&) = delete;
    HeadlessContext& operator=(const HeadlessContext&) = delete;

    int width() const;
    int height() const;

    /// Binds the render target (the constructor already did; call again after binding others).
    void bindRenderTarget();

    /// Waits for drawing to finish and returns the pixels, row 0 at the top.
    RgbaImage readImage();

private:
    struct State;
    std::unique_ptr<State> state_;
};

}  // namespace rfem::render
