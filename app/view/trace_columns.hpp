// The traces of one run as columns, for the plot widget (which takes arrays).
#pragma once

#include <vector>

#include "view/view_sample.hpp"

namespace rfem::view {

struct TraceColumns {
    std::vector<double> t, U2, U3, theta, U;  ///< [s], [m], [m], [rad], [m]
    void clear() { t.clear(), U2.clear(), U3.clear(), theta.clear(), U.clear(); }
    void append(const ViewSample& s) {
        t.push_back(s.t);
        U2.push_back(s.tip.U2);
        U3.push_back(s.tip.U3);
        theta.push_back(s.tip.theta);
        U.push_back(s.tip.U);
    }
    std::size_t size() const { return t.size(); }
};

}  // namespace rfem::view
