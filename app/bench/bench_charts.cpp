#include "bench/bench_charts.hpp"

#include <algorithm>
#include <cmath>

#include "offscreen_images.hpp"
#include "plot/work_precision_chart.hpp"

namespace rfem::app::bench {
namespace {

using studies::BenchStatus;

constexpr int kPanelWidth = 640, kPanelHeight = 660;
const ImU32 kCaption = IM_COL32(150, 155, 165, 255);

// The caption line at the bottom of an image.
void drawCaption(ImDrawList* d, ImVec2 size, const std::string& caption) {
    if (caption.empty()) return;
    const float font = ImGui::GetFontSize();
    // elided at the end when wider than the image (the PNG's text chunks hold it whole)
    std::string text = caption;
    while (text.size() > 4 && ImGui::CalcTextSize(text.c_str()).x > size.x - font) text = text.substr(0, text.size() - 4) + "...";
    d->AddText(ImVec2(0.5f * font, size.y - 1.3f * font), kCaption, text.c_str());
}

// Families in order of first appearance: their colours stay the same across panels.
std::vector<std::string> familyOrder(const std::vector<BenchRecord>& records) {
    std::vector<std::string> order;
    for (const BenchRecord& r : records)
        if (std::find(order.begin(), order.end(), r.family) == order.end()) order.push_back(r.family);
    return order;
}

}  // namespace

render::RgbaImage workPrecisionChart(const std::vector<BenchRecord>& records, const std::vector<int>& ns,
                                     const std::vector<double>& floors, const std::string& title,
                                     const std::string& caption) {
    const std::vector<std::string> families = familyOrder(records);
    std::vector<plot::LogChartSpec> panels;
    double xLo = INFINITY, xHi = -INFINITY, yLo = INFINITY, yHi = -INFINITY;
    for (size_t k = 0; k < ns.size(); ++k) {
        const int n = ns[k];
        plot::LogChartSpec panel;
        const double floor = k < floors.size() && floors[k] > 0 ? floors[k] : 0.0;
        if (floor > 0) {
            panel.floorY = floors[k];
            panel.floorLabel = "reference floor (100x its error): smaller errors are not resolved";
            yLo = std::min(yLo, floors[k] / 3);  // room below: the floor line and the runs on it show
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
                    // below the floor the error is not resolved: on the floor, not far below it
                    const bool atFloor = error < floor;
                    s.x.push_back(r.cpuSeconds), s.y.push_back(atFloor ? floor : error), s.atFloor.push_back(atFloor);
                    if (!atFloor) yLo = std::min(yLo, error);
                    yHi = std::max(yHi, error);
                } else if (std::isfinite(r.cpuSeconds) && r.cpuSeconds > 0) {
                    (r.unstableAsPredicted() ? s.predictedX : s.failedX).push_back(r.cpuSeconds);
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
    // the legend: every family and marker of any panel (the families are the same in each)
    std::vector<plot::MarkerEntry> markers;
    for (const plot::LogChartSpec& p : panels)
        for (const plot::MarkerEntry& m : plot::markersUsed(p))
            if (std::none_of(markers.begin(), markers.end(), [&](const plot::MarkerEntry& e) { return e.marker == m.marker; }))
                markers.push_back(m);
    const int width = kPanelWidth * static_cast<int>(std::max<size_t>(1, panels.size()));
    const auto legendWidth = [](float imageWidth) { return imageWidth - 6.0f * ImGui::GetFontSize(); };
    // measured with the font first, so that the image is as tall as the legend's rows (with one
    // panel they are many: an image of fixed height cut the last ones off)
    float legendHeight = 0.0f, font = 0.0f;
    if (!panels.empty())
        OffscreenImages(width, 16).chart([&](ImDrawList*, ImVec2) {
            font = ImGui::GetFontSize();
            legendHeight = plot::legendStripHeight(legendWidth(static_cast<float>(width)), panels.front().series, markers);
        });
    const float captionHeight = caption.empty() ? 0.0f : 1.6f * font;
    OffscreenImages offscreen(width, kPanelHeight + static_cast<int>(std::ceil(8.0f + legendHeight + captionHeight)));
    return offscreen.chart([&](ImDrawList* d, ImVec2 size) {
        d->AddRectFilled(ImVec2(0, 0), size, IM_COL32(22, 24, 28, 255));
        for (size_t k = 0; k < panels.size(); ++k)
            plot::drawLogLogChart(d, ImVec2(static_cast<float>(k) * kPanelWidth, 0),
                                  ImVec2(static_cast<float>(k + 1) * kPanelWidth - 4, kPanelHeight), panels[k]);
        if (!panels.empty())
            plot::drawLegendStrip(d, ImVec2(5.0f * ImGui::GetFontSize(), kPanelHeight + 4.0f), legendWidth(size.x),
                                  panels.front().series, markers);
        drawCaption(d, size, caption);
    });
}

render::RgbaImage convergenceChart(const std::vector<ConvergencePoint>& points, const std::string& title,
                                   const std::string& caption) {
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
    OffscreenImages offscreen(900, caption.empty() ? 660 : 684);
    return offscreen.chart([&](ImDrawList* d, ImVec2 size) {
        plot::drawLogLogChart(d, ImVec2(0, 0), ImVec2(size.x, 660.0f), chart);
        if (!caption.empty()) d->AddRectFilled(ImVec2(0, 660.0f), size, IM_COL32(22, 24, 28, 255));
        drawCaption(d, size, caption);
    });
}

}  // namespace rfem::app::bench
