// A line chart of time traces drawn into an ImDrawList: frame, grid, ticks with labels, axis
// labels with units, title, legend and a cursor. Needs a current ImGui context (for the font);
// the same code draws the viewer's panel and the headless `rfem snapshot --plot`.
#pragma once

#include <imgui.h>

#include <cstddef>
#include <string>
#include <vector>

namespace rfem::plot {

/// One curve: `count` points (x[i], y[i]); the arrays must outlive the draw call.
struct PlotSeries {
    std::string label;  ///< Legend text, ASCII (ImGui's default font has no Greek); empty: not in the legend.
    const double* x = nullptr;
    const double* y = nullptr;
    std::size_t count = 0;
    ImU32 color = IM_COL32(255, 255, 255, 255);
};

/// A vertical line at x with a note beside it, e.g. where a run diverged.
struct PlotMarker {
    double x = 0.0;
    ImU32 color = IM_COL32(255, 90, 90, 255);
    std::string text;  ///< Drawn right of the line (left of it near the right edge), clipped to the chart.
};

struct PlotAxes {
    std::string title;   ///< Above the chart.
    std::string xLabel;  ///< With unit, e.g. "t [s]".
    std::string yLabel;  ///< With unit, e.g. "U2 [m]".
    double xMin = 0.0, xMax = 1.0;  ///< The x range shown; the y range follows the data in it.
    bool showCursor = false;
    double cursorX = 0.0;  ///< A vertical line with its value, e.g. the current time.
    std::string cursorUnit = "s";
    std::vector<PlotMarker> markers;
};

struct PlotColors {
    ImU32 background = IM_COL32(22, 24, 28, 255);
    ImU32 frame = IM_COL32(150, 155, 165, 255);
    ImU32 grid = IM_COL32(55, 60, 68, 255);
    ImU32 text = IM_COL32(220, 222, 228, 255);
    ImU32 cursor = IM_COL32(255, 210, 80, 255);
};

/// Where the data went on screen, so interactive callers can map the mouse back to data.
struct PlotFrame {
    ImVec2 min, max;  ///< The data area [px]; empty (min == max) if the chart was too small.
    double xLo = 0.0, xHi = 1.0, yLo = 0.0, yHi = 1.0;  ///< Data at its edges.
};

/// Draws the chart filling the screen rectangle [topLeft, bottomRight] (pixels).
PlotFrame drawTracePlot(ImDrawList* drawList, ImVec2 topLeft, ImVec2 bottomRight, const std::vector<PlotSeries>& series,
                   const PlotAxes& axes, const PlotColors& colors = {});

}  // namespace rfem::plot
