// The charts of `rfem sweep` drawn into an ImDrawList: a metric against one varied key (a line
// with markers) and a metric over two varied keys (a heat map with a colour bar). Points that
// did not run to the end are red crosses: in a band above the line chart at their x, over their
// cell in the heat map. Needs a current ImGui context for the font.
#pragma once

#include <imgui.h>

#include <string>
#include <vector>

namespace rfem::plot {

struct SweepLineSpec {
    std::string title, xLabel, yLabel;  ///< ASCII, with units.
    std::vector<double> x, y;           ///< y NaN: no value (a failed point if failed).
    std::vector<bool> failed;           ///< Per point: a cross in the failure band.
    bool logX = false, logY = false;    ///< Logarithmic axes (positive values only).
    std::vector<double> xMarks;         ///< Dashed vertical guides (e.g. whole periods).
    std::string marksLabel;             ///< Legend of the guides.
};
void drawSweepLineChart(ImDrawList* drawList, ImVec2 topLeft, ImVec2 bottomRight, const SweepLineSpec& chart);

struct SweepHeatMapSpec {
    std::string title, xLabel, yLabel, valueLabel;  ///< valueLabel: the colour bar's.
    std::vector<double> x, y;      ///< The values of the two keys (columns, rows), in order.
    std::vector<double> values;    ///< values[row · x.size() + column]; NaN: none.
    std::vector<bool> failed;      ///< Same layout: a red cross over the cell.
    bool logX = false, logY = false, logValues = false;
};
void drawSweepHeatMap(ImDrawList* drawList, ImVec2 topLeft, ImVec2 bottomRight, const SweepHeatMapSpec& chart);

/// The colour of t in [0, 1] on a perceptually ordered map (dark blue, through green, to yellow).
ImU32 heatColor(double t);

}  // namespace rfem::plot
