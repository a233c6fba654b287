// Axis ticks at "nice" values (1, 2, 2.5 or 5 × 10^k) and their labels. Pure, no ImGui.
#pragma once

#include <string>
#include <vector>

namespace rfem::plot {

struct Ticks {
    std::vector<double> values;  ///< Increasing, inside [lo, hi] (within rounding).
    double step = 0.0;           ///< Spacing of the values, > 0.
};

/// At most maxCount (≥ 2) ticks covering [lo, hi] at multiples of a nice step, as many as
/// fit. lo == hi is widened around the value; lo > hi is swapped; non-finite input gives none.
Ticks niceTicks(double lo, double hi, int maxCount);

/// The range [lo, hi] widened outwards to the enclosing multiples of niceTicks' step, so an
/// axis starts and ends on a tick.
void expandToNiceRange(double& lo, double& hi, int maxCount);

/// Label of `value` with as many decimals as `step` needs ("0.25", "-3", "1e-05"); exact zero
/// for values within rounding of 0.
std::string tickLabel(double value, double step);

}  // namespace rfem::plot
