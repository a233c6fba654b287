// The exact variant on a planar view (planar_exact.cpp): what the collocation methods need
// beyond the right-hand side and its Jacobian.
#pragma once

#include "rfem/model.hpp"

namespace rfem {

/// addExactSpringTangent (exact_spring_tangent.hpp) on a planar view of the exact variant:
/// adds `sign` × the turning spring/damper tangent at the reduced state y (the view's layout,
/// two RFEs per 12-block) to the q̈ rows of the view's Jacobian J.
void addPlanarExactSpringTangent(const Model& view, const double* y, double sign, BlockJacobian& J);

}  // namespace rfem
