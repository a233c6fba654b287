#include "plot/work_precision_chart.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "plot/chart_style.hpp"
#include "plot/log_axis.hpp"

namespace rfem::plot {
namespace {

const ImU32 kMinorGrid = IM_COL32(36, 39, 45, 255);
const ImU32 kFloor = IM_COL32(200, 200, 205, 255);
const ImU32 kPredicted = IM_COL32(240, 180, 40, 255);

struct Range {
    double lo = INFINITY, hi = -INFINITY;
    void add(double v) {
        if (v > 0.0 && std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
    }
};

float legendHeight(size_t rows, float font) { return 1.15f * font * static_cast<float>(rows) + 0.6f * font; }

void drawDiamond(ImDrawList* d, ImVec2 c, float r, ImU32 color) {
    d->AddQuad(ImVec2(c.x, c.y - r), ImVec2(c.x + r, c.y), ImVec2(c.x, c.y + r), ImVec2(c.x - r, c.y), color, 2.2f);
}

// pointing down: the error is somewhere below
void drawFloorTriangle(ImDrawList* d, ImVec2 c, float r, ImU32 color) {
    d->AddTriangleFilled(ImVec2(c.x - r, c.y - 0.6f * r), ImVec2(c.x + r, c.y - 0.6f * r), ImVec2(c.x, c.y + r), kBackground);
    d->AddTriangle(ImVec2(c.x - r, c.y - 0.6f * r), ImVec2(c.x + r, c.y - 0.6f * r), ImVec2(c.x, c.y + r), color, 2.0f);
}

void drawMarker(ImDrawList* d, Marker m, ImVec2 c, float font) {
    switch (m) {
        case Marker::FailedCross: drawCross(d, c, 0.3f * font, kFailed); break;
        case Marker::FloorTriangle: drawFloorTriangle(d, c, 0.4f * font, kFloor); break;
        case Marker::PredictedDiamond: drawDiamond(d, c, 0.4f * font, kPredicted); break;
    }
}

struct LegendLayout {
    float column = 0.0f, height = 0.0f;
    size_t entries = 0, rows = 0;
};

LegendLayout legendLayout(float width, const std::vector<LogSeries>& series, const std::vector<MarkerEntry>& markers) {
    const float font = ImGui::GetFontSize(), swatch = 1.6f * font;
    LegendLayout l;
    for (const LogSeries& s : series) l.column = std::max(l.column, ImGui::CalcTextSize(s.label.c_str()).x);
    for (const MarkerEntry& m : markers) l.column = std::max(l.column, ImGui::CalcTextSize(m.label.c_str()).x);
    l.column += swatch + 2.0f * font;
    l.entries = series.size() + markers.size();
    const size_t columns = std::max<size_t>(1, std::min(l.entries, static_cast<size_t>(width / l.column)));
    l.rows = (l.entries + columns - 1) / columns;
    l.height = legendHeight(l.rows, font);
    return l;
}

}  // namespace

std::vector<MarkerEntry> markersUsed(const LogChartSpec& chart) {
    bool failed = false, predicted = false, floor = false;
    for (const LogSeries& s : chart.series) {
        failed |= !s.failedX.empty();
        predicted |= !s.predictedX.empty();
        for (bool f : s.atFloor) floor |= f;
    }
    std::vector<MarkerEntry> out;
    if (failed) out.push_back({Marker::FailedCross, chart.failedLabel});
    if (predicted) out.push_back({Marker::PredictedDiamond, chart.predictedLabel});
    if (floor && chart.floorY > 0) out.push_back({Marker::FloorTriangle, chart.atFloorLabel});
    return out;
}

float legendStripHeight(float width, const std::vector<LogSeries>& series, const std::vector<MarkerEntry>& markers) {
    return legendLayout(width, series, markers).height;
}

ImU32 seriesColor(size_t index) {
    static const ImU32 palette[] = {
        IM_COL32(90, 170, 255, 255),  IM_COL32(255, 170, 60, 255),  IM_COL32(110, 210, 110, 255),
        IM_COL32(200, 130, 255, 255), IM_COL32(255, 230, 90, 255),  IM_COL32(80, 220, 220, 255),
        IM_COL32(255, 120, 190, 255), IM_COL32(180, 180, 180, 255), IM_COL32(160, 120, 70, 255),
        IM_COL32(150, 255, 190, 255),
    };
    return palette[index % (sizeof palette / sizeof palette[0])];
}

void drawLogLogChart(ImDrawList* d, ImVec2 topLeft, ImVec2 bottomRight, const LogChartSpec& chart) {
    const float font = ImGui::GetFontSize();
    d->AddRectFilled(topLeft, bottomRight, kBackground);

    Range xs, ys;
    for (const LogSeries& s : chart.series) {
        for (double v : s.x) xs.add(v);
        for (double v : s.y) ys.add(v);
        for (double v : s.failedX) xs.add(v);
    }
    if (chart.xLo < chart.xHi) xs.lo = chart.xLo, xs.hi = chart.xHi;
    if (chart.yLo < chart.yHi) ys.lo = chart.yLo, ys.hi = chart.yHi;
    const LogAxis xAxis = makeLogAxis(xs.lo, xs.hi, 8), yAxis = makeLogAxis(ys.lo, ys.hi, 12);

    // data area: room for tick labels left, axis label below, title and failure band above
    const ImVec2 min(topLeft.x + 5.0f * font, topLeft.y + 5.0f * font);
    const ImVec2 max(bottomRight.x - 1.2f * font, bottomRight.y - 3.4f * font);
    if (max.x - min.x < 4 * font || max.y - min.y < 4 * font) return;
    const float bandY = min.y - 1.3f * font;  // the failure band, above the top decade
    auto toX = [&](double v) { return min.x + static_cast<float>(xAxis.fraction(v)) * (max.x - min.x); };
    auto toY = [&](double v) { return max.y - static_cast<float>(yAxis.fraction(v)) * (max.y - min.y); };

    // grid: decades, and faint 2..9 lines when decades are few enough to show them
    for (const LogAxis* axis : {&xAxis, &yAxis}) {
        const bool isX = axis == &xAxis;
        const int decades = axis->hiExponent - axis->loExponent;
        for (int e = axis->loExponent; e < axis->hiExponent && decades <= 8; ++e)
            for (int m = 2; m <= 9; ++m) {
                const double v = m * std::pow(10.0, e);
                if (isX) d->AddLine(ImVec2(toX(v), min.y), ImVec2(toX(v), max.y), kMinorGrid);
                else d->AddLine(ImVec2(min.x, toY(v)), ImVec2(max.x, toY(v)), kMinorGrid);
            }
        for (int e : axis->tickExponents) {
            const double v = std::pow(10.0, e);
            const std::string label = decadeLabel(e);
            const ImVec2 size = ImGui::CalcTextSize(label.c_str());
            if (isX) {
                d->AddLine(ImVec2(toX(v), min.y), ImVec2(toX(v), max.y), kGrid);
                if (chart.xMarks.empty())  // marks label the axis instead
                    d->AddText(ImVec2(toX(v) - 0.5f * size.x, max.y + 0.4f * font), kText, label.c_str());
            } else {
                d->AddLine(ImVec2(min.x, toY(v)), ImVec2(max.x, toY(v)), kGrid);
                d->AddText(ImVec2(min.x - 0.5f * font - size.x, toY(v) - 0.5f * size.y), kText, label.c_str());
            }
        }
    }
    for (double v : chart.xMarks) {
        char label[32];
        std::snprintf(label, sizeof label, "%g", v);
        const ImVec2 size = ImGui::CalcTextSize(label);
        d->AddLine(ImVec2(toX(v), min.y), ImVec2(toX(v), max.y), kGrid);
        d->AddText(ImVec2(toX(v) - 0.5f * size.x, max.y + 0.4f * font), kText, label);
    }
    if (chart.floorY > 0 && yAxis.fraction(chart.floorY) > 0 && yAxis.fraction(chart.floorY) < 1) {
        const float y = toY(chart.floorY), dash = 0.6f * font;
        for (float x = min.x; x < max.x; x += 2 * dash)
            d->AddLine(ImVec2(x, y), ImVec2(std::min(x + dash, max.x), y), kFloor, 1.5f);
        const ImVec2 size = ImGui::CalcTextSize(chart.floorLabel.c_str());
        // below the line: nothing is drawn there (runs below the floor sit on it)
        d->AddText(ImVec2(max.x - size.x - 0.4f * font, y + 0.5f * font), kFloor, chart.floorLabel.c_str());
    }
    d->AddRect(min, max, kFrame);
    bool anyFailed = false, anyPredicted = false;
    for (const LogSeries& s : chart.series) anyFailed |= !s.failedX.empty(), anyPredicted |= !s.predictedX.empty();
    if (anyFailed || anyPredicted) {  // the band's name: a run there has no error to plot
        const char* name = anyFailed ? "no result" : "unstable";
        const ImVec2 size = ImGui::CalcTextSize(name);
        d->AddText(ImVec2(min.x - 0.4f * font - size.x, bandY - 0.5f * size.y), anyFailed ? kFailed : kPredicted, name);
    }

    // lines and markers, clipped to the data area (and the band for the crosses)
    d->PushClipRect(ImVec2(min.x - 6, bandY - 0.8f * font), ImVec2(max.x + 6, max.y + 6), true);
    for (const LogSeries& s : chart.series) {
        std::vector<ImVec2> points;
        std::vector<bool> onFloor;
        for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
            const bool floor = i < s.atFloor.size() && s.atFloor[i] && chart.floorY > 0;
            const double y = floor ? chart.floorY : s.y[i];
            if (s.x[i] > 0 && y > 0 && std::isfinite(s.x[i]) && std::isfinite(y))
                points.emplace_back(toX(s.x[i]), toY(y)), onFloor.push_back(floor);
        }
        if (points.size() >= 2) d->AddPolyline(points.data(), static_cast<int>(points.size()), s.color, 0, 1.8f);
        for (size_t i = 0; i < points.size(); ++i) {
            if (!onFloor[i]) {
                d->AddCircleFilled(points[i], 0.28f * font, s.color);
                continue;
            }
            drawFloorTriangle(d, points[i], 0.4f * font, kFloor);
            d->AddCircleFilled(points[i], 0.14f * font, s.color);  // whose triangle
        }
        for (double x : s.predictedX)
            if (x > 0 && std::isfinite(x)) {
                drawDiamond(d, ImVec2(toX(x), bandY), 0.4f * font, kPredicted);
                d->AddCircleFilled(ImVec2(toX(x), bandY + 0.65f * font), 0.14f * font, s.color);  // whose diamond
            }
        for (double x : s.failedX)
            if (x > 0 && std::isfinite(x)) {
                drawCross(d, ImVec2(toX(x), bandY), 0.3f * font, kFailed);
                d->AddCircleFilled(ImVec2(toX(x), bandY + 0.55f * font), 0.14f * font, s.color);  // whose cross
            }
    }
    d->PopClipRect();

    // title, axis labels
    const ImVec2 titleSize = ImGui::CalcTextSize(chart.title.c_str());
    d->AddText(ImVec2(0.5f * (min.x + max.x - titleSize.x), topLeft.y + 0.4f * font), kText, chart.title.c_str());
    d->AddText(ImVec2(topLeft.x + 0.4f * font, topLeft.y + 1.8f * font), kText, chart.yLabel.c_str());
    const ImVec2 xLabelSize = ImGui::CalcTextSize(chart.xLabel.c_str());
    d->AddText(ImVec2(0.5f * (min.x + max.x - xLabelSize.x), max.y + 1.8f * font), kText, chart.xLabel.c_str());

    if (chart.legend == LegendPlace::None) return;
    const std::vector<MarkerEntry> markers = markersUsed(chart);
    float width = 0.0f;
    for (const MarkerEntry& m : markers) width = std::max(width, ImGui::CalcTextSize(m.label.c_str()).x);
    for (const LogSeries& s : chart.series) width = std::max(width, ImGui::CalcTextSize(s.label.c_str()).x);
    width += 3.6f * font;
    const float height = legendHeight(chart.series.size() + markers.size(), font);
    const ImVec2 at = chart.legend == LegendPlace::LowerLeft
                          ? ImVec2(min.x + 0.5f * font, max.y - 0.5f * font - height)
                          : ImVec2(max.x - 0.5f * font - width, min.y + 0.5f * font);
    drawLegendStrip(d, at, width, chart.series, markers);
}

float drawLegendStrip(ImDrawList* d, ImVec2 topLeft, float width, const std::vector<LogSeries>& series,
                      const std::vector<MarkerEntry>& markers) {
    const float font = ImGui::GetFontSize(), swatch = 1.6f * font;
    const LegendLayout layout = legendLayout(width, series, markers);
    const float column = layout.column, height = layout.height;
    const size_t entries = layout.entries, rows = layout.rows;
    d->AddRectFilled(topLeft, ImVec2(topLeft.x + width, topLeft.y + height), IM_COL32(10, 11, 14, 220));
    d->AddRect(topLeft, ImVec2(topLeft.x + width, topLeft.y + height), kGrid);
    for (size_t k = 0; k < entries; ++k) {
        const float x = topLeft.x + 0.4f * font + static_cast<float>(k / rows) * column;
        const float y = topLeft.y + 0.3f * font + static_cast<float>(k % rows) * 1.15f * font;
        const ImVec2 mid(x + 0.5f * swatch, y + 0.5f * font);
        if (k < series.size()) {
            d->AddLine(ImVec2(x, mid.y), ImVec2(x + swatch, mid.y), series[k].color, 2.0f);
            d->AddCircleFilled(mid, 0.25f * font, series[k].color);
            d->AddText(ImVec2(x + swatch + 0.5f * font, y), kText, series[k].label.c_str());
        } else {
            const MarkerEntry& m = markers[k - series.size()];
            drawMarker(d, m.marker, mid, font);
            d->AddText(ImVec2(x + swatch + 0.5f * font, y), kText, m.label.c_str());
        }
    }
    return height;
}

}  // namespace rfem::plot
