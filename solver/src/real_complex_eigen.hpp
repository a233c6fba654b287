// The eigen-decomposition of a real 3×3 matrix with one real eigenvalue and a complex pair, as
// the collocation methods need of A⁻¹ (integrator_collocation.cpp), in closed form: a general
// eigensolver for three constants costs more compile time than all the rest of that file.
#pragma once

#include <Eigen/Core>

namespace rfem {

/// M v = γ v and M w = μ w with μ = α + iβ (β > 0), w = a + ib; T = [v, a, b], so that
/// M T = T Λ with Λ = [[γ, 0, 0], [0, α, β], [0, −β, α]].
struct RealComplexEigen {
    double gamma = 0.0, alpha = 0.0, beta = 0.0;
    Eigen::Matrix3d T = Eigen::Matrix3d::Zero();
    bool ok = false;  ///< False if M has three real eigenvalues.
};

RealComplexEigen realComplexEigen(const Eigen::Matrix3d& M);

}  // namespace rfem
