// The assembled equations of motion: analytic Jacobian against finite differences, O(n)
// structure, the variants' terms, loads and energies.
#include <gtest/gtest.h>

#include "rfem/scene.hpp"
#include "test_support.hpp"

namespace rfem {
namespace {

Eigen::VectorXd randomState(const Model& model, std::mt19937& rng, double scale) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Eigen::VectorXd y(model.stateSize());
    for (int k = 0; k < y.size(); ++k) y[k] = scale * u(rng);
    return y;
}

Eigen::MatrixXd denseJacobian(const Model& model, double t, const Eigen::VectorXd& y) {
    BlockJacobian bj;
    model.stateJacobian(t, y.data(), bj);
    return test::denseJacobian(bj);
}

class JacobianTest : public ::testing::TestWithParam<const char*> {};

TEST_P(JacobianTest, AnalyticJacobianMatchesFiniteDifferences) {
    Scene scene = loadScene(test::scenePath("spinup.toml"));
    parseVariant(GetParam(), scene.model.variant);
    scene.model.rayleigh = {0.3, 2e-4};
    scene.model.segments[1].retardation = 1e-3;
    const Model model(scene.model);
    std::mt19937 rng(7);
    const Eigen::VectorXd y = randomState(model, rng, 1e-2);
    const double t = 6.3;
    auto f = [&](const Eigen::VectorXd& x) {
        Eigen::VectorXd yd(x.size());
        model.stateDerivative(t, x.data(), yd.data());
        return yd;
    };
    // ẏ is quadratic in q and linear in q̇, so central differences are exact up to rounding
    // and a large step keeps rounding small
    const Eigen::MatrixXd fd = test::finiteDifferenceJacobian(f, y, 1e-3);
    const Eigen::MatrixXd J = denseJacobian(model, t, y);
    EXPECT_LT(test::relativeError(J, fd), 1e-6) << "variant " << GetParam();
    // entry by entry, so that the small Coriolis and centrifugal entries are checked too
    for (int r = 0; r < J.rows(); ++r)
        for (int c = 0; c < J.cols(); ++c)
            ASSERT_NEAR(J(r, c), fd(r, c), 1e-7 * std::abs(fd(r, c)) + 1e-6) << "entry " << r << ", " << c;
}

INSTANTIATE_TEST_SUITE_P(Variants, JacobianTest,
                         ::testing::Values("static-linear", "static-nonlinear", "linear", "nonlinear"));

}  // namespace
}  // namespace rfem
