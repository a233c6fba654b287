// Pictures rendered offscreen (OSMesa): the 3D view of a DrawList and the tip-trace panel,
// both into one headless GL context. The pieces `rfem snapshot` and its tests share.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "plot/tip_trace_panel.hpp"
#include "render/draw_list.hpp"
#include "render/png_image.hpp"
#include "render/renderer.hpp"

namespace rfem::app {

class OffscreenImages {
public:
    /// A width×height headless context with `samples` MSAA samples. Throws std::runtime_error.
    OffscreenImages(int width, int height, int samples = 4);
    ~OffscreenImages();
    OffscreenImages(const OffscreenImages&) = delete;
    OffscreenImages& operator=(const OffscreenImages&) = delete;

    int width() const;
    int height() const;

    /// The 3D view of `list` from `camera`, with `caption` (ASCII) in the top-left corner.
    /// `overlay(drawList, displaySize)`, if given, draws over it (e.g. a colour bar).
    render::RgbaImage scene(const render::DrawList& list, const render::Camera& camera,
                            const render::RenderOptions& options = {}, const std::string& caption = "",
                            const std::function<void(ImDrawList*, ImVec2)>& overlay = {});

    /// The tip-trace panel through Dear ImGui's OpenGL3 backend (its own ImGui context).
    render::RgbaImage tracePanel(const plot::TipTraces& traces, const plot::TipPanelOptions& options);

    /// Any ImDrawList drawing `draw(drawList, displaySize)` over a black image, e.g. the charts
    /// of `rfem bench`.
    render::RgbaImage chart(const std::function<void(ImDrawList*, ImVec2)>& draw);

private:
    // One ImGui frame drawn over the render target by `draw(drawList, displaySize)`.
    void drawImGuiFrame(const std::function<void(ImDrawList*, ImVec2)>& draw);

    struct State;
    std::unique_ptr<State> state_;
};

}  // namespace rfem::app
