#include "view/profile_editor.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "plot/trace_plot.hpp"
#include "view/profile_editing.hpp"

namespace rfem::view {
namespace {

bool dragDouble(const char* label, double& value, double speed, const char* format) {
    return ImGui::DragScalar(label, ImGuiDataType_Double, &value, static_cast<float>(speed), nullptr, nullptr, format);
}

/// The parameter fields of one profile kind. Returns true on a change.
bool drawParameters(JointProfile& p) {
    bool changed = false;
    switch (p.kind) {
        case JointProfile::Kind::Constant:
            changed |= dragDouble("value", p.initial, 0.01, "%.4f");
            break;
        case JointProfile::Kind::Cycloidal:
            changed |= dragDouble("from", p.initial, 0.01, "%.4f");
            changed |= dragDouble("to", p.final, 0.01, "%.4f");
            changed |= dragDouble("start [s]", p.start, 0.05, "%.3f");
            changed |= dragDouble("duration [s]", p.duration, 0.05, "%.3f");
            break;
        case JointProfile::Kind::SpinUp:
            changed |= dragDouble("initial", p.initial, 0.01, "%.4f");
            changed |= dragDouble("rate", p.rate, 0.01, "%.4f");
            changed |= dragDouble("start [s]", p.start, 0.05, "%.3f");
            changed |= dragDouble("duration [s]", p.duration, 0.05, "%.3f");
            break;
        case JointProfile::Kind::Keyframes:
            ImGui::TextDisabled("%zu knots: drag them below; double-click adds, right-click removes",
                                p.times.size());
            break;
    }
    if (p.duration <= 1e-3) p.duration = 1e-3;  // keep the profile valid while dragging
    return changed;
}

/// ψ(t) with draggable knots. Returns true on a change.
bool drawValuePlot(JointProfile& p, int joint, ProfileEditorState& editor, double horizon, double cursorTime,
                   const ProfileCurves& curves, ImVec2 size) {
    bool changed = false;
    const ImVec2 topLeft = ImGui::GetCursorScreenPos();
    ImGui::InvisibleButton("psi", size);
    const bool hovered = ImGui::IsItemHovered(), active = ImGui::IsItemActive();
    ImDrawList* drawList = ImGui::GetWindowDrawList();

    std::vector<plot::PlotSeries> series{{"psi", curves.t.data(), curves.value.data(), curves.t.size(),
                                          IM_COL32(120, 200, 255, 255)}};
    const bool keyframes = p.kind == JointProfile::Kind::Keyframes;
    if (keyframes)  // the knot polygon: shows the knots' reach and keeps them inside the y range
        series.push_back({"knots", p.times.data(), p.values.data(), p.times.size(), IM_COL32(255, 255, 255, 60)});
    plot::PlotAxes axes;
    axes.title = "joint " + std::to_string(joint + 1) + " profile";
    axes.xLabel = "t [s]";
    axes.yLabel = "psi";
    axes.xMin = 0.0, axes.xMax = horizon;
    axes.showCursor = true;
    axes.cursorX = cursorTime;
    const plot::PlotFrame f =
        plot::drawTracePlot(drawList, topLeft, ImVec2(topLeft.x + size.x, topLeft.y + size.y), series, axes);
    if (!keyframes || f.max.x <= f.min.x) return false;

    const double tPerPx = (f.xHi - f.xLo) / static_cast<double>(f.max.x - f.min.x);
    const double vPerPx = (f.yHi - f.yLo) / static_cast<double>(f.max.y - f.min.y);
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    const double tMouse = f.xLo + (mouse.x - f.min.x) * tPerPx;
    const double vMouse = f.yLo + (f.max.y - mouse.y) * vPerPx;
    const double pickRadiusPx = 8.0;
    const int under = nearestKnot(p, tMouse, vMouse, pickRadiusPx * tPerPx, pickRadiusPx * vPerPx);

    if (ImGui::IsItemClicked(ImGuiMouseButton_Left) && under >= 0) editor.dragJoint = joint, editor.dragKnot = under;
    if (!active) editor.dragJoint = -1, editor.dragKnot = -1;
    if (active && editor.dragJoint == joint && editor.dragKnot >= 0 && ImGui::IsMouseDragging(ImGuiMouseButton_Left, 0.0f)) {
        dragKnot(p, editor.dragKnot, std::clamp(tMouse, 0.0, horizon), vMouse);
        changed = true;
    }
    if (hovered && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left) && under < 0 && tMouse >= 0.0 && tMouse <= horizon) {
        const int added = insertKnot(p, tMouse);
        if (added >= 0) {
            dragKnot(p, added, tMouse, vMouse);  // the new knot sits where the user clicked
            changed = true;
        }
    }
    if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Right) && under >= 0) changed |= removeKnot(p, under);

    drawList->PushClipRect(f.min, f.max, true);
    for (int k = 0; k < static_cast<int>(p.times.size()); ++k) {
        const ImVec2 at(static_cast<float>(f.min.x + (p.times[k] - f.xLo) / tPerPx),
                        static_cast<float>(f.max.y - (p.values[k] - f.yLo) / vPerPx));
        const bool hot = k == under || (editor.dragJoint == joint && editor.dragKnot == k);
        drawList->AddCircleFilled(at, hot ? 6.0f : 4.5f, hot ? IM_COL32(255, 230, 90, 255) : IM_COL32(240, 240, 240, 255));
    }
    drawList->PopClipRect();
    if (hovered && under >= 0) ImGui::SetTooltip("knot %d: t = %.3f s, psi = %.4f", under + 1, p.times[under], p.values[under]);
    return changed;
}

void drawDerivativePlot(const char* title, const char* label, const std::vector<double>& t,
                        const std::vector<double>& y, double horizon, double cursorTime, ImVec2 size, ImU32 color) {
    const ImVec2 topLeft = ImGui::GetCursorScreenPos();
    ImGui::Dummy(size);
    plot::PlotAxes axes;
    axes.title = title;
    axes.xLabel = "t [s]";
    axes.yLabel = label;
    axes.xMin = 0.0, axes.xMax = horizon;
    axes.showCursor = true;
    axes.cursorX = cursorTime;
    plot::drawTracePlot(ImGui::GetWindowDrawList(), topLeft, ImVec2(topLeft.x + size.x, topLeft.y + size.y),
                        {{label, t.data(), y.data(), t.size(), color}}, axes);
}

}  // namespace

bool drawProfileEditor(Scene& scene, ProfileEditorState& editor, double cursorTime) {
    std::vector<DhJoint>& joints = scene.model.base.joints;
    if (joints.empty()) {
        ImGui::TextDisabled("the scene has no base joints");
        return false;
    }
    editor.selectedJoint = std::clamp(editor.selectedJoint, 0, static_cast<int>(joints.size()) - 1);
    for (int j = 0; j < static_cast<int>(joints.size()); ++j) {
        if (j > 0) ImGui::SameLine();
        const std::string label = "joint " + std::to_string(j + 1) +
                                  (joints[j].type == DhJoint::Type::Rotary ? " (rotary)" : " (sliding)");
        ImGui::RadioButton(label.c_str(), &editor.selectedJoint, j);
    }
    const int j = editor.selectedJoint;
    JointProfile& profile = joints[j].profile;
    const double horizon = scene.time.end > 0.0 ? scene.time.end : 1.0;
    bool changed = false;

    ImGui::PushID(j);
    int kind = profileKindIndex(profile.kind);
    const char* kinds = "constant\0cycloidal\0spin-up\0keyframes\0";
    if (ImGui::Combo("kind", &kind, kinds)) {
        const JointProfile before = profile;
        profile = convertProfile(profile, profileKindAt(kind), horizon);
        editor.conversionNote = describeConversion(before, profile, horizon);
        changed = true;
    }
    if (!editor.conversionNote.empty()) ImGui::TextDisabled("%s", editor.conversionNote.c_str());
    changed |= drawParameters(profile);

    const ProfileCurves curves = sampleProfile(profile, 0.0, horizon, 300);
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const float width = avail.x, height = std::max(avail.y, 160.0f);  // fits below the model panel
    changed |= drawValuePlot(profile, j, editor, horizon, cursorTime, curves, ImVec2(width, 0.52f * height));
    // ψ̇ and ψ̈ side by side: each keeps the height its axis labels need
    const ImVec2 half(0.5f * width - 2.0f, 0.47f * height);
    drawDerivativePlot("rate", "dpsi/dt", curves.t, curves.velocity, horizon, cursorTime, half,
                       IM_COL32(120, 230, 150, 255));
    ImGui::SameLine(0.0f, 4.0f);
    drawDerivativePlot("acceleration", "d2psi/dt2", curves.t, curves.acceleration, horizon, cursorTime, half,
                       IM_COL32(255, 150, 110, 255));
    ImGui::PopID();
    return changed;
}

}  // namespace rfem::view
