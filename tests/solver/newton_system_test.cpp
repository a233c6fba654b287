// The structured Newton solver of implicit methods against a dense solve of (I − γJ) x = b.
#include <gtest/gtest.h>

#include "newton_system.hpp"
#include "test_support.hpp"

namespace rfem {
namespace {

TEST(NewtonSystem, MatchesDenseSolveForAllVariantsAndStepSizes) {
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (const char* variant : {"static-linear", "linear", "nonlinear"}) {
        Scene scene = loadScene(test::scenePath("spinup.toml"), {std::string("model.variant=") + variant, "beam.n=9"});
        scene.model.rayleigh = {0.2, 1e-4};
        const Model model(scene.model);
        Eigen::VectorXd y(model.stateSize()), b(model.stateSize());
        for (int k = 0; k < y.size(); ++k) y[k] = 1e-2 * u(rng), b[k] = u(rng);
        BlockJacobian J;
        model.stateJacobian(7.0, y.data(), J);
        const Eigen::MatrixXd dense = test::linearise(model, 7.0, y).stateMatrix;
        for (double gamma : {1e-5, 1e-3, 1e-1}) {
            NewtonSystem system;
            system.factorFirstOrder(J, gamma);
            Eigen::VectorXd x = b;
            system.solveFirstOrder(x.data());
            const Eigen::MatrixXd A = Eigen::MatrixXd::Identity(y.size(), y.size()) - gamma * dense;
            const Eigen::VectorXd reference = A.partialPivLu().solve(b);
            // backward error at rounding level for any γ; forward error where A is well conditioned
            const double backward = (A * x - b).norm() / (A.norm() * x.norm());
            EXPECT_LT(backward, 1e-14) << variant << " γ = " << gamma;
            if (gamma <= 1e-3) {
                EXPECT_LT((x - reference).norm(), 1e-9 * reference.norm()) << variant << " γ = " << gamma;
            }
        }
    }
}

}  // namespace
}  // namespace rfem
