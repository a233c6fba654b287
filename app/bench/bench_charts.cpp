#include "bench/bench_charts.hpp"

#include <algorithm>
#include <cmath>

#include "offscreen_images.hpp"
#include "plot/work_precision_chart.hpp"

namespace rfem::app::bench {
namespace {

using studies::BenchStatus;

constexpr int kPanelWidth = 640, kPanelHeight = 660, kLegendHeight = 72;

// Families in order of first appearance: their colours stay the same across panels.
std::vector<std::string> familyOrder(const std::vector<BenchRecord>& records) {
    std::vector<std::string> order;
    for (const BenchRecord& r : records)
        if (std::find(order.begin(), order.end(), r.family) == order.end()) order.push_back(r.family);
    return order;
}

}  // namespace

render::RgbaImage workPrecisionChart(const std::vector<BenchRecord>& records, const std::vector<int>& ns,
                                     const std::vector<double>& floors, const std::string& title) {
    const std::vector<std::string> families = familyOrder(records);
    std::vector<plot::LogChartSpec> panels;
    double xLo = INFINITY, xHi = -INFINITY, yLo = INFINITY, yHi = -INFINITY;
    for (size_t k = 0; k < ns.size(); ++k) {
        const int n = ns[k];
        plot::LogChartSpec panel;
        if (k < floors.size() && floors[k] > 0) {
            panel.floorY = floors[k];
            panel.floorLabel = "reference floor (100x its error): below, errors are not resolved";
            yLo = std::min(yLo, floors[k]);
        }
        panel.title = title + ", n = " + std::to_string(n);
        panel.xLabel = "CPU time [s]";
        panel.yLabel = "max tip error / peak of trace (U2, U3, theta, U) [-]";
        for (size_t f = 0; f < families.size(); ++f) {
            plot::LogSeries s;
            s.label = families[f];
            s.color = plot::seriesColor(f);
            bool any = false, anyAvailable = false;
            for (const BenchRecord& r : records) {
                if (r.n != n || r.family != families[f]) continue;
                any = true;
                anyAvailable |= r.status != BenchStatus::Unavailable;
                const double error = r.maxRelativeError();
                if (r.status == BenchStatus::Ok && error > 0) {
                    s.x.push_back(r.cpuSeconds), s.y.push_back(error);
                    yLo = std::min(yLo, error), yHi = std::max(yHi, error);
                } else if (std::isfinite(r.cpuSeconds) && r.cpuSeconds > 0) {
                    s.failedX.push_back(r.cpuSeconds);
                }
                if (std::isfinite(r.cpuSeconds) && r.cpuSeconds > 0)
                    xLo = std::min(xLo, r.cpuSeconds), xHi = std::max(xHi, r.cpuSeconds);
            }
            if (!any) continue;
            if (!anyAvailable) s.label += " (unavailable)";
            panel.series.push_back(s);
        }
        panels.push_back(panel);
    }
    // same axes in every panel, so the panels compare at a glance; one legend below them all
    for (plot::LogChartSpec& p : panels)
        p.xLo = xLo, p.xHi = xHi, p.yLo = yLo, p.yHi = yHi, p.legend = plot::LegendPlace::None;
    OffscreenImages offscreen(kPanelWidth * static_cast<int>(std::max<size_t>(1, panels.size())),
                              kPanelHeight + kLegendHeight);
    return offscreen.chart([&](ImDrawList* d, ImVec2 size) {
        d->AddRectFilled(ImVec2(0, 0), size, IM_COL32(22, 24, 28, 255));
        for (size_t k = 0; k < panels.size(); ++k)
            plot::drawLogLogChart(d, ImVec2(static_cast<float>(k) * kPanelWidth, 0),
                                  ImVec2(static_cast<float>(k + 1) * kPanelWidth - 4, kPanelHeight), panels[k]);
        if (!panels.empty())
            plot::drawLegendStrip(d, ImVec2(5.0f * ImGui::GetFontSize(), kPanelHeight + 4.0f),
                                  size.x - 6.0f * ImGui::GetFontSize(), panels.front().series,
                                  plot::LogChartSpec{}.failedLabel);
    });
}

render::RgbaImage convergenceChart(const std::vector<ConvergencePoint>& points, const std::string& title) {
    plot::LogChartSpec chart;
    chart.title = title;
    chart.xLabel = "n (number of moving rigid elements) [-]";
    chart.yLabel = "max tip error / peak of trace [-]";
    const char* names[] = {"U2", "U3", "theta", "U"};
    for (int k = 0; k < 4; ++k) {
        plot::LogSeries s;
        s.label = names[k];
        s.color = plot::seriesColor(static_cast<size_t>(k));
        for (const ConvergencePoint& p : points) s.x.push_back(p.n), s.y.push_back(p.maxRel[k]);
        chart.series.push_back(s);
    }
    // a guide of slope -2 through the first U2 point: the order the division is expected to have
    if (points.size() >= 2 && points.front().maxRel[0] > 0) {
        plot::LogSeries guide;
        guide.label = "slope n^-2 (guide)";
        guide.color = IM_COL32(120, 124, 132, 255);
        for (const ConvergencePoint& p : points) {
            const double ratio = static_cast<double>(points.front().n) / p.n;
            guide.x.push_back(p.n), guide.y.push_back(points.front().maxRel[0] * ratio * ratio);
        }
        chart.series.push_back(guide);
    }
    chart.legend = plot::LegendPlace::UpperRight;
    for (const ConvergencePoint& p : points) chart.xMarks.push_back(p.n);
    OffscreenImages offscreen(900, 660);
    return offscreen.chart([&](ImDrawList* d, ImVec2 size) { plot::drawLogLogChart(d, ImVec2(0, 0), size, chart); });
}

}  // namespace rfem::app::bench
