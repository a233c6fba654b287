// One output time of a run as the viewer keeps it, shared read-only between threads.
#pragma once

#include <memory>
#include <vector>

#include "rfem/model.hpp"

namespace rfem::view {

/// One output time as the viewer keeps it: the tip traces, and the coordinates q (6n) for
/// drawing the deformed link (velocities are dropped to halve the memory of large models).
struct ViewSample {
    double t = 0.0;        ///< [s]
    TipDisplacement tip;
    Energies energy;
    std::vector<double> q;  ///< Generalised coordinates [q_1, …, q_n], 6 per RFE.
};
using SharedSample = std::shared_ptr<const ViewSample>;

}  // namespace rfem::view
