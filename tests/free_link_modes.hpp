// The paper's link clamped to a base at rest (static-linear, M q̈ + K q = 0) and its natural
// modes by a dense eigensolve: exact solutions q(t) = shape cos(ω t) for the integrator tests.
#pragma once

#include <Eigen/Eigenvalues>
#include <cmath>

#include "test_support.hpp"

namespace rfem::test {

// The paper's link, clamped to a base at rest, static-linear: M q̈ + K q = 0.
inline Model freeLink(int n) {
    ModelDefinition def;
    def.segments = paperSegments();
    def.n = n;
    def.variant = Variant::StaticLinear;
    return Model(def);
}

struct Mode {
    double omega;
    Eigen::VectorXd shape;  // q (6n), scaled to a 1 mm largest displacement
};

// Mode k (0 = lowest, −1 = highest) of (M, K).
inline Mode modeOf(const Model& model, int k) {
    const Eigen::MatrixXd K = stiffnessMatrix(model);
    const Eigen::VectorXd invSqrtM = massDiagonal(model).cwiseSqrt().cwiseInverse();
    const Eigen::MatrixXd A = invSqrtM.asDiagonal() * K * invSqrtM.asDiagonal();
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(A);
    const int index = k >= 0 ? k : static_cast<int>(A.rows()) + k;
    Eigen::VectorXd shape = invSqrtM.asDiagonal() * es.eigenvectors().col(index);
    shape *= 1e-3 / shape.cwiseAbs().maxCoeff();
    return {std::sqrt(es.eigenvalues()[index]), shape};
}

}  // namespace rfem::test
