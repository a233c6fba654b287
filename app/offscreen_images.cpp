#include "offscreen_images.hpp"

#include <glad/gl.h>
#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include <stdexcept>

#include "render/headless_context.hpp"

namespace rfem::app {

struct OffscreenImages::State {
    render::HeadlessContext context;
    std::unique_ptr<render::Renderer> renderer;  // made on first use
    ImGuiContext* imgui = nullptr;               // made on first use

    State(int width, int height, int samples) : context(width, height, samples) {}
    ~State() {
        if (imgui) {
            ImGui::SetCurrentContext(imgui);
            ImGui_ImplOpenGL3_Shutdown();
            ImGui::DestroyContext(imgui);
        }
    }
};

OffscreenImages::OffscreenImages(int width, int height, int samples)
    : state_(std::make_unique<State>(width, height, samples)) {}
OffscreenImages::~OffscreenImages() = default;

int OffscreenImages::width() const { return state_->context.width(); }
int OffscreenImages::height() const { return state_->context.height(); }

namespace {

// Starts the ImGui context and its OpenGL3 backend in the current (offscreen) GL context.
ImGuiContext* startImGui() {
    ImGuiContext* previous = ImGui::GetCurrentContext();
    ImGuiContext* context = ImGui::CreateContext();
    ImGui::SetCurrentContext(context);
    ImGui::GetIO().IniFilename = nullptr;  // a headless run leaves no imgui.ini behind
    ImGui::GetIO().LogFilename = nullptr;
    const bool started = ImGui_ImplOpenGL3_Init("#version 330 core");
    if (!started) ImGui::DestroyContext(context);
    ImGui::SetCurrentContext(previous);
    if (!started) throw std::runtime_error("the ImGui OpenGL3 backend does not start in the offscreen context");
    return context;
}

}  // namespace

void OffscreenImages::drawImGuiFrame(const std::function<void(ImDrawList*, ImVec2)>& draw) {
    State& s = *state_;
    if (!s.imgui) s.imgui = startImGui();
    ImGuiContext* previous = ImGui::GetCurrentContext();
    ImGui::SetCurrentContext(s.imgui);
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(static_cast<float>(width()), static_cast<float>(height()));
    io.DeltaTime = 1.0f / 60.0f;
    ImGui_ImplOpenGL3_NewFrame();
    ImGui::NewFrame();
    draw(ImGui::GetForegroundDrawList(), io.DisplaySize);
    ImGui::Render();
    s.context.bindRenderTarget();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    ImGui::SetCurrentContext(previous);
}

render::RgbaImage OffscreenImages::scene(const render::DrawList& list, const render::Camera& camera,
                                         const render::RenderOptions& options, const std::string& caption,
                                         const std::function<void(ImDrawList*, ImVec2)>& overlay) {
    State& s = *state_;
    if (!s.renderer) s.renderer = std::make_unique<render::Renderer>();
    s.context.bindRenderTarget();
    s.renderer->draw(list, camera, {0, 0, width(), height()}, options);
    if (!caption.empty() || overlay)
        drawImGuiFrame([&](ImDrawList* drawList, ImVec2 displaySize) {
            if (overlay) overlay(drawList, displaySize);
            if (caption.empty()) return;
            const float font = ImGui::GetFontSize();
            const ImVec2 at(0.6f * font, 0.4f * font);
            const ImVec2 size = ImGui::CalcTextSize(caption.c_str());
            drawList->AddRectFilled(ImVec2(at.x - 0.3f * font, at.y - 0.2f * font),
                                    ImVec2(at.x + size.x + 0.3f * font, at.y + size.y + 0.2f * font),
                                    IM_COL32(0, 0, 0, 140));
            drawList->AddText(at, IM_COL32(230, 232, 238, 255), caption.c_str());
        });
    return s.context.readImage();
}

render::RgbaImage OffscreenImages::tracePanel(const plot::TipTraces& traces, const plot::TipPanelOptions& options) {
    return chart([&](ImDrawList* drawList, ImVec2 size) {
        plot::drawTipTracePanel(drawList, ImVec2(0, 0), size, traces, options);
    });
}

render::RgbaImage OffscreenImages::chart(const std::function<void(ImDrawList*, ImVec2)>& draw) {
    state_->context.bindRenderTarget();
    glDisable(GL_SCISSOR_TEST);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    drawImGuiFrame(draw);
    return state_->context.readImage();
}

}  // namespace rfem::app
