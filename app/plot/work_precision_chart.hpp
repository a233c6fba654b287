// Log-log charts of `rfem bench` drawn into an ImDrawList: error against CPU time (one line with
// markers per method family) and error against n. Points that have no error (unstable, failed,
// timed out) are red crosses in a band above the data, at their CPU time; runs meant to be
// unstable that were are amber diamonds there; points below the floor (errors the reference
// cannot resolve) sit on the floor line as hollow triangles. Needs a current ImGui
// context for the font; the axis maths is in log_axis.hpp.
#pragma once

#include <imgui.h>

#include <string>
#include <vector>

namespace rfem::plot {

struct LogSeries {
    std::string label;          ///< Legend text, ASCII.
    ImU32 color = IM_COL32(255, 255, 255, 255);
    std::vector<double> x, y;   ///< Points joined in this order; non-positive values are left out.
    /// Per point (empty: none): true draws it on the chart's floor line (floorY), whatever its y,
    /// as a hollow triangle: an error below what the reference resolves.
    std::vector<bool> atFloor;
    std::vector<double> failedX;  ///< x of points without a y: crosses in the top band.
    std::vector<double> predictedX;  ///< x of runs unstable as predicted: diamonds in the top band.
};

/// Markers that are not a series' own, for the legend.
enum class Marker { FailedCross, FloorTriangle, PredictedDiamond };
struct MarkerEntry {
    Marker marker;
    std::string label;
};

enum class LegendPlace { None, LowerLeft, UpperRight };

struct LogChartSpec {
    std::string title, xLabel, yLabel;  ///< Labels with units, ASCII.
    std::vector<LogSeries> series;
    /// Data ranges to show (widened to decades); lo ≥ hi: from the data.
    double xLo = 0.0, xHi = 0.0, yLo = 0.0, yHi = 0.0;
    std::string failedLabel = "unstable / failed / timeout (at its CPU time)";  ///< Legend of the crosses.
    std::string predictedLabel = "unstable, as predicted (rk4 at 1.05x its limit)";  ///< Of the diamonds.
    std::string atFloorLabel = "at the reference floor (error not resolved)";  ///< Of the triangles.
    LegendPlace legend = LegendPlace::LowerLeft;
    std::vector<double> xMarks;  ///< Extra labelled x ticks (e.g. the n of the runs), "%g".
    double floorY = 0.0;         ///< > 0: a dashed horizontal line there, labelled floorLabel.
    std::string floorLabel;
};

/// The markers `chart` uses besides its series' own (crosses, diamonds, floor triangles), with
/// their labels, for a legend.
std::vector<MarkerEntry> markersUsed(const LogChartSpec& chart);

/// The height [px] of the legend strip drawLegendStrip draws (the current font).
float legendStripHeight(float width, const std::vector<LogSeries>& series, const std::vector<MarkerEntry>& markers);

/// A legend of `series` and `markers` in rows of columns filling [topLeft, topLeft + width];
/// returns its height [px].
float drawLegendStrip(ImDrawList* drawList, ImVec2 topLeft, float width, const std::vector<LogSeries>& series,
                      const std::vector<MarkerEntry>& markers);

/// The chart filling [topLeft, bottomRight] (pixels): background, decade grid and labels,
/// lines with markers, the failure band and a legend.
void drawLogLogChart(ImDrawList* drawList, ImVec2 topLeft, ImVec2 bottomRight, const LogChartSpec& chart);

/// A palette of distinct colours readable on the dark background, by index (wraps around).
ImU32 seriesColor(size_t index);

}  // namespace rfem::plot
