// The viewer's UI: lays out the panels, runs playback, turns mouse input into camera moves and
// builds the 3D draw list. Called by view_command.cpp once per frame, on the UI thread.
#pragma once

#include <string>

#include "render/draw_list.hpp"
#include "render/manipulator_draw_list.hpp"
#include "render/renderer.hpp"
#include "view/advisor_panel.hpp"
#include "view/viewer_state.hpp"

namespace rfem::view {

/// The 3D area of the window in ImGui coordinates (logical pixels, origin top-left).
struct SceneArea {
    float x = 0.0f, y = 0.0f, width = 1.0f, height = 1.0f;
};

class ViewerApp {
public:
    /// Starts solving `scene` at once.
    ViewerApp(SolverHandoff& handoff, const Scene& scene, const std::string& scenePath);

    /// Takes the worker's new results and advances playback by `wallSeconds` of real time.
    void update(double wallSeconds);
    /// The --frames mode: advances playback by exactly `simulatedSeconds`, first waiting (up to
    /// `maxWaitSeconds`) until the solver has computed that far, so the frames are reproducible.
    void updateFixedStep(double simulatedSeconds, double maxWaitSeconds);

    /// Builds every ImGui window for a window of width×height logical pixels.
    void buildUi(float width, float height);
    /// What the 3D area shows this frame.
    render::DrawList sceneDrawList();
    const render::Camera& camera() const { return state_.camera; }
    SceneArea sceneArea() const { return area_; }

    ViewerState& state() { return state_; }

private:
    void handleCameraInput();
    void frameCamera(const render::ManipulatorDrawing& drawing);
    void drawColorBar();
    void addKeptRunGhosts(render::DrawList& list, double t) const;
    void drawViewOverlay();
    void drawPlaybackBar();
    void drawRunEstimate();
    void drawFilesSection();
    void drawStatusBar(float width, float height, float barHeight);
    void saveScene();
    void exportCsv();

    ViewerState state_;
    AdvisorPanel advisor_;
    bool advisorOpen_ = false;  // the "Model advisor" section of the model panel, at start
    SceneArea area_;
    bool cameraDragging_ = false;  // a drag that began in the 3D area
    float modelPanelHeight_ = 360.0f;  // the model panel's content height, from the frame before
};

}  // namespace rfem::view
