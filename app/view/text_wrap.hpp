// Wrapping a panel's text into lines at spaces only, never inside a number nor between a
// number and its unit ("off by 2.5 %" stays whole; ImGui's own wrapping also breaks after '.').
// No ImGui here: the width of a text comes from a callback, so that tests can count characters.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace rfem::view {

/// Lines of `text` no wider than `width` where possible (a single word wider than that gets a
/// line of its own). Breaks only at spaces, and not at a space between a number and a
/// following unit or '%' (a token of up to 4 characters such as "%", "s", "rad/s", "ms").
std::vector<std::string> wrapAtSpaces(const std::string& text, float width,
                                      const std::function<float(const std::string&)>& textWidth);

}  // namespace rfem::view
