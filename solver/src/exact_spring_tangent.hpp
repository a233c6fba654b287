// The part of the exact variant's Jacobian that turns with the elements: the stiffness
// Bᵀ diag(c, k) B of every SDE's springs (and Bᵀ diag(dc, dk) B of its dampers), B = ∂(d, θ)/∂
// (poses), without the terms of the stresses times second derivatives of (d, θ).
//
// Why it is kept apart: the axial and shear springs are stiff (ω_max h ≈ 370 on WII at dt
// 50 ms) and act along the elements' own axes, so their blocks in the {r}-axes coordinates of
// the state rotate with the elements. A Jacobian frozen a step earlier, or taken at the step's
// start rather than at its stages, misses a rotation δ of those axes by c δ in the stiff
// directions and c δ² in the soft ones: (ω_max h)² δ² ≈ 1 already at δ ≈ 3e-3 rad, so Newton
// stops contracting (in the paper's model the springs act in fixed coordinates and J's stiff
// part is constant). The collocation methods therefore keep J − T(y_J) from the full Jacobian
// at y_J and add T at each step's predicted stages: O(n), no right-hand side.
#pragma once

#include "rfem/model.hpp"

namespace rfem {

/// Adds `sign` × the turning spring/damper tangent at state y (12n) to the q̈ rows of J
/// (∂q̈/∂q and ∂q̈/∂q̇, in the model's interleaved state order). Exact variant only.
void addExactSpringTangent(const Model& model, const double* y, double sign, BlockJacobian& J);

/// J's q̈ rows = base's + `sign` × the same tangent, in one pass (J's kinematic rows, and its blocks
/// no SDE reaches, upper[n − 1] and lower[0], are left as they are: the collocation methods'
/// turn, whose J and base agree there).
void setExactSpringTangent(const Model& model, const double* y, double sign, const BlockJacobian& base, BlockJacobian& J);

/// The q̈ rows of a BlockJacobian's blocks alone (6 × 12 each: ∂q̈/∂q, ∂q̈/∂q̇), half its memory:
/// what the collocation methods keep of J − T between turns (a whole second Jacobian crowded
/// the L2 cache).
struct AccelerationRows {
    std::vector<Eigen::Matrix<double, 6, 12>> lower, diag, upper;
};
/// setExactSpringTangent from kept rows (the turn: J = base + T) ...
void setExactSpringTangent(const Model& model, const double* y, double sign, const AccelerationRows& base, BlockJacobian& J);
/// ... and into them (the refresh: J's rows − T, every block of J).
void setExactSpringTangent(const Model& model, const double* y, double sign, const BlockJacobian& base, AccelerationRows& J);

}  // namespace rfem
