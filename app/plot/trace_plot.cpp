#include "plot/trace_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "plot/nice_ticks.hpp"

namespace rfem::plot {
namespace {

// Room for labels around the data area [px], in units of the font height.
constexpr float kLeftMargin = 5.5f, kBottomMargin = 2.8f, kTopMargin = 2.6f, kRightMargin = 2.2f;

struct Mapping {
    double xLo, xHi, yLo, yHi;
    ImVec2 min, max;  // data area on screen
    ImVec2 operator()(double x, double y) const {
        return {static_cast<float>(min.x + (x - xLo) / (xHi - xLo) * (max.x - min.x)),
                static_cast<float>(max.y - (y - yLo) / (yHi - yLo) * (max.y - min.y))};
    }
};

void yRangeOf(const std::vector<PlotSeries>& series, double xLo, double xHi, double& lo, double& hi) {
    lo = INFINITY, hi = -INFINITY;
    for (const PlotSeries& s : series)
        for (std::size_t i = 0; i < s.count; ++i)
            if (s.x[i] >= xLo && s.x[i] <= xHi && std::isfinite(s.y[i])) lo = std::min(lo, s.y[i]), hi = std::max(hi, s.y[i]);
    if (!std::isfinite(lo)) lo = -1.0, hi = 1.0;
}

void drawCurve(ImDrawList* drawList, const Mapping& map, const PlotSeries& s) {
    std::vector<ImVec2> points;
    points.reserve(s.count);
    for (std::size_t i = 0; i < s.count; ++i) {
        if (s.x[i] < map.xLo || s.x[i] > map.xHi || !std::isfinite(s.y[i])) continue;
        const ImVec2 p = map(s.x[i], s.y[i]);
        // skip points closer than half a pixel: long traces stay cheap to draw
        if (!points.empty() && std::abs(p.x - points.back().x) < 0.5f && std::abs(p.y - points.back().y) < 0.5f) continue;
        points.push_back(p);
    }
    if (points.size() >= 2) drawList->AddPolyline(points.data(), static_cast<int>(points.size()), s.color, false, 1.6f);
}

}  // namespace

PlotFrame drawTracePlot(ImDrawList* drawList, ImVec2 topLeft, ImVec2 bottomRight, const std::vector<PlotSeries>& series,
                   const PlotAxes& axes, const PlotColors& colors) {
    const float font = ImGui::GetFontSize();
    drawList->AddRectFilled(topLeft, bottomRight, colors.background);
    Mapping map{axes.xMin, axes.xMax > axes.xMin ? axes.xMax : axes.xMin + 1.0, 0.0, 1.0,
                ImVec2(topLeft.x + kLeftMargin * font, topLeft.y + kTopMargin * font),
                ImVec2(bottomRight.x - kRightMargin * font, bottomRight.y - kBottomMargin * font)};
    if (map.max.x - map.min.x < 10.0f || map.max.y - map.min.y < 10.0f) return {};  // too small to say anything

    const int maxXTicks = std::max(2, static_cast<int>((map.max.x - map.min.x) / (6.0f * font)));
    const int maxYTicks = std::max(2, static_cast<int>((map.max.y - map.min.y) / (2.2f * font)));
    yRangeOf(series, map.xLo, map.xHi, map.yLo, map.yHi);
    expandToNiceRange(map.yLo, map.yHi, maxYTicks);

    const Ticks xTicks = niceTicks(map.xLo, map.xHi, maxXTicks), yTicks = niceTicks(map.yLo, map.yHi, maxYTicks);
    for (double x : xTicks.values) {
        const ImVec2 p = map(x, map.yLo);
        drawList->AddLine(ImVec2(p.x, map.min.y), ImVec2(p.x, map.max.y), colors.grid);
        drawList->AddLine(ImVec2(p.x, map.max.y), ImVec2(p.x, map.max.y + 0.35f * font), colors.frame);
        const std::string label = tickLabel(x, xTicks.step);
        const ImVec2 size = ImGui::CalcTextSize(label.c_str());
        drawList->AddText(ImVec2(p.x - 0.5f * size.x, map.max.y + 0.45f * font), colors.text, label.c_str());
    }
    for (double y : yTicks.values) {
        const ImVec2 p = map(map.xLo, y);
        drawList->AddLine(ImVec2(map.min.x, p.y), ImVec2(map.max.x, p.y), colors.grid);
        drawList->AddLine(ImVec2(map.min.x - 0.35f * font, p.y), ImVec2(map.min.x, p.y), colors.frame);
        const std::string label = tickLabel(y, yTicks.step);
        const ImVec2 size = ImGui::CalcTextSize(label.c_str());
        drawList->AddText(ImVec2(map.min.x - 0.5f * font - size.x, p.y - 0.5f * size.y), colors.text, label.c_str());
    }

    drawList->PushClipRect(map.min, map.max, true);
    for (const PlotSeries& s : series) drawCurve(drawList, map, s);
    for (std::size_t k = 0; k < axes.markers.size(); ++k) {
        const PlotMarker& m = axes.markers[k];
        if (m.x < map.xLo || m.x > map.xHi) continue;
        const float x = map(m.x, 0.0).x;
        drawList->AddLine(ImVec2(x, map.min.y), ImVec2(x, map.max.y), m.color, 2.0f);
        const ImVec2 size = ImGui::CalcTextSize(m.text.c_str());
        const float textX = x + 0.3f * font + size.x <= map.max.x ? x + 0.3f * font : std::max(map.min.x, x - 0.3f * font - size.x);
        drawList->AddText(ImVec2(textX, map.min.y + (1.2f + 1.1f * static_cast<float>(k)) * font), m.color, m.text.c_str());
    }
    if (axes.showCursor && axes.cursorX >= map.xLo && axes.cursorX <= map.xHi) {
        const float x = map(axes.cursorX, 0.0).x;
        drawList->AddLine(ImVec2(x, map.min.y), ImVec2(x, map.max.y), colors.cursor, 1.5f);
    }
    drawList->PopClipRect();
    drawList->AddRect(map.min, map.max, colors.frame);

    if (axes.showCursor && axes.cursorX >= map.xLo && axes.cursorX <= map.xHi) {
        char text[64];
        std::snprintf(text, sizeof text, "%.3g %s", axes.cursorX, axes.cursorUnit.c_str());
        const ImVec2 size = ImGui::CalcTextSize(text);
        const float x = std::clamp(map(axes.cursorX, 0.0).x - 0.5f * size.x, map.min.x, map.max.x - size.x);
        drawList->AddText(ImVec2(x, map.min.y - 1.1f * font), colors.cursor, text);
    }

    // title centred above, y label above the y axis, x label centred below
    const ImVec2 titleSize = ImGui::CalcTextSize(axes.title.c_str());
    drawList->AddText(ImVec2(0.5f * (map.min.x + map.max.x - titleSize.x), topLeft.y + 0.3f * font), colors.text,
                      axes.title.c_str());
    drawList->AddText(ImVec2(topLeft.x + 0.4f * font, topLeft.y + 0.3f * font), colors.text, axes.yLabel.c_str());
    const ImVec2 xLabelSize = ImGui::CalcTextSize(axes.xLabel.c_str());
    drawList->AddText(ImVec2(0.5f * (map.min.x + map.max.x - xLabelSize.x), map.max.y + 1.5f * font), colors.text,
                      axes.xLabel.c_str());

    // legend: a swatch and the label per labelled series, in the data area's top-right corner
    std::vector<const PlotSeries*> listed;
    for (const PlotSeries& s : series)
        if (!s.label.empty()) listed.push_back(&s);
    float legendWidth = 0.0f;
    for (const PlotSeries* s : listed) legendWidth = std::max(legendWidth, ImGui::CalcTextSize(s->label.c_str()).x);
    if (!listed.empty()) {
        const float swatch = 1.5f * font, line = 1.2f * font;
        const ImVec2 boxMin(map.max.x - legendWidth - swatch - 1.2f * font, map.min.y + 0.4f * font);
        const ImVec2 boxMax(map.max.x - 0.4f * font, boxMin.y + line * static_cast<float>(listed.size()) + 0.4f * font);
        drawList->AddRectFilled(boxMin, boxMax, (colors.background & 0x00FFFFFFu) | 0xD0000000u);
        drawList->AddRect(boxMin, boxMax, colors.grid);
        for (std::size_t k = 0; k < listed.size(); ++k) {
            const float y = boxMin.y + 0.2f * font + line * static_cast<float>(k);
            drawList->AddLine(ImVec2(boxMin.x + 0.4f * font, y + 0.5f * line), ImVec2(boxMin.x + 0.4f * font + swatch, y + 0.5f * line),
                              listed[k]->color, 2.5f);
            drawList->AddText(ImVec2(boxMin.x + 0.8f * font + swatch, y), colors.text, listed[k]->label.c_str());
        }
    }
    return PlotFrame{map.min, map.max, map.xLo, map.xHi, map.yLo, map.yHi};
}

}  // namespace rfem::plot
