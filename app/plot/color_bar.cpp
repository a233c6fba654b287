#include "plot/color_bar.hpp"

#include <algorithm>
#include <cstdio>

namespace rfem::plot {

std::string formatFieldValue(double value, const std::string& unit) {
    char text[48];
    std::snprintf(text, sizeof text, "%.3g", value);
    return unit.empty() ? std::string(text) : std::string(text) + " " + unit;
}

void drawColorBar(ImDrawList* drawList, ImVec2 bottomRight, ImVec2 size, const std::string& title, const std::string& unit,
                  double lo, double hi, const std::function<void(double, float*)>& colorAt) {
    const float font = ImGui::GetFontSize();
    // a small picture gets the unit alone above the bar: the title would cover the link
    const bool compact = size.y < 8.0f * font;
    const std::string heading = compact ? (unit.empty() ? std::string() : "[" + unit + "]")
                                        : unit.empty() ? title : title + " [" + unit + "]";
    const ImVec2 headingSize = ImGui::CalcTextSize(heading.c_str());
    const std::string top = formatFieldValue(hi, ""), bottom = formatFieldValue(lo, "");
    const float labels = ImGui::CalcTextSize(top.size() > bottom.size() ? top.c_str() : bottom.c_str()).x;
    const float width = std::max(headingSize.x, size.x + 0.4f * font + labels);
    const ImVec2 topLeft(bottomRight.x - width - 0.4f * font, bottomRight.y - size.y - headingSize.y - 1.0f * font);
    drawList->AddRectFilled(ImVec2(topLeft.x - 0.4f * font, topLeft.y - 0.3f * font),
                            ImVec2(topLeft.x + width + 0.4f * font, topLeft.y + headingSize.y + 0.5f * font + size.y + 0.5f * font),
                            IM_COL32(0, 0, 0, 150));
    drawList->AddText(topLeft, IM_COL32(230, 232, 238, 255), heading.c_str());
    const ImVec2 bar(topLeft.x, topLeft.y + headingSize.y + 0.4f * font);
    constexpr int kSteps = 32;
    for (int k = 0; k < kSteps; ++k) {
        float upper[3], lower[3];
        colorAt(1.0 - static_cast<double>(k) / kSteps, upper);
        colorAt(1.0 - static_cast<double>(k + 1) / kSteps, lower);
        const ImU32 a = ImGui::ColorConvertFloat4ToU32(ImVec4(upper[0], upper[1], upper[2], 1.0f));
        const ImU32 b = ImGui::ColorConvertFloat4ToU32(ImVec4(lower[0], lower[1], lower[2], 1.0f));
        const float y0 = bar.y + size.y * k / kSteps, y1 = bar.y + size.y * (k + 1) / kSteps;
        drawList->AddRectFilledMultiColor(ImVec2(bar.x, y0), ImVec2(bar.x + size.x, y1), a, a, b, b);
    }
    drawList->AddRect(bar, ImVec2(bar.x + size.x, bar.y + size.y), IM_COL32(200, 200, 200, 255));
    const float labelX = bar.x + size.x + 0.4f * font;
    drawList->AddText(ImVec2(labelX, bar.y - 0.1f * font), IM_COL32(230, 232, 238, 255), top.c_str());
    drawList->AddText(ImVec2(labelX, bar.y + size.y - 0.9f * font), IM_COL32(230, 232, 238, 255), bottom.c_str());
}

}  // namespace rfem::plot
