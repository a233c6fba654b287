#include "plot/tip_trace_panel.hpp"

#include <algorithm>
#include <cstdio>

#include "plot/trace_plot.hpp"

namespace rfem::plot {

void drawTipTracePanel(ImDrawList* drawList, ImVec2 topLeft, ImVec2 bottomRight, const TipTraces& traces,
                       const TipPanelOptions& options) {
    const PlotColors colors;
    drawList->AddRectFilled(topLeft, bottomRight, colors.background);
    const float font = ImGui::GetFontSize();
    const float titleHeight = 1.8f * font;
    drawList->AddText(ImVec2(topLeft.x + 0.6f * font, topLeft.y + 0.4f * font), colors.text, options.title.c_str());

    struct Chart {
        const char* name;
        const char* label;
        const char* unit;
        const std::vector<double>* values;
        ImU32 color;
    };
    // names as in docs/model.md §5; ASCII only, the default font has no Greek
    const Chart charts[] = {
        {"U2 = -u1", "U2 [m]", "m", &traces.U2, IM_COL32(90, 170, 255, 255)},
        {"U3 = -u2", "U3 [m]", "m", &traces.U3, IM_COL32(255, 140, 70, 255)},
        {"theta = phi_n3 (twist)", "theta [rad]", "rad", &traces.theta, IM_COL32(120, 220, 120, 255)},
        {"U = u3 (longitudinal)", "U [m]", "m", &traces.U, IM_COL32(230, 110, 200, 255)},
    };
    // only the samples up to showUpTo are drawn: a prefix, since t increases
    const std::size_t shown = static_cast<std::size_t>(
        std::upper_bound(traces.t.begin(), traces.t.end(), options.showUpTo) - traces.t.begin());
    // a 2×2 grid on wide panels, else four charts stacked
    const bool grid = bottomRight.x - topLeft.x > 1.2f * (bottomRight.y - topLeft.y);
    const int columns = grid ? 2 : 1, rows = 4 / columns;
    const float chartWidth = (bottomRight.x - topLeft.x) / static_cast<float>(columns);
    const float chartHeight = (bottomRight.y - topLeft.y - titleHeight) / static_cast<float>(rows);
    for (int k = 0; k < 4; ++k) {
        const Chart& c = charts[k];
        PlotSeries series;
        series.label = c.name;
        series.x = traces.t.data();
        series.y = c.values->data();
        series.count = std::min(shown, c.values->size());
        series.color = c.color;
        PlotAxes axes;
        axes.title = std::string("Tip ") + c.name;
        axes.xLabel = "t [s]";
        axes.yLabel = c.label;
        axes.xMin = 0.0;
        axes.xMax = options.tEnd;
        axes.showCursor = options.showCursor;
        axes.cursorX = options.cursor;
        const ImVec2 chartMin(topLeft.x + chartWidth * static_cast<float>(k % columns),
                              topLeft.y + titleHeight + chartHeight * static_cast<float>(k / columns));
        drawTracePlot(drawList, chartMin, ImVec2(chartMin.x + chartWidth, chartMin.y + chartHeight), {series}, axes,
                      colors);
    }
}

}  // namespace rfem::plot
