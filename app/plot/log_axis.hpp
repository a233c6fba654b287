// A base-10 logarithmic axis: the range widened to whole decades, decade ticks and their labels
// ("1e-6", "1", "1e3"). Pure, no ImGui, so the tests check it without GL.
#pragma once

#include <string>
#include <vector>

namespace rfem::plot {

struct LogAxis {
    int loExponent = 0, hiExponent = 1;  ///< The axis spans [10^lo, 10^hi], hi > lo.
    std::vector<int> tickExponents;      ///< Decades with a tick, increasing, every `tickStride`.
    int tickStride = 1;

    /// Position of value v > 0 along the axis: 0 at 10^lo, 1 at 10^hi (outside for values beyond).
    double fraction(double v) const;
};

/// The axis over the positive finite values in [lo, hi], widened outwards to whole decades
/// (at least one decade). At most maxTicks (≥ 2) ticks: decades are skipped in equal strides
/// when the range is wide. Non-positive or non-finite bounds give the axis [1e-1, 1e0].
LogAxis makeLogAxis(double lo, double hi, int maxTicks);

/// Label of the decade 10^exponent: "1" for 0, "10" for 1, else "1e<exponent>" (ASCII).
std::string decadeLabel(int exponent);

}  // namespace rfem::plot
