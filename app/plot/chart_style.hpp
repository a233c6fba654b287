// The colours and the failure cross that the charts of rfem bench (work_precision_chart.cpp)
// and rfem sweep (sweep_chart.cpp) share, so that both read alike.
#pragma once

#include <imgui.h>

namespace rfem::plot {

inline constexpr ImU32 kBackground = IM_COL32(22, 24, 28, 255);
inline constexpr ImU32 kFrame = IM_COL32(150, 155, 165, 255);
inline constexpr ImU32 kGrid = IM_COL32(55, 60, 68, 255);
inline constexpr ImU32 kText = IM_COL32(220, 222, 228, 255);
inline constexpr ImU32 kFailed = IM_COL32(235, 60, 50, 255);

/// An X of half-width r [px] centred on c: a run that failed.
inline void drawCross(ImDrawList* d, ImVec2 c, float r, ImU32 color, float thickness = 2.2f) {
    d->AddLine(ImVec2(c.x - r, c.y - r), ImVec2(c.x + r, c.y + r), color, thickness);
    d->AddLine(ImVec2(c.x - r, c.y + r), ImVec2(c.x + r, c.y - r), color, thickness);
}

}  // namespace rfem::plot
