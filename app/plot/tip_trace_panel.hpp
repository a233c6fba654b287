// The tip-trace panel: U2, U3, θ and U against t (docs/model.md §5) as four charts of drawTracePlot
// (2×2 on wide panels, else stacked), with a title and a time cursor. Used by the viewer and `rfem snapshot --plot`.
#pragma once

#include <imgui.h>

#include <string>
#include <vector>

namespace rfem::plot {

/// Tip traces as columns of equal length, t increasing.
struct TipTraces {
    std::vector<double> t;      ///< [s]
    std::vector<double> U2;     ///< −u1 [m]
    std::vector<double> U3;     ///< −u2 [m]
    std::vector<double> theta;  ///< twist φ_n3 [rad]
    std::vector<double> U;      ///< longitudinal u3 [m]
};

struct TipPanelOptions {
    std::string title;       ///< Top line, e.g. the scene's title.
    double tEnd = 1.0;       ///< Right end of every time axis [s] (the left is 0).
    double showUpTo = 1e300; ///< Samples after this time are not drawn [s].
    bool showCursor = true;
    double cursor = 0.0;     ///< Time marked on every chart [s].
};

/// Draws the panel filling [topLeft, bottomRight] (screen pixels). Needs a current ImGui context.
void drawTipTracePanel(ImDrawList* drawList, ImVec2 topLeft, ImVec2 bottomRight, const TipTraces& traces,
                       const TipPanelOptions& options);

}  // namespace rfem::plot
