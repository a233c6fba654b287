#include "view/model_checks.hpp"

#include <algorithm>
#include <cmath>

namespace rfem::view {

double peakRotation(const std::vector<SharedSample>& samples) {
    double peak = 0.0;
    for (const SharedSample& s : samples)
        for (std::size_t rfe = 0; rfe < s->q.size() / 6; ++rfe)
            for (std::size_t j = 3; j < 6; ++j) peak = std::max(peak, std::abs(s->q[6 * rfe + j]));  // φ1..φ3
    return peak;
}

}  // namespace rfem::view
