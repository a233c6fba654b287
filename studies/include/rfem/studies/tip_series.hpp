// The tip traces of a run (U2, U3, θ, U at the output times) and their comparison with those of
// another run: what every study measures its runs by.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "rfem/model.hpp"

namespace rfem::studies {

/// Tip traces at the output times of a run.
struct TipSeries {
    std::vector<double> t;
    std::vector<TipDisplacement> tip;
};

/// Max |a − reference| and that over the reference's peak, per trace (U2, U3, theta, U), over
/// the samples both have at the same times.
struct TraceComparison {
    std::array<double, 4> maxAbs{}, maxRel{};
    size_t samplesCompared = 0;
};
TraceComparison compareTraces(const TipSeries& a, const TipSeries& reference);

}  // namespace rfem::studies
