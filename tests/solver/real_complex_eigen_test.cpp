// The closed-form 3×3 eigen-decomposition of the collocation methods: eigenvalues and T against
// matrices built from known ones, and M T = T Λ on the methods' own A⁻¹.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <random>

#include "real_complex_eigen.hpp"

namespace rfem {
namespace {

Eigen::Matrix3d blockOf(double gamma, double alpha, double beta) {
    Eigen::Matrix3d L;
    L << gamma, 0, 0, 0, alpha, beta, 0, -beta, alpha;
    return L;
}

void expectDecomposes(const Eigen::Matrix3d& M, const RealComplexEigen& e) {
    ASSERT_TRUE(e.ok);
    EXPECT_GT(e.beta, 0.0);
    EXPECT_GT(std::abs(e.T.determinant()), 1e-8 * e.T.norm() * e.T.norm() * e.T.norm()) << "T invertible";
    const Eigen::Matrix3d residual = M * e.T - e.T * blockOf(e.gamma, e.alpha, e.beta);
    EXPECT_LT(residual.norm(), 1e-12 * M.norm() * e.T.norm()) << residual;
}

TEST(RealComplexEigen, RecoversKnownEigenvaluesOfRandomMatrices) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-3.0, 3.0);
    for (int trial = 0; trial < 200; ++trial) {
        const double gamma = u(rng), alpha = u(rng), beta = 0.1 + std::abs(u(rng));
        Eigen::Matrix3d S;
        for (int i = 0; i < 9; ++i) S(i) = u(rng);
        if (std::abs(S.determinant()) < 0.1) continue;
        const Eigen::Matrix3d M = S * blockOf(gamma, alpha, beta) * S.inverse();
        const RealComplexEigen e = realComplexEigen(M);
        const double scale = std::max({std::abs(gamma), std::abs(alpha), beta});
        EXPECT_NEAR(e.gamma, gamma, 1e-9 * scale) << trial;
        EXPECT_NEAR(e.alpha, alpha, 1e-9 * scale) << trial;
        EXPECT_NEAR(e.beta, beta, 1e-9 * scale) << trial;
        expectDecomposes(M, e);
    }
}

// Radau IIA and Gauss–Legendre with three stages: the eigenvalues of A⁻¹ as Hairer & Wanner
// tabulate them for RADAU5 (γ = 3.6378…, α ± iβ = 2.6810… ± 3.0504…i) and the Gauss ones
// from the same polynomial identities (trace = Σ 1/a-eigenvalues, det = 1/det A).
TEST(RealComplexEigen, DecomposesTheCollocationMatrices) {
    const double r6 = std::sqrt(6.0), r15 = std::sqrt(15.0);
    Eigen::Matrix3d radau, gauss;
    radau << (88.0 - 7.0 * r6) / 360.0, (296.0 - 169.0 * r6) / 1800.0, (-2.0 + 3.0 * r6) / 225.0,
        (296.0 + 169.0 * r6) / 1800.0, (88.0 + 7.0 * r6) / 360.0, (-2.0 - 3.0 * r6) / 225.0, (16.0 - r6) / 36.0,
        (16.0 + r6) / 36.0, 1.0 / 9.0;
    gauss << 5.0 / 36.0, 2.0 / 9.0 - r15 / 15.0, 5.0 / 36.0 - r15 / 30.0, 5.0 / 36.0 + r15 / 24.0, 2.0 / 9.0,
        5.0 / 36.0 - r15 / 24.0, 5.0 / 36.0 + r15 / 30.0, 2.0 / 9.0 + r15 / 15.0, 5.0 / 36.0;
    const RealComplexEigen er = realComplexEigen(radau.inverse());
    EXPECT_NEAR(er.gamma, 3.637834252744496, 1e-12);
    EXPECT_NEAR(er.alpha, 2.681082873627752, 1e-12);
    EXPECT_NEAR(er.beta, 3.050430199247411, 1e-12);
    expectDecomposes(radau.inverse(), er);
    const Eigen::Matrix3d gi = gauss.inverse();
    const RealComplexEigen eg = realComplexEigen(gi);
    EXPECT_NEAR(eg.gamma + 2.0 * eg.alpha, gi.trace(), 1e-12);
    EXPECT_NEAR(eg.gamma * (eg.alpha * eg.alpha + eg.beta * eg.beta), 1.0 / gauss.determinant(), 1e-9);
    expectDecomposes(gi, eg);
}

TEST(RealComplexEigen, ThreeRealEigenvaluesAreReported) {
    Eigen::Matrix3d M;
    M << 2, 1, 0, 1, 3, 1, 0, 1, 4;  // symmetric
    EXPECT_FALSE(realComplexEigen(M).ok);
}

}  // namespace
}  // namespace rfem
