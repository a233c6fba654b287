// The complex Newton matrices of the collocation methods, factored on split real and imaginary
// parts (split_complex_block_lu.hpp), against Eigen's dense complex LU of the same matrices.
#include <gtest/gtest.h>

#include <random>

#include "newton_system.hpp"
#include "split_complex_block_lu.hpp"
#include "test_support.hpp"

namespace rfem {
namespace {

using Complex = std::complex<double>;
using CMatrix = Eigen::MatrixXcd;

CMatrix joined(const SplitComplexBlock& b) { return b.re.cast<Complex>() + Complex(0.0, 1.0) * b.im.cast<Complex>(); }

TEST(SplitComplexBlockLu, InverseIsEigensWithPivoting) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int k = 0; k < 20; ++k) {
        SplitComplexBlock M;
        for (int r = 0; r < 6; ++r)
            for (int c = 0; c < 6; ++c) M.re(r, c) = u(rng), M.im(r, c) = u(rng);
        if (k % 2 == 1) M.re(0, 0) = M.im(0, 0) = 0.0, M.re(3, 3) = M.im(3, 3) = 0.0;  // pivoting needed
        if (k % 4 == 2) M.im.setZero();  // real
        const CMatrix dense = joined(M);
        const CMatrix reference = dense.fullPivLu().inverse();
        const CMatrix X = joined(inverse(M));
        EXPECT_LT((X - reference).norm(), 1e-12 * reference.norm()) << k;
        EXPECT_LT((X * dense - CMatrix::Identity(6, 6)).norm(), 1e-12 * reference.norm()) << k;
    }
}

// S = I − c1 D − c2 A assembled densely from the Jacobian's blocks
CMatrix denseS(const BlockJacobian& J, Complex c1, Complex c2) {
    const int n = static_cast<int>(J.diag.size());
    CMatrix S = CMatrix::Identity(6 * n, 6 * n);
    auto put = [&](int row, int col, const Eigen::Matrix<double, 12, 12>& b) {
        S.block(6 * row, 6 * col, 6, 6) -= c1 * b.block<6, 6>(6, 6).cast<Complex>() + c2 * b.block<6, 6>(6, 0).cast<Complex>();
    };
    for (int i = 0; i < n; ++i) {
        put(i, i, J.diag[i]);
        if (i > 0) put(i, i - 1, J.lower[i]);
        if (i + 1 < n) put(i, i + 1, J.upper[i]);
    }
    return S;
}

TEST(SplitComplexBlockLu, ComplexNewtonSystemSolvesTheDenseSystems) {
    std::mt19937 rng(23);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    // with SDE dampers (Rayleigh β) S's blocks off the diagonal have a D part; without them they
    // are a real A times −c2, which the factorisation takes by fewer products
    for (const char* variant : {"nonlinear", "exact"})
    for (const double beta : {1e-4, 0.0}) {
        Scene scene = loadScene(test::scenePath("spinup.toml"), {std::string("model.variant=") + variant, "beam.n=9"});
        scene.model.rayleigh = {0.2, beta};
        const Model model(scene.model);
        const int m = model.dofs();
        Eigen::VectorXd y(model.stateSize());
        for (int k = 0; k < y.size(); ++k) y[k] = 0.1 * u(rng);
        BlockJacobian J;
        model.stateJacobian(7.0, y.data(), J);
        for (int i = 1; i < 9; ++i)
            EXPECT_EQ((J.lower[i].block<6, 6>(6, 6).isZero(0.0)), beta == 0.0) << variant << " beta = " << beta << " block " << i;
        // radau5's complex eigenvalue pair of A⁻¹ is about 2.68 ± 3.05i: c = h/μ for h up to 0.1 s
        for (double h : {1e-4, 1e-2, 0.1}) {
            const Complex c = h / Complex(2.681, -3.050);
            ComplexNewtonSystem system;
            system.factor(J, c, c * c);
            Eigen::VectorXd re(m), im(m);
            for (int k = 0; k < m; ++k) re[k] = u(rng), im[k] = u(rng);
            const Eigen::VectorXcd b = re.cast<Complex>() + Complex(0.0, 1.0) * im.cast<Complex>();
            system.solveReduced(re.data(), im.data());
            const Eigen::VectorXcd x = re.cast<Complex>() + Complex(0.0, 1.0) * im.cast<Complex>();
            const CMatrix S = denseS(J, c, c * c);
            const Eigen::VectorXcd reference = S.partialPivLu().solve(b);
            const double backward = (S * x - b).norm() / (S.norm() * x.norm());
            EXPECT_LT(backward, 1e-14) << variant << " beta = " << beta << " h = " << h;
            EXPECT_LT((x - reference).norm(), 1e-9 * reference.norm()) << variant << " beta = " << beta << " h = " << h;
        }
    }
}

}  // namespace
}  // namespace rfem
