// The four tip displacements (U2, U3, θ, U) as an array, in that order, for the loops over them
// of the tip series and the error budget.
#pragma once

#include <array>

#include "rfem/model.hpp"

namespace rfem::studies {

inline std::array<double, 4> asArray(const TipDisplacement& d) { return {d.U2, d.U3, d.theta, d.U}; }

}  // namespace rfem::studies
