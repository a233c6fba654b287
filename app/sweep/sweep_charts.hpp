// The chart of `rfem sweep` (DIR/sweep.png) from its rows: a line chart of the metric against
// the varied key (one --vary, or --zip: against the first), a heat map with a colour bar over
// two (the first --vary across, the second up). Rendered offscreen.
#pragma once

#include <string>
#include <vector>

#include "render/png_image.hpp"
#include "rfem/studies/sweep_csv.hpp"
#include "rfem/studies/sweep_plan.hpp"

namespace rfem::app::sweep {

struct SweepChartOptions {
    std::string metric;              ///< A column of the CSV.
    std::string title;
    std::vector<double> xMarks;      ///< Line chart: dashed guides at these x.
    std::string marksLabel;
};

/// Whether the plan has a chart: one axis, zipped axes, or two axes spanning a product.
bool hasSweepChart(const studies::SweepPlan& plan);

/// How many points of the plan have a value of `metric` in the rows (a chart without any is
/// empty axes, which the command then explains).
size_t pointsWithValues(const studies::SweepPlan& plan, const studies::CsvTable& rows, const std::string& metric);

/// Throws std::runtime_error if it cannot be rendered.
render::RgbaImage sweepChart(const studies::SweepPlan& plan, const studies::CsvTable& rows,
                             const SweepChartOptions& options);

}  // namespace rfem::app::sweep
