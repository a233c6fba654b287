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
/// floors[k] > 0: the smallest error the reference at ns[k] resolves (a dashed line).
render::RgbaImage workPrecisionChart(const std::vector<BenchRecord>& records, const std::vector<int>& ns,
                                     const std::vector<double>& floors, const std::string& title);

/// Error of each trace against n; `title` says what the reference is.
render::RgbaImage convergenceChart(const std::vector<ConvergencePoint>& points, const std::string& title);

}  // namespace rfem::app::bench
