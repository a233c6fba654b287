#include "view/traces_panel.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "plot/trace_plot.hpp"

namespace rfem::view {
namespace {

struct Quantity {
    const char* label;  // ASCII: the default font has no Greek
    const char* unit;
    bool TracesPanelState::*shown;
    std::vector<double> TraceColumns::*column;
    ImU32 color;
};

const Quantity kQuantities[] = {
    {"U2", "m", &TracesPanelState::showU2, &TraceColumns::U2, IM_COL32(90, 170, 255, 255)},
    {"U3", "m", &TracesPanelState::showU3, &TraceColumns::U3, IM_COL32(255, 140, 70, 255)},
    {"theta", "rad", &TracesPanelState::showTheta, &TraceColumns::theta, IM_COL32(120, 220, 120, 255)},
    {"U", "m", &TracesPanelState::showU, &TraceColumns::U, IM_COL32(230, 120, 230, 255)},
};

/// Value of `column` at time t, linearly interpolated; NaN outside the samples.
double valueAt(const TraceColumns& c, const std::vector<double>& column, double t) {
    if (c.t.empty() || t < c.t.front() || t > c.t.back()) return NAN;
    const auto it = std::lower_bound(c.t.begin(), c.t.end(), t);
    const std::size_t k = static_cast<std::size_t>(it - c.t.begin());
    if (k == 0) return column[0];
    const double w = (t - c.t[k - 1]) / (c.t[k] - c.t[k - 1]);
    return (1.0 - w) * column[k - 1] + w * column[k];
}

ImU32 toImColor(const Eigen::Vector4f& c) { return ImGui::ColorConvertFloat4ToU32(ImVec4(c[0], c[1], c[2], c[3])); }

/// One peak and its difference to the current run's.
void peakCell(double peak, double current, bool isCurrent) {
    ImGui::TableNextColumn();
    if (isCurrent) ImGui::Text("%.4g", peak);
    else ImGui::Text("%.4g (%+.2g)", peak, peak - current);
}

/// The runs side by side: colour, setting, how it ended, peaks and their differences to the
/// current run; and the buttons that keep runs.
void drawRunsTable(ViewerState& state) {
    ImGui::Checkbox("keep this run", &state.keepCurrentRun);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("stays overlaid after the next edit, until removed");
    ImGui::SameLine();
    char refine[48];
    std::snprintf(refine, sizeof refine, "again at 2n = %d", 2 * state.editedScene.model.n);
    ImGui::BeginDisabled(state.editedScene.model.n < 1);  // rigid: nothing to refine
    if (ImGui::Button(refine)) state.submitRefinedRun();
    ImGui::EndDisabled();
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("keeps this run and solves the setting again with twice the RFEs (convergence)");
    if (state.overlays.empty()) return;
    ImGui::SameLine();
    ImGui::TextDisabled("(differences to the current run in brackets)");
    // at most some four rows high (it scrolls beyond), so that the charts keep their room
    const ImGuiTableFlags flags =
        ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_ScrollX |
                                  ImGuiTableFlags_ScrollY;
    const float rows = static_cast<float>(std::min<std::size_t>(state.overlays.runs().size() + 2, 5));
    if (!ImGui::BeginTable("runs", 8, flags, ImVec2(0.0f, rows * ImGui::GetFrameHeightWithSpacing()))) return;
    ImGui::TableSetupScrollFreeze(0, 1);
    for (const char* h : {"show", "run", "status", "max|U2| m", "max|U3| m", "max|theta| rad", "max|U| m", "##remove"})
        ImGui::TableSetupColumn(h);
    ImGui::TableHeadersRow();
    const RunPeaks peaks = peaksOf(state.traces);
    const RunFailure currentFailure = failureOf(state.results);
    const ResultsView& current = state.results;
    auto statusCell = [&current](const RunFailure& f, const ResultsView& r) {
        ImGui::TableNextColumn();
        if (!f.failed) {
            if (r.phase == RunPhase::Finished && r.status != RunStatus::Cancelled)
                ImGui::TextUnformatted(statusName(r.status).c_str());
            else if (&r == &current)
                ImGui::TextUnformatted(runPhaseName(r.phase).c_str());
            else  // replaced (or stopped) before its end
                ImGui::Text("stopped at t = %.4g s", r.frontTime());
            return;
        }
        // short here (the charts carry the cause beside the mark); the whole report on hover
        ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.45f, 1.0f), "%s at t = %.4g s", statusName(f.status).c_str(), f.time);
        if (ImGui::IsItemHovered()) {
            ImGui::BeginTooltip();
            ImGui::PushTextWrapPos(ImGui::GetFontSize() * 50.0f);
            ImGui::TextUnformatted(f.message.c_str());
            ImGui::PopTextWrapPos();
            ImGui::EndTooltip();
        }
    };
    std::size_t removed = state.overlays.runs().size();
    for (std::size_t k = 0; k < state.overlays.runs().size(); ++k) {
        KeptRun& run = state.overlays.runs()[k];
        ImGui::PushID(static_cast<int>(k));
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        const Eigen::Vector4f c = overlayColor(run.colorSlot);
        ImGui::PushStyleColor(ImGuiCol_CheckMark, ImVec4(c[0], c[1], c[2], 1.0f));
        ImGui::Checkbox("##shown", &run.shown);
        ImGui::PopStyleColor();
        ImGui::TableNextColumn();
        ImGui::TextColored(ImVec4(c[0], c[1], c[2], 1.0f), "%s%s", run.label.c_str(), run.pinned ? "" : " (former)");
        statusCell(run.failure, run.results);
        peakCell(run.peaks.U2, peaks.U2, false);
        peakCell(run.peaks.U3, peaks.U3, false);
        peakCell(run.peaks.theta, peaks.theta, false);
        peakCell(run.peaks.U, peaks.U, false);
        ImGui::TableNextColumn();
        if (ImGui::SmallButton("remove")) removed = k;
        ImGui::PopID();
    }
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TableNextColumn();
    ImGui::Text("%s (current)", runLabel(state.results.scene).c_str());
    statusCell(currentFailure, state.results);
    peakCell(peaks.U2, peaks.U2, true);
    peakCell(peaks.U3, peaks.U3, true);
    peakCell(peaks.theta, peaks.theta, true);
    peakCell(peaks.U, peaks.U, true);
    ImGui::TableNextColumn();
    ImGui::EndTable();
    state.overlays.remove(removed);
}

}  // namespace

void drawTracesPanel(ViewerState& state) {
    TracesPanelState& panel = state.tracesPanel;
    for (const Quantity& q : kQuantities) {
        ImGui::Checkbox(q.label, &(panel.*q.shown));
        ImGui::SameLine();
    }
    if (ImGui::Button("whole run")) panel.followFront = true;
    ImGui::SameLine();
    ImGui::TextDisabled("(wheel: zoom time, drag: pan, double-click: whole run)");
    drawRunsTable(state);

    double end = state.results.endTime();
    for (const KeptRun& run : state.overlays.runs())
        if (run.shown) end = std::max(end, run.results.endTime());
    if (panel.followFront) panel.tMin = 0.0, panel.tMax = end > 0.0 ? end : 1.0;

    std::vector<const Quantity*> shown;
    for (const Quantity& q : kQuantities)
        if (panel.*q.shown) shown.push_back(&q);
    if (shown.empty()) return;

    const ImVec2 origin = ImGui::GetCursorScreenPos();
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    if (avail.x < 50.0f || avail.y < 50.0f) return;
    ImGui::InvisibleButton("traces", avail);
    const bool hovered = ImGui::IsItemHovered();
    const bool dragging = ImGui::IsItemActive() && ImGui::IsMouseDragging(ImGuiMouseButton_Left, 1.0f);
    ImDrawList* drawList = ImGui::GetWindowDrawList();

    // more than two charts go in two columns: each needs ~150 px height for readable ticks
    const int columns = shown.size() > 2 ? 2 : 1;
    const int rows = static_cast<int>((shown.size() + columns - 1) / columns);
    const float plotHeight = avail.y / static_cast<float>(rows);
    const float plotWidth = avail.x / static_cast<float>(columns);
    plot::PlotFrame frame;
    std::vector<plot::PlotFrame> frames;
    for (std::size_t k = 0; k < shown.size(); ++k) {
        const Quantity& q = *shown[k];
        std::vector<plot::PlotSeries> series;
        plot::PlotAxes axes;
        for (const OverlayCurve& c : overlayCurves(state.overlays, q.column)) {
            series.push_back({"", c.t, c.y, c.count, toImColor(c.color)});  // the runs table is their key
            if (c.failure) axes.markers.push_back({c.failure->time, toImColor(c.color), c.label + ": " + failureNote(*c.failure)});
        }
        series.push_back({q.label, state.traces.t.data(), (state.traces.*q.column).data(), state.traces.size(), q.color});
        const RunFailure currentFailure = failureOf(state.results);
        if (currentFailure.failed) axes.markers.push_back({currentFailure.time, IM_COL32(255, 90, 90, 255), runLabel(state.results.scene) + " (current): " + failureNote(currentFailure)});
        axes.title = std::string("tip ") + q.label;
        axes.xLabel = "t [s]";
        axes.yLabel = std::string(q.label) + " [" + q.unit + "]";
        axes.xMin = panel.tMin, axes.xMax = panel.tMax;
        axes.showCursor = true;
        axes.cursorX = state.playback.time;
        const ImVec2 topLeft(origin.x + plotWidth * static_cast<float>(static_cast<int>(k) % columns),
                             origin.y + plotHeight * static_cast<float>(static_cast<int>(k) / columns));
        frame = plot::drawTracePlot(drawList, topLeft, ImVec2(topLeft.x + plotWidth, topLeft.y + plotHeight), series, axes);
        frames.push_back(frame);
    }
    const ImGuiIO& io = ImGui::GetIO();
    for (const plot::PlotFrame& f : frames)  // the chart under the mouse maps x to time
        if (io.MousePos.x >= f.min.x && io.MousePos.x <= f.max.x && io.MousePos.y >= f.min.y - 40.0f &&
            io.MousePos.y <= f.max.y + 40.0f)
            frame = f;
    if (frame.max.x <= frame.min.x) return;

    // mouse x ↔ time
    const double secondsPerPixel = (panel.tMax - panel.tMin) / static_cast<double>(frame.max.x - frame.min.x);
    const double tMouse = panel.tMin + (io.MousePos.x - frame.min.x) * secondsPerPixel;
    if (hovered && io.MouseWheel != 0.0f) {
        const double factor = std::exp(-0.15 * io.MouseWheel);
        panel.followFront = false;
        panel.tMin = tMouse - (tMouse - panel.tMin) * factor;
        panel.tMax = tMouse + (panel.tMax - tMouse) * factor;
    }
    if (dragging) {
        panel.followFront = false;
        const double shift = -io.MouseDelta.x * secondsPerPixel;
        panel.tMin += shift, panel.tMax += shift;
    }
    if (hovered && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) panel.followFront = true;
    if (panel.tMax - panel.tMin < 1e-3) panel.tMax = panel.tMin + 1e-3;

    if (hovered && io.MousePos.x >= frame.min.x && io.MousePos.x <= frame.max.x) {
        for (const plot::PlotFrame& f : frames) {  // the read-out line at the same time on every chart
            const float x = static_cast<float>(f.min.x + (tMouse - f.xLo) / (f.xHi - f.xLo) * (f.max.x - f.min.x));
            drawList->AddLine(ImVec2(x, f.min.y), ImVec2(x, f.max.y), IM_COL32(200, 200, 200, 90));
        }
        ImGui::BeginTooltip();
        ImGui::Text("t = %.3f s", tMouse);
        for (const Quantity* q : shown) {
            const double now = valueAt(state.traces, state.traces.*(q->column), tMouse);
            ImGui::Text("%-5s = %+.5g %s", q->label, now, q->unit);
            for (const KeptRun& run : state.overlays.runs()) {
                const double before = valueAt(run.traces, run.traces.*(q->column), tMouse);
                if (run.shown && std::isfinite(before)) {
                    const Eigen::Vector4f c = overlayColor(run.colorSlot);
                    ImGui::TextColored(ImVec4(c[0], c[1], c[2], 1.0f), "      %+.5g  %s", before, run.label.c_str());
                }
            }
        }
        ImGui::EndTooltip();
    }
}

}  // namespace rfem::view
