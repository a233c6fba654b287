// The viewer's main loop, in the order things happen:
//   1. init:     load the scene, open a GLFW window with a GL 3.3 core context, load GL (glad),
//                start Dear ImGui and the shared renderer, start the solver worker;
//   2. loop:     poll events → take the worker's new results and advance playback → new ImGui
//                frame → build the panels → render the 3D view, then the UI over it → swap;
//   3. shutdown: stop the worker (it cancels its run), then ImGui, then the window.
// The UI thread never integrates: every edit is a request to the worker (view/solver_handoff).
#include "view_command.hpp"

#include <glad/gl.h>
// glad first: GLFW must not pull in another GL header
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <memory>
#include <numeric>
#include <vector>

#include "render/assets.hpp"
#include "render/gl_loader.hpp"
#include "render/png_image.hpp"
#include "render/renderer.hpp"
#include "view/scene_files.hpp"
#include "view/solver_worker.hpp"
#include "view/viewer_app.hpp"

namespace rfem::app {
namespace {

void reportGlfwError(int code, const char* description) {
    std::fprintf(stderr, "rfem view: GLFW error %d: %s\n", code, description);
}

/// Frame times of a --frames run, reported at exit so they can be checked.
struct FrameTimes {
    std::vector<double> seconds;  // work per frame, without waiting for the solver
    double uiSeconds = 0.0, sceneSeconds = 0.0, imguiSeconds = 0.0, swapSeconds = 0.0;  // sums per phase
    void report(std::FILE* out, int frames) const {
        if (seconds.empty()) return;
        std::vector<double> sorted = seconds;
        std::sort(sorted.begin(), sorted.end());
        const double mean = std::accumulate(sorted.begin(), sorted.end(), 0.0) / static_cast<double>(sorted.size());
        const double p95 = sorted[static_cast<std::size_t>(0.95 * static_cast<double>(sorted.size() - 1))];
        std::fprintf(out,
                     "rfem view: %d frames; frame time (without frame 0, which compiles the shaders) mean %.2f ms, "
                     "p95 %.2f ms, max %.2f ms\n",
                     frames, 1e3 * mean, 1e3 * p95, 1e3 * sorted.back());
        const double n = static_cast<double>(sorted.size());
        std::fprintf(out, "rfem view: mean per phase: UI %.2f ms, 3D %.2f ms, ImGui draw %.2f ms, swap %.2f ms\n",
                     1e3 * uiSeconds / n, 1e3 * sceneSeconds / n, 1e3 * imguiSeconds / n, 1e3 * swapSeconds / n);
    }
};

/// The 3D area of the UI layout in framebuffer pixels, GL convention (origin bottom-left).
render::Viewport toFramebuffer(const view::SceneArea& area, float scaleX, float scaleY, int framebufferHeight) {
    render::Viewport v;
    v.x = static_cast<int>(area.x * scaleX);
    v.width = std::max(1, static_cast<int>(area.width * scaleX));
    v.height = std::max(1, static_cast<int>(area.height * scaleY));
    v.y = framebufferHeight - static_cast<int>((area.y + area.height) * scaleY);
    return v;
}

}  // namespace

int viewCommand(const ViewCommandOptions& options) {
    // ---- 1. init ---------------------------------------------------------------------------
    Scene scene;
    try {
        scene = loadScene(options.scenePath, options.overrides);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "rfem view: %s\n", e.what());
        return 2;
    }
    if (options.frames < 0 || (!options.screenshotPath.empty() && options.frames == 0)) {
        std::fprintf(stderr, "rfem view: --screenshot needs --frames N with N > 0\n");
        return 2;
    }

    // the run-time files first: a missing assets folder is said before a window opens
    render::RgbaImage icon;
    try {
        render::loadAssetsColorMap();
        icon = render::readPngFile(render::assetsDirectory() + "/icon.png");
    } catch (const std::exception& e) {
        std::fprintf(stderr, "rfem view: %s\n", e.what());
        return 4;
    }

    glfwSetErrorCallback(reportGlfwError);
    if (!glfwInit()) {
        std::fprintf(stderr, "rfem view: cannot start GLFW: is there a display? (headless: xvfb-run -a rfem view ...)\n");
        return 4;
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_SAMPLES, options.msaaSamples);
    GLFWwindow* window = glfwCreateWindow(options.width, options.height, ("rfem view - " + scene.title).c_str(), nullptr, nullptr);
    if (!window) {
        std::fprintf(stderr, "rfem view: cannot open a window with an OpenGL 3.3 core context\n");
        glfwTerminate();
        return 4;
    }
    GLFWimage iconImage{icon.width, icon.height, icon.pixels.data()};
    glfwSetWindowIcon(window, 1, &iconImage);
    glfwMakeContextCurrent(window);
    glfwSwapInterval(options.frames > 0 ? 0 : 1);  // a --frames run goes as fast as it can
    int status = 0;
    try {
        render::loadGl(reinterpret_cast<render::GlProcLoader>(glfwGetProcAddress));
    } catch (const std::exception& e) {
        std::fprintf(stderr, "rfem view: %s\n", e.what());
        glfwDestroyWindow(window);
        glfwTerminate();
        return 4;
    }

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // the layout is fixed; leave no imgui.ini behind
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForOpenGL(window, true);
    ImGui_ImplOpenGL3_Init("#version 330 core");

    {
        render::Renderer renderer;
        view::SolverHandoff handoff;           // outlives the worker that uses it
        view::SolverWorker worker(handoff);
        view::ViewerApp app(handoff, scene, options.scenePath);
        if (options.magnify > 0.0) app.state().magnify = options.magnify, app.state().autoMagnify = false;
        FrameTimes frameTimes;
        double last = glfwGetTime();

        // ---- 2. loop -------------------------------------------------------------------------
        int framesDrawn = 0;
        for (int frame = 0; !glfwWindowShouldClose(window) && (options.frames == 0 || frame < options.frames); ++frame) {
            glfwPollEvents();
            const double now = glfwGetTime();
            const double wallStep = now - last;
            last = now;
            double waited = 0.0;
            if (options.frames > 0 && !options.realtime) {
                const double before = glfwGetTime();
                app.updateFixedStep(frame == 0 ? 0.0 : options.secondsPerFrame, 60.0);  // frame 0 shows t = 0
                waited = glfwGetTime() - before;
            } else {
                app.update(wallStep);
            }

            const double uiStart = glfwGetTime();
            ImGui_ImplOpenGL3_NewFrame();
            ImGui_ImplGlfw_NewFrame();
            ImGui::NewFrame();
            app.buildUi(io.DisplaySize.x, io.DisplaySize.y);
            ImGui::Render();

            const double sceneStart = glfwGetTime();
            int fbWidth = 0, fbHeight = 0;
            glfwGetFramebufferSize(window, &fbWidth, &fbHeight);
            glViewport(0, 0, fbWidth, fbHeight);
            glClearColor(0.08f, 0.08f, 0.09f, 1.0f);
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
            const render::DrawList list = app.sceneDrawList();
            const float scaleX = io.DisplaySize.x > 0 ? static_cast<float>(fbWidth) / io.DisplaySize.x : 1.0f;
            const float scaleY = io.DisplaySize.y > 0 ? static_cast<float>(fbHeight) / io.DisplaySize.y : 1.0f;
            renderer.draw(list, app.camera(), toFramebuffer(app.sceneArea(), scaleX, scaleY, fbHeight));
            const double imguiStart = glfwGetTime();
            ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
            const double imguiEnd = glfwGetTime();

            view::ViewerState& state = app.state();
            const bool lastFrame = options.frames > 0 && frame + 1 == options.frames;
            if (state.screenshotRequested || (lastFrame && !options.screenshotPath.empty())) {
                const std::string path = state.screenshotRequested ? state.screenshotPath : options.screenshotPath;
                state.screenshotRequested = false;
                try {
                    view::writeFramebufferPng(path, fbWidth, fbHeight,
                                              studies::pngText(view::viewerProvenance(state.scenePath, state.results)));
                    state.lastMessage = "wrote " + path;
                } catch (const std::exception& e) {
                    state.lastMessage = std::string("screenshot failed: ") + e.what();
                    if (lastFrame) {
                        std::fprintf(stderr, "rfem view: %s\n", e.what());
                        status = 2;
                    }
                }
            }
            const double swapStart = glfwGetTime();
            glfwSwapBuffers(window);
            if (options.frames > 0 && frame > 0) {
                const double end = glfwGetTime();
                frameTimes.uiSeconds += sceneStart - uiStart;
                frameTimes.sceneSeconds += imguiStart - sceneStart;
                frameTimes.imguiSeconds += imguiEnd - imguiStart;
                frameTimes.swapSeconds += end - swapStart;
            }

            const double work = glfwGetTime() - now - waited;
            state.frameSeconds = work;
            state.frameSecondsSmooth = frame == 0 ? work : 0.9 * state.frameSecondsSmooth + 0.1 * work;
            if (options.frames > 0 && frame > 0) frameTimes.seconds.push_back(work);  // frame 0 compiles shaders
            ++framesDrawn;
        }
        if (options.frames > 0) {
            frameTimes.report(stdout, framesDrawn);
            std::printf("rfem view: layout: the model panel %s\n",
                        app.state().modelPanelScrolls ? "needs scrolling" : "shows all of its content");
        }
        // ---- 3. shutdown: the worker stops first (end of this scope), then ImGui and GLFW -----
    }
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    glfwDestroyWindow(window);
    glfwTerminate();
    return status;
}

}  // namespace rfem::app
