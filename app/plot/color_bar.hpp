// A vertical colour bar with its title, unit and end values, drawn with an ImDrawList: the key
// to the field the 3D view colours the link by (viewer and snapshots alike).
#pragma once

#include <imgui.h>

#include <functional>
#include <string>

namespace rfem::plot {

/// `colorAt(s, rgb)` gives the colour at s in [0, 1] (bottom to top). The bar is `size` large,
/// labelled "title [unit]" above and the values lo and hi beside its ends; the whole key ends
/// at `bottomRight` (its backing included). A bar shorter than 8 lines has the unit alone above it.
void drawColorBar(ImDrawList* drawList, ImVec2 bottomRight, ImVec2 size, const std::string& title, const std::string& unit,
                  double lo, double hi, const std::function<void(double, float*)>& colorAt);

/// "1.23e+03"-style short text of a field value with its unit ("12.5 N m").
std::string formatFieldValue(double value, const std::string& unit);

}  // namespace rfem::plot
