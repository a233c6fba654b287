// The PNG charts of `rfem bench`, rendered offscreen: work precision (one panel per n, shared
// axes) and discretisation convergence (error against n).
#pragma once

#include <string>
#include <vector>

#include "render/png_image.hpp"
#include "rfem/studies/convergence.hpp"
#include "rfem/studies/record.hpp"

namespace rfem::app::bench {

using studies::BenchRecord;
using studies::ConvergencePoint;

/// Error (max over the traces, relative to each trace's peak) against CPU time; one panel per
/// n, one line per family; `title` heads every panel.
/// floors[k] > 0: the smallest error the reference at ns[k] resolves (a dashed line); runs
/// below it are drawn on it. The legend below the panels is as tall as its rows need;
/// `caption` (ASCII, e.g. studies::caption(provenance)) is a line at the bottom.
render::RgbaImage workPrecisionChart(const std::vector<BenchRecord>& records, const std::vector<int>& ns,
                                     const std::vector<double>& floors, const std::string& title,
                                     const std::string& caption = "");

/// Error of each trace against n; `title` says what the reference is.
render::RgbaImage convergenceChart(const std::vector<ConvergencePoint>& points, const std::string& title,
                                   const std::string& caption = "");

}  // namespace rfem::app::bench
