#include "plot/sweep_chart.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "plot/chart_style.hpp"
#include "plot/log_axis.hpp"
#include "plot/nice_ticks.hpp"

namespace rfem::plot {
namespace {

const ImU32 kLine = IM_COL32(90, 170, 255, 255);
const ImU32 kMark = IM_COL32(170, 170, 175, 255);

// A linear or logarithmic axis over the finite values (positive ones when logarithmic).
struct Axis {
    bool log = false;
    double lo = 0.0, hi = 1.0;
    LogAxis logAxis;
    Ticks ticks;

    Axis(const std::vector<double>& values, bool logarithmic, int maxTicks, bool nice = true) : log(logarithmic) {
        double a = INFINITY, b = -INFINITY;
        for (double v : values)
            if (std::isfinite(v) && (!log || v > 0)) a = std::min(a, v), b = std::max(b, v);
        if (!(a <= b)) a = log ? 0.1 : 0.0, b = 1.0;
        if (log) {
            logAxis = makeLogAxis(a, b, maxTicks);
            lo = std::pow(10.0, logAxis.loExponent), hi = std::pow(10.0, logAxis.hiExponent);
            return;
        }
        if (a == b) a -= 0.5 * std::max(1.0, std::abs(a)), b += 0.5 * std::max(1.0, std::abs(b));
        if (nice) expandToNiceRange(a, b, maxTicks);
        lo = a, hi = b;
        ticks = niceTicks(lo, hi, maxTicks);
    }
    double fraction(double v) const { return log ? logAxis.fraction(v) : (v - lo) / (hi - lo); }
    // (value, label) of each tick
    std::vector<std::pair<double, std::string>> labelled() const {
        std::vector<std::pair<double, std::string>> t;
        if (log)
            for (int e : logAxis.tickExponents) t.emplace_back(std::pow(10.0, e), decadeLabel(e));
        else
            for (double v : ticks.values) t.emplace_back(v, tickLabel(v, ticks.step));
        return t;
    }
};

void drawTitles(ImDrawList* d, ImVec2 topLeft, ImVec2 min, ImVec2 max, const std::string& title,
                const std::string& xLabel, const std::string& yLabel) {
    const float font = ImGui::GetFontSize();
    const ImVec2 titleSize = ImGui::CalcTextSize(title.c_str());
    d->AddText(ImVec2(0.5f * (min.x + max.x - titleSize.x), topLeft.y + 0.4f * font), kText, title.c_str());
    d->AddText(ImVec2(topLeft.x + 0.4f * font, topLeft.y + 1.8f * font), kText, yLabel.c_str());
    const ImVec2 xLabelSize = ImGui::CalcTextSize(xLabel.c_str());
    d->AddText(ImVec2(0.5f * (min.x + max.x - xLabelSize.x), max.y + 1.8f * font), kText, xLabel.c_str());
}

}  // namespace

ImU32 heatColor(double t) {
    // a viridis-like ramp through five anchors, linearly interpolated
    static const float anchors[5][3] = {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
    t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0) * 4.0;
    const int k = std::min(3, static_cast<int>(t));
    const float f = static_cast<float>(t - k);
    const auto mix = [&](int c) { return static_cast<int>(anchors[k][c] + f * (anchors[k + 1][c] - anchors[k][c]) + 0.5f); };
    return IM_COL32(mix(0), mix(1), mix(2), 255);
}

void drawSweepLineChart(ImDrawList* d, ImVec2 topLeft, ImVec2 bottomRight, const SweepLineSpec& chart) {
    const float font = ImGui::GetFontSize();
    d->AddRectFilled(topLeft, bottomRight, kBackground);
    const Axis xAxis(chart.x, chart.logX, 10, !chart.logX);
    const Axis yAxis(chart.y, chart.logY, 10);
    const ImVec2 min(topLeft.x + 5.5f * font, topLeft.y + 5.0f * font);
    const ImVec2 max(bottomRight.x - 1.5f * font, bottomRight.y - 3.4f * font);
    if (max.x - min.x < 4 * font || max.y - min.y < 4 * font) return;
    const float bandY = min.y - 1.3f * font;
    auto toX = [&](double v) { return min.x + static_cast<float>(xAxis.fraction(v)) * (max.x - min.x); };
    auto toY = [&](double v) { return max.y - static_cast<float>(yAxis.fraction(v)) * (max.y - min.y); };
    for (const auto& [v, label] : xAxis.labelled()) {
        const ImVec2 size = ImGui::CalcTextSize(label.c_str());
        d->AddLine(ImVec2(toX(v), min.y), ImVec2(toX(v), max.y), kGrid);
        d->AddText(ImVec2(toX(v) - 0.5f * size.x, max.y + 0.4f * font), kText, label.c_str());
    }
    for (const auto& [v, label] : yAxis.labelled()) {
        const ImVec2 size = ImGui::CalcTextSize(label.c_str());
        d->AddLine(ImVec2(min.x, toY(v)), ImVec2(max.x, toY(v)), kGrid);
        d->AddText(ImVec2(min.x - 0.5f * font - size.x, toY(v) - 0.5f * size.y), kText, label.c_str());
    }
    d->PushClipRect(ImVec2(min.x, min.y), ImVec2(max.x, max.y), true);
    for (double m : chart.xMarks) {
        const float x = toX(m), dash = 0.4f * font;
        for (float y = min.y; y < max.y; y += 2 * dash) d->AddLine(ImVec2(x, y), ImVec2(x, std::min(y + dash, max.y)), kMark, 1.0f);
    }
    d->PopClipRect();
    d->AddRect(min, max, kFrame);

    // the line breaks where a point has no value
    d->PushClipRect(ImVec2(min.x - 6, bandY - 0.8f * font), ImVec2(max.x + 6, max.y + 6), true);
    std::vector<ImVec2> run;
    const auto drawRun = [&] {
        if (run.size() >= 2) d->AddPolyline(run.data(), static_cast<int>(run.size()), kLine, 0, 1.6f);
        run.clear();
    };
    bool anyFailed = false;
    for (size_t i = 0; i < chart.x.size(); ++i) {
        const double x = chart.x[i], y = i < chart.y.size() ? chart.y[i] : NAN;
        const bool drawable = std::isfinite(x) && std::isfinite(y) && (!chart.logX || x > 0) && (!chart.logY || y > 0);
        if (!drawable) drawRun();
        if (i < chart.failed.size() && chart.failed[i] && std::isfinite(x)) {
            drawCross(d, ImVec2(toX(x), bandY), 0.3f * font, kFailed, 1.8f);
            anyFailed = true;
        }
        if (!drawable) continue;
        run.emplace_back(toX(x), toY(y));
        d->AddCircleFilled(run.back(), 0.22f * font, kLine);
    }
    drawRun();
    d->PopClipRect();
    if (anyFailed) {
        const ImVec2 size = ImGui::CalcTextSize("failed");
        d->AddText(ImVec2(min.x - 0.4f * font - size.x, bandY - 0.5f * size.y), kFailed, "failed");
    }
    drawTitles(d, topLeft, min, max, chart.title, chart.xLabel, chart.yLabel);
    if (!chart.marksLabel.empty() && !chart.xMarks.empty()) {
        const ImVec2 size = ImGui::CalcTextSize(chart.marksLabel.c_str());
        const ImVec2 at(max.x - size.x - 1.0f * font, min.y + 0.5f * font);
        d->AddRectFilled(ImVec2(at.x - 0.4f * font, at.y - 0.2f * font), ImVec2(max.x - 0.5f * font, at.y + size.y + 0.2f * font),
                         IM_COL32(10, 11, 14, 220));
        d->AddText(at, kMark, chart.marksLabel.c_str());
    }
}

void drawSweepHeatMap(ImDrawList* d, ImVec2 topLeft, ImVec2 bottomRight, const SweepHeatMapSpec& chart) {
    const float font = ImGui::GetFontSize();
    d->AddRectFilled(topLeft, bottomRight, kBackground);
    const size_t nx = chart.x.size(), ny = chart.y.size();
    const ImVec2 min(topLeft.x + 5.5f * font, topLeft.y + 3.0f * font);
    const ImVec2 max(bottomRight.x - 9.0f * font, bottomRight.y - 3.4f * font);
    if (nx == 0 || ny == 0 || max.x - min.x < 4 * font || max.y - min.y < 4 * font) return;
    // cells evenly spaced by index (the values are a grid); ticks label a few of them
    const float cw = (max.x - min.x) / static_cast<float>(nx), ch = (max.y - min.y) / static_cast<float>(ny);
    const Axis values(chart.values, chart.logValues, 8);
    for (size_t r = 0; r < ny; ++r)
        for (size_t c = 0; c < nx; ++c) {
            const size_t k = r * nx + c;
            const ImVec2 a(min.x + static_cast<float>(c) * cw, max.y - static_cast<float>(r + 1) * ch);
            const ImVec2 b(a.x + cw, a.y + ch);
            const double v = k < chart.values.size() ? chart.values[k] : NAN;
            if (std::isfinite(v) && (!chart.logValues || v > 0)) d->AddRectFilled(a, b, heatColor(values.fraction(v)));
            else d->AddRectFilled(a, b, IM_COL32(45, 45, 48, 255));
            if (k < chart.failed.size() && chart.failed[k])
                drawCross(d, ImVec2(0.5f * (a.x + b.x), 0.5f * (a.y + b.y)), 0.25f * std::min(cw, ch), kFailed,
                          std::max(1.0f, 0.08f * std::min(cw, ch)));
        }
    d->AddRect(min, max, kFrame);
    const auto labelEvery = [&](float cell) {
        return std::max<size_t>(1, static_cast<size_t>(std::ceil(4.5f * font / cell)));
    };
    const size_t sx = labelEvery(cw), sy = labelEvery(ch);
    for (size_t c = 0; c < nx; c += sx) {
        const std::string label = [&] { char t[32]; std::snprintf(t, sizeof t, "%.4g", chart.x[c]); return std::string(t); }();
        const ImVec2 size = ImGui::CalcTextSize(label.c_str());
        const float x = min.x + (static_cast<float>(c) + 0.5f) * cw;
        d->AddLine(ImVec2(x, max.y), ImVec2(x, max.y + 0.3f * font), kFrame);
        d->AddText(ImVec2(x - 0.5f * size.x, max.y + 0.4f * font), kText, label.c_str());
    }
    for (size_t r = 0; r < ny; r += sy) {
        const std::string label = [&] { char t[32]; std::snprintf(t, sizeof t, "%.4g", chart.y[r]); return std::string(t); }();
        const ImVec2 size = ImGui::CalcTextSize(label.c_str());
        const float y = max.y - (static_cast<float>(r) + 0.5f) * ch;
        d->AddLine(ImVec2(min.x - 0.3f * font, y), ImVec2(min.x, y), kFrame);
        d->AddText(ImVec2(min.x - 0.5f * font - size.x, y - 0.5f * size.y), kText, label.c_str());
    }
    // the colour bar, its ticks on the value axis
    const ImVec2 barMin(max.x + 1.5f * font, min.y), barMax(max.x + 2.7f * font, max.y);
    const int steps = 64;
    for (int k = 0; k < steps; ++k) {
        const float y0 = barMax.y - (barMax.y - barMin.y) * static_cast<float>(k + 1) / steps;
        const float y1 = barMax.y - (barMax.y - barMin.y) * static_cast<float>(k) / steps;
        d->AddRectFilled(ImVec2(barMin.x, y0), ImVec2(barMax.x, y1), heatColor((k + 0.5) / steps));
    }
    d->AddRect(barMin, barMax, kFrame);
    for (const auto& [v, label] : values.labelled()) {
        const double f = values.fraction(v);
        if (f < -1e-9 || f > 1 + 1e-9) continue;
        const float y = barMax.y - static_cast<float>(f) * (barMax.y - barMin.y);
        d->AddLine(ImVec2(barMax.x, y), ImVec2(barMax.x + 0.3f * font, y), kFrame);
        d->AddText(ImVec2(barMax.x + 0.5f * font, y - 0.5f * font), kText, label.c_str());
    }
    const ImVec2 valueSize = ImGui::CalcTextSize(chart.valueLabel.c_str());
    d->AddText(ImVec2(std::min(barMin.x, bottomRight.x - valueSize.x - 0.4f * font), bottomRight.y - 1.4f * font), kText,
               chart.valueLabel.c_str());
    if (std::find(chart.failed.begin(), chart.failed.end(), true) != chart.failed.end()) {
        const char* legend = "x: not ok (diverged, failed, invalid)";
        const ImVec2 size = ImGui::CalcTextSize(legend);
        d->AddText(ImVec2(max.x - size.x, topLeft.y + 1.7f * font), kFailed, legend);
    }
    const ImVec2 titleSize = ImGui::CalcTextSize(chart.title.c_str());
    d->AddText(ImVec2(0.5f * (min.x + max.x - titleSize.x), topLeft.y + 0.4f * font), kText, chart.title.c_str());
    d->AddText(ImVec2(topLeft.x + 0.4f * font, topLeft.y + 1.7f * font), kText, chart.yLabel.c_str());
    const ImVec2 xLabelSize = ImGui::CalcTextSize(chart.xLabel.c_str());
    d->AddText(ImVec2(0.5f * (min.x + max.x - xLabelSize.x), max.y + 1.8f * font), kText, chart.xLabel.c_str());
}

}  // namespace rfem::plot
