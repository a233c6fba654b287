#include "rfem/studies/tip_series.hpp"

#include <algorithm>
#include <cmath>

#include "rfem/studies/record.hpp"
#include "tip_components.hpp"

namespace rfem::studies {

TraceComparison compareTraces(const TipSeries& a, const TipSeries& reference) {
    TraceComparison c;
    std::array<double, 4> peak{};
    for (const TipDisplacement& d : reference.tip) {
        const auto v = asArray(d);
        for (int k = 0; k < 4; ++k) peak[k] = std::max(peak[k], std::abs(v[k]));
    }
    const size_t count = std::min(a.t.size(), reference.t.size());
    for (size_t i = 0; i < count; ++i) {
        if (std::abs(a.t[i] - reference.t[i]) > 1e-9 * std::max(1.0, reference.t[i])) break;
        const auto x = asArray(a.tip[i]), y = asArray(reference.tip[i]);
        for (int k = 0; k < 4; ++k) c.maxAbs[k] = std::max(c.maxAbs[k], std::abs(x[k] - y[k]));
        c.samplesCompared = i + 1;
    }
    for (int k = 0; k < 4; ++k) c.maxRel[k] = peak[k] > 0.0 ? c.maxAbs[k] / peak[k] : kNotMeasured;
    return c;
}

}  // namespace rfem::studies
