#include "plot/nice_ticks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rfem::plot {
namespace {

// The smallest nice step (1, 2, 2.5, 5 × 10^k) that is ≥ rawStep.
double niceStepAtLeast(double rawStep) {
    const double magnitude = std::pow(10.0, std::floor(std::log10(rawStep)));
    for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
        if (m * magnitude >= rawStep * (1.0 - 1e-12)) return m * magnitude;
    return 10.0 * magnitude;
}

void widenDegenerate(double& lo, double& hi) {
    if (lo > hi) std::swap(lo, hi);
    if (hi - lo <= 1e-12 * std::max(std::abs(lo), std::abs(hi)) || hi == lo) {
        const double pad = lo == 0.0 ? 1.0 : 0.1 * std::abs(lo);
        lo -= pad, hi += pad;
    }
}

}  // namespace

Ticks niceTicks(double lo, double hi, int maxCount) {
    Ticks ticks;
    if (!std::isfinite(lo) || !std::isfinite(hi)) return ticks;
    maxCount = std::max(2, maxCount);
    widenDegenerate(lo, hi);
    // the smallest nice step whose ticks inside [lo, hi] number at most maxCount: as many
    // ticks as allowed (starting below the even split, which may leave too few inside)
    double step = niceStepAtLeast(0.1 * (hi - lo) / (maxCount - 1));
    for (;;) {
        const double first = std::ceil(lo / step - 1e-9), last = std::floor(hi / step + 1e-9);
        if (last - first + 1 <= maxCount) {
            for (double k = first; k <= last; k += 1.0) ticks.values.push_back(k * step == 0.0 ? 0.0 : k * step);
            break;
        }
        step = niceStepAtLeast(step * 1.0001);
    }
    ticks.step = step;
    return ticks;
}

void expandToNiceRange(double& lo, double& hi, int maxCount) {
    if (!std::isfinite(lo) || !std::isfinite(hi)) return;
    widenDegenerate(lo, hi);
    // a range straddling zero needs ticks below, at and above it: at least three
    maxCount = std::max(3, maxCount);
    // widening can add a tick at each end, so leave room for two more
    double step = niceStepAtLeast((hi - lo) / std::max(1, maxCount - 3));
    for (;;) {
        const double newLo = std::floor(lo / step + 1e-9) * step, newHi = std::ceil(hi / step - 1e-9) * step;
        if ((newHi - newLo) / step + 1 <= maxCount + 1e-9) {
            lo = newLo, hi = newHi;
            return;
        }
        step = niceStepAtLeast(step * 1.0001);
    }
}

std::string tickLabel(double value, double step) {
    if (std::abs(value) < 1e-9 * step) return "0";
    char text[32];
    const double biggest = std::max(std::abs(value), step);
    // 2.5 × 10^k steps need one more digit than their magnitude
    const double stepExponent = std::floor(std::log10(step) + 1e-9);
    const double mantissa = step / std::pow(10.0, stepExponent);
    const int extra = std::abs(mantissa - std::round(mantissa)) > 1e-6 ? 1 : 0;
    if (biggest >= 1e5 || (step < 1e-3 && biggest < 1e-2)) {
        // scientific when fixed notation would need many digits
        const int decimals = static_cast<int>(std::floor(std::log10(biggest) + 1e-9) - stepExponent) + extra;
        std::snprintf(text, sizeof text, "%.*e", std::clamp(decimals, 0, 6), value);
    } else {
        const int decimals = std::max(0, static_cast<int>(-stepExponent)) + extra;
        std::snprintf(text, sizeof text, "%.*f", decimals, value);
    }
    return text;
}

}  // namespace rfem::plot
