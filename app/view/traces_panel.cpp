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
    ImU32 color, previousColor;
};

const Quantity kQuantities[] = {
    {"U2", "m", &TracesPanelState::showU2, &TraceColumns::U2, IM_COL32(90, 170, 255, 255), IM_COL32(90, 170, 255, 110)},
    {"U3", "m", &TracesPanelState::showU3, &TraceColumns::U3, IM_COL32(255, 140, 70, 255), IM_COL32(255, 140, 70, 110)},
    {"theta", "rad", &TracesPanelState::showTheta, &TraceColumns::theta, IM_COL32(120, 220, 120, 255),
     IM_COL32(120, 220, 120, 110)},
    {"U", "m", &TracesPanelState::showU, &TraceColumns::U, IM_COL32(230, 120, 230, 255), IM_COL32(230, 120, 230, 110)},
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

}  // namespace

void drawTracesPanel(ViewerState& state) {
    TracesPanelState& panel = state.tracesPanel;
    for (const Quantity& q : kQuantities) {
        ImGui::Checkbox(q.label, &(panel.*q.shown));
        ImGui::SameLine();
    }
    if (hasPreviousRun(state)) {
        ImGui::Checkbox("previous run", &panel.showPrevious);
    } else {  // nothing to overlay yet: not ticked, and not clickable
        bool none = false;
        ImGui::BeginDisabled();
        ImGui::Checkbox("previous run", &none);
        ImGui::EndDisabled();
    }
    ImGui::SameLine();
    if (ImGui::Button("whole run")) panel.followFront = true;
    ImGui::SameLine();
    ImGui::TextDisabled("(wheel: zoom time, drag: pan, double-click: whole run)");

    const double end = std::max(state.results.endTime(), state.previous.endTime());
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
        if (panel.showPrevious && state.previousTraces.size() >= 2)
            series.push_back({std::string(q.label) + " previous", state.previousTraces.t.data(),
                              (state.previousTraces.*q.column).data(), state.previousTraces.size(), q.previousColor});
        series.push_back({q.label, state.traces.t.data(), (state.traces.*q.column).data(), state.traces.size(), q.color});
        plot::PlotAxes axes;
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
            const double before = valueAt(state.previousTraces, state.previousTraces.*(q->column), tMouse);
            if (std::isfinite(before) && panel.showPrevious)
                ImGui::Text("%-5s = %+.5g %s   (previous %+.5g)", q->label, now, q->unit, before);
            else
                ImGui::Text("%-5s = %+.5g %s", q->label, now, q->unit);
        }
        ImGui::EndTooltip();
    }
}

}  // namespace rfem::view
