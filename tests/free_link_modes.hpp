// The paper's link clamped to a base at rest (static-linear, M q̈ + K q = 0) and its natural
// modes by a dense eigensolve: exact solutions q(t) = shape cos(ω t) for the integrator tests,
// and a run's error against one.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "rfem/integrators.hpp"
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
    const Eigen::MatrixXd K = probedStiffness(model);
    const Eigen::VectorXd invSqrtM = massVector(model).cwiseSqrt().cwiseInverse();
    const Eigen::MatrixXd A = invSqrtM.asDiagonal() * K * invSqrtM.asDiagonal();
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(A);
    const int index = k >= 0 ? k : static_cast<int>(A.rows()) + k;
    Eigen::VectorXd shape = invSqrtM.asDiagonal() * es.eigenvectors().col(index);
    shape *= 1e-3 / shape.cwiseAbs().maxCoeff();
    return {std::sqrt(es.eigenvalues()[index]), shape};
}

// Max error of q over a run from the mode's shape at rest against the exact q(t) = shape cos(ω t),
// relative to 1 mm, sampled every `outputInterval`.
inline double modalError(const Model& model, const Mode& mode, const SolverOptions& options, double end,
                         double outputInterval) {
    RunControl control;
    control.keepStates = true;
    const Eigen::VectorXd y0 = stateOf(mode.shape, Eigen::VectorXd::Zero(mode.shape.size()));
    control.initialState.assign(y0.data(), y0.data() + y0.size());
    const RunResult r = integrate(model, options, {end, outputInterval}, control);
    EXPECT_EQ(r.status, RunStatus::Ok) << r.message;
    double err = 0.0;
    for (const Sample& s : r.samples)
        for (int i = 0; i < model.rfeCount(); ++i)
            for (int j = 0; j < 6; ++j)
                err = std::max(err, std::abs(s.y[12 * i + j] - mode.shape[6 * i + j] * std::cos(mode.omega * s.t)));
    return err / 1e-3;
}

}  // namespace rfem::test
