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

// A planar view's Jacobian (two RFEs' in-plane coordinates per 12-block, BlockJacobian::
// rfesPerBlock = 2) is solved on 3×3 blocks per RFE: against dense solves of the same matrix,
// for the real and the complex system, first-order and reduced, with an odd n (a phantom RFE).
TEST(NewtonSystem, PlanarViewsThreeByThreeBlocksMatchDenseSolves) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int n : {7, 8}) {
        const Scene scene = loadScene(test::scenePath("uniform_spinup.toml"),
                                      {"beam.n=" + std::to_string(n), "model.coordinates=planar"});
        const Model full(scene.model);
        const Model view = full.planarView(1);
        Eigen::VectorXd y(view.stateSize());
        for (int k = 0; k < y.size(); ++k) y[k] = 1e-2 * u(rng);
        BlockJacobian J;
        view.stateJacobian(3.0, y.data(), J);
        ASSERT_EQ(J.rfesPerBlock, 2);
        const int blocks = static_cast<int>(J.diag.size()), size = 12 * blocks;
        const Eigen::MatrixXd dense = test::denseJacobian(J);
        // S = I − c1 D − c2 A on the q̈ rows (6 per block, in the reduced vectors' order)
        Eigen::MatrixXd A(6 * blocks, 6 * blocks), D(6 * blocks, 6 * blocks);
        for (int i = 0; i < blocks; ++i)
            for (int j = 0; j < blocks; ++j) {
                A.block<6, 6>(6 * i, 6 * j) = dense.block<6, 6>(12 * i + 6, 12 * j);
                D.block<6, 6>(6 * i, 6 * j) = dense.block<6, 6>(12 * i + 6, 12 * j + 6);
            }
        const Eigen::VectorXd b = Eigen::VectorXd::NullaryExpr(size, [&] { return u(rng); });
        const Eigen::VectorXd c = Eigen::VectorXd::NullaryExpr(size, [&] { return u(rng); });
        for (double gamma : {1e-4, 1e-2}) {
            NewtonSystem real;
            real.factorFirstOrder(J, gamma);
            Eigen::VectorXd x = b;
            real.solveFirstOrder(x.data());
            const Eigen::MatrixXd M = Eigen::MatrixXd::Identity(size, size) - gamma * dense;
            EXPECT_LT((M * x - b).norm() / (M.norm() * x.norm()), 1e-14) << "n = " << n << " γ = " << gamma;
            const Eigen::MatrixXd S = Eigen::MatrixXd::Identity(6 * blocks, 6 * blocks) - gamma * D - gamma * gamma * A;
            Eigen::VectorXd r = b.head(6 * blocks);
            real.solveReduced(r.data());
            EXPECT_LT((S * r - b.head(6 * blocks)).norm() / (S.norm() * r.norm()), 1e-14) << "n = " << n << " γ = " << gamma;

            const std::complex<double> g(gamma, 0.7 * gamma);
            ComplexNewtonSystem complex;
            complex.factorFirstOrder(J, g);
            Eigen::VectorXd re = b, im = c;
            complex.solveFirstOrder(re.data(), im.data());
            const Eigen::MatrixXcd Mc = Eigen::MatrixXcd::Identity(size, size) - g * dense.cast<std::complex<double>>();
            const Eigen::VectorXcd rhs = b.cast<std::complex<double>>() + std::complex<double>(0, 1) * c.cast<std::complex<double>>();
            const Eigen::VectorXcd xc = re.cast<std::complex<double>>() + std::complex<double>(0, 1) * im.cast<std::complex<double>>();
            EXPECT_LT((Mc * xc - rhs).norm() / (Mc.norm() * xc.norm()), 1e-14) << "n = " << n << " γ = " << g;
            const Eigen::MatrixXcd Sc = Eigen::MatrixXcd::Identity(6 * blocks, 6 * blocks) - g * D.cast<std::complex<double>>() -
                                        g * g * A.cast<std::complex<double>>();
            Eigen::VectorXd rr = b.head(6 * blocks), ri = c.head(6 * blocks);
            complex.solveReduced(rr.data(), ri.data());
            const Eigen::VectorXcd xr = rr.cast<std::complex<double>>() + std::complex<double>(0, 1) * ri.cast<std::complex<double>>();
            EXPECT_LT((Sc * xr - rhs.head(6 * blocks)).norm() / (Sc.norm() * xr.norm()), 1e-14) << "n = " << n << " γ = " << g;
        }
    }
}

// The collocation methods' joint solve (both systems in the same passes on a planar view's
// Jacobian, one after the other on a full one) is the two solves, to the bit: the same operations.
TEST(NewtonSystem, SolveReducedTogetherIsBothSolves) {
    std::mt19937 rng(23);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (const char* coordinates : {"planar", "full"})
        for (int n : {7, 8}) {
            const Scene scene = loadScene(test::scenePath("uniform_spinup.toml"),
                                          {"beam.n=" + std::to_string(n), std::string("model.coordinates=") + coordinates});
            const Model full(scene.model);
            const Model model = std::string(coordinates) == "planar" ? full.planarView(1) : full;
            Eigen::VectorXd y(model.stateSize());
            for (int k = 0; k < y.size(); ++k) y[k] = 1e-2 * u(rng);
            BlockJacobian J;
            model.stateJacobian(3.0, y.data(), J);
            const double c = 0.02;
            const std::complex<double> cc(0.015, 0.011);
            NewtonSystem real;
            ComplexNewtonSystem complex;
            real.factor(J, c, c * c);
            complex.factor(J, cc, cc * cc);
            const int size = model.dofs();
            const Eigen::VectorXd b = Eigen::VectorXd::NullaryExpr(size, [&] { return u(rng); });
            const Eigen::VectorXd bre = Eigen::VectorXd::NullaryExpr(size, [&] { return u(rng); });
            const Eigen::VectorXd bim = Eigen::VectorXd::NullaryExpr(size, [&] { return u(rng); });
            Eigen::VectorXd x = b, re = bre, im = bim;
            real.solveReduced(x.data());
            complex.solveReduced(re.data(), im.data());
            Eigen::VectorXd xt = b, ret = bre, imt = bim;
            solveReducedTogether(real, xt.data(), complex, ret.data(), imt.data());
            EXPECT_GT(x.norm(), 0.0);
            EXPECT_EQ(xt, x) << coordinates << " n = " << n;
            EXPECT_EQ(ret, re) << coordinates << " n = " << n;
            EXPECT_EQ(imt, im) << coordinates << " n = " << n;
        }
}

}  // namespace
}  // namespace rfem
