#include "plot/log_axis.hpp"

#include <algorithm>
#include <cmath>

namespace rfem::plot {

double LogAxis::fraction(double v) const {
    return (std::log10(v) - loExponent) / static_cast<double>(hiExponent - loExponent);
}

LogAxis makeLogAxis(double lo, double hi, int maxTicks) {
    LogAxis axis;
    if (!(lo > 0.0) || !(hi > 0.0) || !std::isfinite(lo) || !std::isfinite(hi)) {
        axis.loExponent = -1, axis.hiExponent = 0;
    } else {
        if (lo > hi) std::swap(lo, hi);
        // the small slack keeps an exact decade (1e-6 computed as 9.99999e-7) on its own decade
        axis.loExponent = static_cast<int>(std::floor(std::log10(lo) + 1e-9));
        axis.hiExponent = static_cast<int>(std::ceil(std::log10(hi) - 1e-9));
        if (axis.hiExponent <= axis.loExponent) axis.hiExponent = axis.loExponent + 1;
    }
    maxTicks = std::max(2, maxTicks);
    const int decades = axis.hiExponent - axis.loExponent;
    axis.tickStride = std::max(1, (decades + maxTicks - 2) / (maxTicks - 1));
    // strides land on multiples of the stride so that labels read 1e-6, 1e-4, ... not 1e-5, 1e-3
    // when the stride is 2; the axis is widened to start and end on one
    const int s = axis.tickStride;
    axis.loExponent = static_cast<int>(std::floor(static_cast<double>(axis.loExponent) / s)) * s;
    axis.hiExponent = static_cast<int>(std::ceil(static_cast<double>(axis.hiExponent) / s)) * s;
    if (axis.hiExponent <= axis.loExponent) axis.hiExponent = axis.loExponent + s;
    for (int e = axis.loExponent; e <= axis.hiExponent; e += s) axis.tickExponents.push_back(e);
    return axis;
}

std::string decadeLabel(int exponent) {
    if (exponent == 0) return "1";
    if (exponent == 1) return "10";
    return "1e" + std::to_string(exponent);
}

}  // namespace rfem::plot
