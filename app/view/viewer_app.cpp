#include "view/viewer_app.hpp"

#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <exception>
#include <thread>

#include "rfem/studies/atomic_file.hpp"
#include "render/camera_frames.hpp"
#include "render/camera_framing.hpp"
#include "plot/color_bar.hpp"
#include "render/link_fields.hpp"
#include "render/manipulator_draw_list.hpp"
#include "rfem/base_motion.hpp"
#include "rfem/studies/trace_csv.hpp"
#include "view/model_panel.hpp"
#include "view/orbit_camera_input.hpp"
#include "view/profile_editor.hpp"
#include "view/scene_files.hpp"
#include "view/traces_panel.hpp"

namespace rfem::view {
namespace {

constexpr ImGuiWindowFlags kPanelFlags =
    ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings;

void placeWindow(float x, float y, float w, float h) {
    ImGui::SetNextWindowPos(ImVec2(x, y), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(w, h), ImGuiCond_Always);
}

/// A path field over a fixed buffer (libimgui-dev has no std::string InputText).
void pathField(const char* label, std::string& path) {
    char buffer[512];
    std::snprintf(buffer, sizeof buffer, "%s", path.c_str());
    if (ImGui::InputText(label, buffer, sizeof buffer)) path = buffer;
}

}  // namespace

ViewerApp::ViewerApp(SolverHandoff& handoff, const Scene& scene, const std::string& scenePath) {
    state_.handoff = &handoff;
    state_.editedScene = scene;
    state_.scenePath = scenePath;
    // the editor opens on the first joint that moves: that is what a scene is about; and a
    // moving base is watched from {r}, where the link's deflection stands out from its sweep
    const auto& joints = scene.model.base.joints;
    for (std::size_t j = 0; j < joints.size(); ++j)
        if (joints[j].profile.kind != JointProfile::Kind::Constant) {
            state_.profileEditor.selectedJoint = static_cast<int>(j);
            state_.cameraFrame = render::CameraFrame::Base;
            break;
        }
    state_.submitEditedScene();
}

void ViewerApp::update(double wallSeconds) {
    state_.pullResults();
    const ResultsView& r = state_.results;
    state_.playback.advance(wallSeconds, r.frontTime(), r.endTime(), r.phase == RunPhase::Finished);
}

void ViewerApp::updateFixedStep(double simulatedSeconds, double maxWaitSeconds) {
    state_.pullResults();
    const double target = std::min(state_.playback.time + simulatedSeconds, state_.editedScene.time.end);
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(maxWaitSeconds);
    // wait for this generation's front (not an older run's) to pass the target time
    while ((state_.results.generation < state_.results.latestSubmitted ||
            (state_.results.phase != RunPhase::Finished && state_.results.phase != RunPhase::Invalid &&
             state_.results.frontTime() + 1e-9 < target)) &&
           std::chrono::steady_clock::now() < until) {
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
        state_.pullResults();
    }
    const ResultsView& r = state_.results;
    state_.playback.advanceSimulated(simulatedSeconds, r.frontTime(), r.endTime(), r.phase == RunPhase::Finished);
}

void ViewerApp::buildUi(float width, float height) {
    const float statusHeight = 30.0f;
    const float rightWidth = std::max(430.0f, 0.3f * width);
    const float leftWidth = std::max(200.0f, width - rightWidth);
    const float usable = height - statusHeight;
    const float playbackHeight = 62.0f;
    const float tracesHeight = std::max(330.0f, 0.46f * usable);
    area_ = {0.0f, 0.0f, leftWidth, std::max(50.0f, usable - playbackHeight - tracesHeight)};

    drawViewOverlay();
    drawColorBar();

    placeWindow(0.0f, area_.height, leftWidth, playbackHeight);
    ImGui::Begin("Playback", nullptr, kPanelFlags | ImGuiWindowFlags_NoTitleBar);
    drawPlaybackBar();
    ImGui::End();

    placeWindow(0.0f, area_.height + playbackHeight, leftWidth, usable - area_.height - playbackHeight);
    ImGui::Begin("Tip traces", nullptr, kPanelFlags);
    drawTracesPanel(state_);
    ImGui::End();

    // the model panel is as tall as its content (measured the frame before), so that its file
    // buttons never fall below the fold; the profile editor takes the rest
    const float modelHeight = std::clamp(modelPanelHeight_, 200.0f, 0.7f * usable);
    placeWindow(leftWidth, 0.0f, width - leftWidth, modelHeight);
    ImGui::Begin("Model", nullptr, kPanelFlags);
    bool edited = drawModelPanel(state_.editedScene, state_.results, state_.peakRotation);
    drawRunEstimate();
    ImGui::Separator();
    drawFilesSection();
    ImGui::Separator();
    if (ImGui::CollapsingHeader("Model advisor", advisorOpen_ ? ImGuiTreeNodeFlags_DefaultOpen : 0))
        edited |= advisor_.draw(state_.editedScene);
    modelPanelHeight_ = ImGui::GetCursorPosY() + ImGui::GetStyle().WindowPadding.y;
    state_.modelPanelScrolls = ImGui::GetScrollMaxY() > 0.0f;
    ImGui::End();

    placeWindow(leftWidth, modelHeight, width - leftWidth, usable - modelHeight);
    ImGui::Begin("Profile editor", nullptr, kPanelFlags);
    edited |= drawProfileEditor(state_.editedScene, state_.profileEditor, state_.playback.time);
    ImGui::End();

    if (edited) state_.submitEditedScene();  // supersedes and cancels the running solve

    drawStatusBar(width, height, statusHeight);
    handleCameraInput();
}

void ViewerApp::drawViewOverlay() {
    ImGui::SetNextWindowPos(ImVec2(area_.x + 8.0f, area_.y + 8.0f), ImGuiCond_Always);
    ImGui::SetNextWindowBgAlpha(0.55f);
    ImGui::Begin("View", nullptr,
                 ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_AlwaysAutoResize |
                     ImGuiWindowFlags_NoCollapse);
    ImGui::TextUnformatted(state_.editedScene.title.c_str());
    ImGui::SameLine();
    ImGui::TextDisabled("  camera in %s", render::cameraFrameName(state_.cameraFrame));
    float magnify = static_cast<float>(state_.magnify);
    ImGui::SetNextItemWidth(160.0f);
    if (ImGui::SliderFloat("magnify", &magnify, 1.0f, 100.0f, "x%.1f", ImGuiSliderFlags_Logarithmic))
        state_.magnify = magnify, state_.autoMagnify = false;
    ImGui::SameLine();
    if (ImGui::Button("true scale")) state_.magnify = 1.0, state_.autoMagnify = false;
    ImGui::SameLine();
    ImGui::Checkbox("auto", &state_.autoMagnify);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("largest scale up to x10 at which the tip moves at most L/10");
    int frame = static_cast<int>(state_.cameraFrame);
    ImGui::SetNextItemWidth(160.0f);
    const char* frames = "{0} fixed\0{r} co-rotating\0tip\0";
    if (ImGui::Combo("camera frame", &frame, frames)) {
        state_.cameraFrame = static_cast<render::CameraFrame>(frame);
        state_.resetViewRequested = true;  // each frame has its own framing
    }
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("{0}: fixed; {r}: rides with the base, a spinning link stands still; tip: follows the tip");
    int field = static_cast<int>(state_.colorField);
    ImGui::SetNextItemWidth(160.0f);
    if (ImGui::Combo("colour by", &field, "none (RFEs)\0bending moment\0twisting moment\0axial force\0SDE strain energy\0"))
        state_.colorField = static_cast<render::LinkField>(field), state_.fieldRangeGeneration = 0;
    ImGui::SameLine();
    float trail = static_cast<float>(state_.trailSeconds);
    ImGui::SetNextItemWidth(90.0f);
    if (ImGui::SliderFloat("trail", &trail, 0.0f, 10.0f, "%.1f s")) state_.trailSeconds = trail;
    if (ImGui::Button("reset view")) state_.resetViewRequested = true;
    ImGui::SameLine();
    ImGui::TextDisabled("left drag: orbit, right drag: pan, wheel: zoom");
    ImGui::End();
}

// The key to the link's colours, at the 3D area's right edge (over the 3D view, under the panels).
void ViewerApp::drawColorBar() {
    if (state_.colorField == render::LinkField::None || !state_.results.model) return;
    const float font = ImGui::GetFontSize();
    const float barHeight = std::min(0.5f * area_.height, 14.0f * font);
    plot::drawColorBar(ImGui::GetBackgroundDrawList(),
                       ImVec2(area_.x + area_.width - 0.6f * font, area_.y + area_.height - 0.6f * font),
                       ImVec2(0.9f * font, barHeight), render::linkFieldName(state_.colorField),
                       render::linkFieldUnit(state_.colorField), state_.fieldLo, state_.fieldHi,
                       [](double v, float* rgb) { render::fieldColor(v, 0.0, 1.0, rgb); });
}

void ViewerApp::drawPlaybackBar() {
    Playback& p = state_.playback;
    const ResultsView& r = state_.results;
    if (ImGui::Button(p.playing ? "pause" : "play ")) {
        p.playing = !p.playing;
        if (p.playing && r.phase == RunPhase::Finished && p.time >= r.frontTime()) p.time = 0.0;  // replay
    }
    ImGui::SameLine();
    if (ImGui::Button("<")) p.step(-1, r.scene.time.outputInterval, r.frontTime());
    ImGui::SameLine();
    if (ImGui::Button(">")) p.step(1, r.scene.time.outputInterval, r.frontTime());
    ImGui::SameLine();
    if (ImGui::Button("|<")) p.scrub(0.0, r.frontTime());
    ImGui::SameLine();
    ImGui::Checkbox("loop", &p.loop);
    ImGui::SameLine();
    float speed = static_cast<float>(p.speed);
    ImGui::SetNextItemWidth(150.0f);
    if (ImGui::SliderFloat("speed", &speed, 0.05f, 20.0f, "%.2fx", ImGuiSliderFlags_Logarithmic)) p.speed = speed;
    if (r.phase == RunPhase::Running) {
        ImGui::SameLine();
        if (ImGui::Button("stop solver")) state_.handoff->cancelRun();
    }

    // the time line: the computed part is scrubbable, the rest shows as not yet there
    double t = p.time;
    const double end = std::max(r.endTime(), 1e-6);
    ImGui::SetNextItemWidth(-220.0f);
    const double zero = 0.0;
    if (ImGui::SliderScalar("##time", ImGuiDataType_Double, &t, &zero, &end, "t = %.2f s")) p.scrub(t, r.frontTime());
    ImGui::SameLine();
    ImGui::Text("computed to %.2f of %.2f s", r.frontTime(), r.endTime());
}

// The pre-flight estimate of the edited run; a large run waits here for a confirmation.
void ViewerApp::drawRunEstimate() {
    ImGui::Separator();
    ImGui::TextDisabled("%s", state_.runEstimate.c_str());
    if (state_.largeRunWarning.empty()) return;
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.8f, 0.25f, 1.0f));
    ImGui::TextWrapped("large run: %s", state_.largeRunWarning.c_str());
    ImGui::PopStyleColor();
    if (ImGui::Button("run it")) state_.confirmLargeRun();
}

void ViewerApp::drawFilesSection() {
    pathField("##scene path", state_.scenePath);
    ImGui::SameLine();
    if (ImGui::Button("save scene")) saveScene();
    pathField("##csv path", state_.csvPath);
    ImGui::SameLine();
    if (ImGui::Button("export traces CSV")) exportCsv();
    pathField("##png path", state_.screenshotPath);
    ImGui::SameLine();
    if (ImGui::Button("screenshot PNG")) state_.screenshotRequested = true;  // taken after this frame is drawn
}

void ViewerApp::saveScene() {
    try {
        if (state_.scenePath.empty()) throw std::runtime_error("no path given");
        writeSceneFile(state_.scenePath, state_.editedScene);
        state_.lastMessage = "saved " + state_.scenePath;
    } catch (const std::exception& e) {
        state_.lastMessage = std::string("save failed: ") + e.what();
    }
}

void ViewerApp::exportCsv() {
    try {
        if (state_.csvPath.empty()) throw std::runtime_error("no path given");
        studies::writeFileAtomically(state_.csvPath, studies::traceCsv(toRunResult(state_.results),
                                                                        studies::csvComments(viewerProvenance(state_.scenePath, state_.results))));
        state_.lastMessage = "wrote " + state_.csvPath + " (" + std::to_string(state_.results.samples.size()) + " rows)";
    } catch (const std::exception& e) {
        state_.lastMessage = std::string("export failed: ") + e.what();
    }
}

void ViewerApp::drawStatusBar(float width, float height, float barHeight) {
    placeWindow(0.0f, height - barHeight, width, barHeight);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(6.0f, 4.0f));
    ImGui::Begin("Status", nullptr, kPanelFlags | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar);
    const ResultsView& r = state_.results;
    std::string phase = runPhaseName(r.phase);
    if (r.latestSubmitted > r.generation) phase = "restarting";
    else if (r.phase == RunPhase::Finished) phase = statusName(r.status);
    ImGui::Text("solver: %-10s", phase.c_str());
    ImGui::SameLine();
    ImGui::ProgressBar(static_cast<float>(r.progress()), ImVec2(160.0f, 0.0f));
    ImGui::SameLine();
    const double rate = r.wallSeconds > 0.0 ? r.frontTime() / r.wallSeconds : 0.0;
    ImGui::Text("%.2f sim s / wall s   frame %.1f ms", rate, 1e3 * state_.frameSecondsSmooth);
    ImGui::SameLine();
    if (!state_.editError.empty())
        ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.45f, 1.0f), "edit not run: %s", state_.editError.c_str());
    else if ((r.phase == RunPhase::Finished && r.status != RunStatus::Ok && r.status != RunStatus::Cancelled) ||
             r.phase == RunPhase::Invalid)
    {
        ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.45f, 1.0f), "%s", r.message.c_str());
        if (ImGui::IsItemHovered()) {  // the bar cuts long reports; show them whole
            ImGui::BeginTooltip();
            ImGui::PushTextWrapPos(ImGui::GetFontSize() * 50.0f);
            ImGui::TextUnformatted(r.message.c_str());
            ImGui::PopTextWrapPos();
            ImGui::EndTooltip();
        }
    } else
        ImGui::TextUnformatted(state_.lastMessage.c_str());
    ImGui::End();
    ImGui::PopStyleVar();
}

void ViewerApp::handleCameraInput() {
    const ImGuiIO& io = ImGui::GetIO();
    const bool inside = io.MousePos.x >= area_.x && io.MousePos.x < area_.x + area_.width && io.MousePos.y >= area_.y &&
                        io.MousePos.y < area_.y + area_.height;
    const bool anyButton = ImGui::IsMouseDown(ImGuiMouseButton_Left) || ImGui::IsMouseDown(ImGuiMouseButton_Right) ||
                           ImGui::IsMouseDown(ImGuiMouseButton_Middle);
    if (!anyButton) cameraDragging_ = false;
    if (io.WantCaptureMouse && !cameraDragging_) return;  // the mouse belongs to a panel
    if (!inside && !cameraDragging_) return;
    const bool pressed = ImGui::IsMouseClicked(ImGuiMouseButton_Left) || ImGui::IsMouseClicked(ImGuiMouseButton_Right) ||
                         ImGui::IsMouseClicked(ImGuiMouseButton_Middle);
    if (pressed && inside) cameraDragging_ = true;

    PointerInput input;
    input.dragPixels = Eigen::Vector2d(io.MouseDelta.x, io.MouseDelta.y);
    input.orbiting = cameraDragging_ && ImGui::IsMouseDown(ImGuiMouseButton_Left);
    input.panning = cameraDragging_ && (ImGui::IsMouseDown(ImGuiMouseButton_Right) || ImGui::IsMouseDown(ImGuiMouseButton_Middle));
    input.wheelSteps = inside ? io.MouseWheel : 0.0;
    input.viewportHeight = area_.height;
    applyPointerInput(state_.camera, input);
}

void ViewerApp::frameCamera(const render::ManipulatorDrawing& drawing) {
    std::vector<render::ManipulatorDrawing> poses{drawing};
    // in {0}, frame the whole maneuver, not only the pose now: the base carries the link around
    const ResultsView& r = state_.results;
    if (r.model && state_.cameraFrame == render::CameraFrame::Fixed) {
        render::ManipulatorStyle style;
        style.gridStep = 0.0;
        style.showSprings = false;
        const int count = 120;  // dense enough not to alias with a spinning joint
        for (int k = 0; k <= count; ++k)
            poses.push_back(render::buildManipulatorDrawing(*r.model, r.endTime() * k / count, nullptr, style));
    }
    const render::Bounds bounds = render::framingSubject(state_.cameraFrame, poses);
    if (bounds.empty()) return;
    state_.framedSubject = bounds;
    const std::vector<Eigen::Vector3d> points = render::framingPoints(state_.cameraFrame, poses);
    state_.camera = render::frameCamera(render::CameraSpec{}, bounds, area_.width / std::max(1.0f, area_.height), &points);
    state_.cameraFramed = true;
    state_.resetViewRequested = false;
}

// Each shown kept run's link at time t, as the edges of its RFE boxes in the run's colour:
// a ghost beside the current link, at the same magnification (nothing past the run's end).
void ViewerApp::addKeptRunGhosts(render::DrawList& list, double t) const {
    for (const KeptRun& run : state_.overlays.runs()) {
        const ResultsView& r = run.results;
        if (!run.shown || !r.model || r.samples.empty() || t > r.frontTime() + 1e-9) continue;
        const ViewSample& s = *r.samples[sampleIndexAt(r.samples, t)];
        if (s.q.size() != static_cast<std::size_t>(r.model->dofs()) || s.q.empty()) continue;
        render::ManipulatorStyle style;
        style.magnify = state_.magnify;
        style.gridStep = 0.0;
        style.showSprings = false;
        style.ghost = false;
        const render::ManipulatorDrawing ghost = render::buildManipulatorDrawing(*r.model, s.t, s.q.data(), style);
        const Eigen::Vector4f color = overlayColor(run.colorSlot);
        for (std::size_t i = 0; i < ghost.elementCount; ++i) {
            const render::Box& box = ghost.list.boxes[ghost.firstElementBox + i];
            const Eigen::Vector3d& h = box.halfExtents;
            for (int corner = 0; corner < 4; ++corner) {
                const double x = (corner & 1 ? 1 : -1) * h.x(), y = (corner & 2 ? 1 : -1) * h.y();
                list.lines.push_back({(box.pose * Eigen::Vector4d(x, y, -h.z(), 1.0)).head<3>(),
                                      (box.pose * Eigen::Vector4d(x, y, h.z(), 1.0)).head<3>(), color});
            }
        }
    }
}

render::DrawList ViewerApp::sceneDrawList() {
    const ResultsView& r = state_.results;
    if (!r.model) return {};
    render::ManipulatorStyle style;
    style.magnify = state_.magnify;
    style.showSprings = r.model->rfeCount() <= 60;  // beyond that they are specks that only cost fill
    const double* q = nullptr;
    double t = state_.playback.time;
    if (!r.samples.empty()) {
        const ViewSample& s = *r.samples[sampleIndexAt(r.samples, t)];
        if (s.q.size() == static_cast<std::size_t>(r.model->dofs()) && !s.q.empty()) q = s.q.data();
        t = s.t;  // the base pose of the same instant as q
    }
    style.gridStep = 0.0;  // the grid follows the framed subject, in the camera's frame
    // the colour field at the SDEs, on a scale that only widens during a run (no flicker)
    std::vector<double> field;
    if (state_.colorField != render::LinkField::None && q) {
        field = render::sdeFieldValues(*r.model, q, state_.colorField);
        if (state_.fieldRangeGeneration != r.generation) state_.fieldLo = state_.fieldHi = 0.0;
        state_.fieldRangeGeneration = r.generation;
        for (double v : field) state_.fieldLo = std::min(state_.fieldLo, v), state_.fieldHi = std::max(state_.fieldHi, v);
        style.fieldAtSdes = &field;
        style.fieldLo = state_.fieldLo;
        style.fieldHi = state_.fieldHi > state_.fieldLo ? state_.fieldHi : state_.fieldLo + 1.0;
    }
    // the fading trail of the tip over the last seconds
    std::vector<Eigen::Vector3d> trail;
    if (state_.trailSeconds > 0.0 && !r.samples.empty()) {
        const std::size_t last = sampleIndexAt(r.samples, t);
        const std::size_t first = sampleIndexAt(r.samples, t - state_.trailSeconds);
        const std::size_t stride = std::max<std::size_t>(1, (last - first) / 120);
        std::vector<render::TipPoint> tips;
        for (std::size_t k = first; k <= last; k += stride) {
            const ViewSample& s = *r.samples[k];
            if (s.q.size() == static_cast<std::size_t>(r.model->dofs()))
                tips.push_back({s.t, render::drawnTip(*r.model, s.t, s.q.data(), style.magnify)});
            if (k < last && k + stride > last) k = last - stride;  // end on the sample shown
        }
        trail = render::trailInFrame(state_.cameraFrame, *r.model, tips, evaluateBase(r.model->definition().base, t).A0);
        style.tipTrail = &trail;
    }
    render::ManipulatorDrawing drawing = render::buildManipulatorDrawing(*r.model, t, q, style);
    if (!state_.cameraFramed || state_.resetViewRequested) frameCamera(drawing);
    addKeptRunGhosts(drawing.list, state_.playback.time);
    render::DrawList list = render::expressedIn(drawing.list, render::cameraFrameToWorld(state_.cameraFrame, drawing));
    render::addFramedGrid(list, state_.cameraFrame, state_.framedSubject, style.gridColor);
    return list;
}

}  // namespace rfem::view
