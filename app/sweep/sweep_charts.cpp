#include "sweep/sweep_charts.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>

#include "offscreen_images.hpp"
#include "plot/sweep_chart.hpp"

namespace rfem::app::sweep {
namespace {

// The metric and whether it failed, per point of the plan (NaN, not failed: no row yet).
struct PointValues {
    std::vector<double> value;
    std::vector<bool> failed;
};

PointValues pointValues(const studies::SweepPlan& plan, const studies::CsvTable& rows, const std::string& metric) {
    PointValues out{std::vector<double>(plan.size(), NAN), std::vector<bool>(plan.size(), false)};
    const int column = rows.column(metric), status = rows.column("status");
    std::map<std::vector<std::string>, size_t> pointOf;
    for (size_t p = 0; p < plan.size(); ++p) pointOf.emplace(plan.values(p), p);
    const size_t keys = plan.axes.size();
    for (const std::vector<std::string>& row : rows.rows) {
        if (row.size() != rows.header.size() || row.size() < keys) continue;
        const auto it = pointOf.find(std::vector<std::string>(row.begin(), row.begin() + static_cast<long>(keys)));
        if (it == pointOf.end()) continue;
        if (status >= 0 && row[static_cast<size_t>(status)] != "ok") out.failed[it->second] = true;
        if (column >= 0 && !row[static_cast<size_t>(column)].empty())
            out.value[it->second] = std::strtod(row[static_cast<size_t>(column)].c_str(), nullptr);
    }
    return out;
}

// A logarithmic value axis when no value is negative and the positive ones span more than two
// decades (zeros, e.g. a residual with a single sample after the rest time, are then not drawn).
bool spansDecades(const std::vector<double>& values) {
    double lo = INFINITY, hi = 0.0;
    for (double v : values) {
        if (!std::isfinite(v) || v == 0.0) continue;
        if (v < 0) return false;
        lo = std::min(lo, v), hi = std::max(hi, v);
    }
    return hi > 0 && hi / lo > 100.0;
}

// An axis' values as numbers, or their indices when one is not a number (a word).
std::vector<double> axisNumbers(const studies::SweepAxis& axis, bool& indices) {
    indices = false;
    for (double v : axis.numbers) indices |= !std::isfinite(v);
    if (!indices) return axis.numbers;
    std::vector<double> k;
    for (size_t i = 0; i < axis.values.size(); ++i) k.push_back(static_cast<double>(i));
    return k;
}

}  // namespace

size_t pointsWithValues(const studies::SweepPlan& plan, const studies::CsvTable& rows, const std::string& metric) {
    const PointValues v = pointValues(plan, rows, metric);
    return static_cast<size_t>(std::count_if(v.value.begin(), v.value.end(), [](double x) { return std::isfinite(x); }));
}

bool hasSweepChart(const studies::SweepPlan& plan) {
    return plan.axes.size() == 1 || plan.zip || plan.axes.size() == 2;
}

render::RgbaImage sweepChart(const studies::SweepPlan& plan, const studies::CsvTable& rows,
                             const SweepChartOptions& options) {
    const PointValues v = pointValues(plan, rows, options.metric);
    if (plan.axes.size() == 1 || plan.zip) {
        plot::SweepLineSpec chart;
        bool indices = false;
        chart.x = axisNumbers(plan.axes[0], indices);
        chart.y = v.value;
        chart.failed = v.failed;
        chart.logX = plan.axes[0].logarithmic;
        chart.logY = spansDecades(v.value);
        chart.title = options.title;
        chart.xLabel = plan.axes[0].key + (indices ? " (index of its values)" : "");
        chart.yLabel = options.metric + (chart.logY ? " (log scale)" : "");
        chart.xMarks = options.xMarks;
        chart.marksLabel = options.marksLabel;
        OffscreenImages offscreen(1000, 620);
        return offscreen.chart([&](ImDrawList* d, ImVec2 size) { plot::drawSweepLineChart(d, ImVec2(0, 0), size, chart); });
    }
    plot::SweepHeatMapSpec chart;
    bool ix = false, iy = false;
    chart.x = axisNumbers(plan.axes[0], ix);
    chart.y = axisNumbers(plan.axes[1], iy);
    const size_t nx = chart.x.size(), ny = chart.y.size();
    chart.values.assign(nx * ny, NAN);
    chart.failed.assign(nx * ny, false);
    for (size_t c = 0; c < nx; ++c)
        for (size_t r = 0; r < ny; ++r) {
            const size_t point = c * ny + r;  // the first axis varies slowest
            chart.values[r * nx + c] = v.value[point];
            chart.failed[r * nx + c] = v.failed[point];
        }
    chart.logX = plan.axes[0].logarithmic, chart.logY = plan.axes[1].logarithmic;
    chart.logValues = spansDecades(v.value);
    chart.title = options.title;
    chart.xLabel = plan.axes[0].key + (ix ? " (index)" : "");
    chart.yLabel = plan.axes[1].key + (iy ? " (index)" : "");
    chart.valueLabel = options.metric + (chart.logValues ? " (log)" : "");
    OffscreenImages offscreen(1000, 760);
    return offscreen.chart([&](ImDrawList* d, ImVec2 size) { plot::drawSweepHeatMap(d, ImVec2(0, 0), size, chart); });
}

}  // namespace rfem::app::sweep
