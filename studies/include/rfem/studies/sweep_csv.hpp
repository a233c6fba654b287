// The CSV of `rfem sweep` (DIR/sweep.csv): one row per point, the varied values first, then the
// status, the chosen metrics and a message (columns in README.md, "Sweeps"); and reading CSV
// text back, for resuming and for the charts.
#pragma once

#include <string>
#include <vector>

#include "rfem/studies/sweep_metrics.hpp"

namespace rfem::studies {

/// How one point of a sweep ended: "ok", "diverged", "failed" (the integrator could not go on),
/// "invalid" (the scene refuses this combination of values: nothing ran) or "cancelled".
struct SweepPointResult {
    std::string status = "ok";
    std::string message;  ///< Why it is not ok.
    SweepMetrics metrics;
    long steps = 0;
    double cpuSeconds = 0.0;
};

/// Every metric column, in the order they are written: peak_U2_m, t_peak_U2_s, …, t_rest_s,
/// residual_U2_m, …, kinetic_end_J, elastic_end_J, steps, cpu_s.
const std::vector<std::string>& sweepMetricNames();

/// The metric columns of a comma-separated list ("" or "all": every one). Throws
/// std::invalid_argument naming an unknown metric and listing the valid ones.
std::vector<std::string> parseMetricList(const std::string& list);

/// Header line (no newline): the varied keys, status, the metrics, message.
std::string sweepCsvHeader(const std::vector<std::string>& keys, const std::vector<std::string>& metrics);

/// One row (no newline). The metrics of a point that is not ok are empty, but for steps and CPU.
std::string sweepCsvLine(const std::vector<std::string>& values, const SweepPointResult& result,
                         const std::vector<std::string>& metrics);

/// A field as CSV writes it: quoted when it holds a comma, quote or newline.
std::string csvField(const std::string& text);
/// The fields of one CSV line (quoted fields may hold commas and doubled quotes).
std::vector<std::string> csvFields(const std::string& line);

/// CSV text split into its comment lines (starting with '#', wherever they are), its header and
/// its rows of fields.
struct CsvTable {
    std::vector<std::string> comments;
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;
    /// The column named `name`, or -1.
    int column(const std::string& name) const;
};
CsvTable parseCsvTable(const std::string& text);

}  // namespace rfem::studies
