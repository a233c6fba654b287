// Natural frequencies (docs/model.md §7): the RFEM cantilever converges to Euler–Bernoulli from
// above with order 2 in n; the paper's stepped link has a converging spectrum too.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "test_support.hpp"

namespace rfem {
namespace {

constexpr double kLambdaL[] = {1.875104068711961, 4.694091132974175, 7.854757438237613};

// Frequencies [rad/s] of the DOFs `dofs` of every RFE (e.g. {0, 4}: x1 and φ2, bending
// along axis 1), ascending.
Eigen::VectorXd frequencies(const Model& model, std::initializer_list<int> dofs) {
    const Eigen::MatrixXd K = test::probedStiffness(model);
    const Eigen::VectorXd M = test::massVector(model);
    std::vector<int> idx;
    for (int i = 0; i < model.rfeCount(); ++i)
        for (int d : dofs) idx.push_back(6 * i + d);
    const int m = static_cast<int>(idx.size());
    Eigen::MatrixXd A(m, m);
    for (int r = 0; r < m; ++r)
        for (int c = 0; c < m; ++c) A(r, c) = K(idx[r], idx[c]) / std::sqrt(M[idx[r]] * M[idx[c]]);
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(A, Eigen::EigenvaluesOnly);
    return es.eigenvalues().cwiseMax(0.0).cwiseSqrt();
}

// A slender test beam: the same bending stiffness E J2 with 10⁴ times less rotary inertia and
// a 100× stiffer shear, so that its continuous limit is the Euler–Bernoulli beam.
Segment eulerBernoulliSegment(double length) {
    Segment s = test::uniformSegment(length);
    s.E *= 1e4;
    s.J2 /= 1e4;
    s.G *= 1e2;  // stiffer still would make the eigenproblem ill-conditioned
    return s;
}

// The first three bending frequencies approach (λL)² √(EJ/(ρF L⁴)) from above, error ∝ 1/n².
TEST(Frequencies, CantileverConvergesToEulerBernoulliWithOrderTwo) {
    const double L = 8.0;
    const Segment s = eulerBernoulliSegment(L);
    const double scale = std::sqrt(s.E * s.J2 / (s.rho * s.F * std::pow(L, 4)));
    std::vector<Eigen::VectorXd> errors;
    for (int n : {10, 20, 40, 80}) {
        ModelDefinition def;
        def.segments = {s};
        def.n = n;
        def.variant = Variant::StaticLinear;
        const Eigen::VectorXd w = frequencies(Model(def), {0, 4});
        Eigen::VectorXd e(3);
        for (int i = 0; i < 3; ++i) {
            const double exact = kLambdaL[i] * kLambdaL[i] * scale;
            e[i] = (w[i] - exact) / exact;
            EXPECT_GT(e[i], 0.0) << "mode " << i + 1 << " n " << n << ": RFEM should be stiffer";
        }
        errors.push_back(e);
    }
    for (int i = 0; i < 3; ++i) {
        const double order = std::log2(errors[2][i] / errors[3][i]);
        EXPECT_NEAR(order, 2.0, 0.1) << "mode " << i + 1;
        EXPECT_LT(errors[3][i], 2e-3) << "mode " << i + 1;
    }
}

// The section properties enter as they should: doubling E J2 scales bending by √2.
TEST(Frequencies, BendingScalesWithSquareRootOfStiffness) {
    ModelDefinition def;
    def.segments = {eulerBernoulliSegment(8.0)};
    def.n = 12;
    def.variant = Variant::StaticLinear;
    const double w1 = frequencies(Model(def), {0, 4})[0];
    def.segments[0].E *= 2.0;
    const double w2 = frequencies(Model(def), {0, 4})[0];
    EXPECT_NEAR(w2 / w1, std::sqrt(2.0), 1e-5);  // shear and rotary inertia: ~1e-6
}

// The paper's stepped, offset link: its full spectrum (all 6n modes) converges as n grows,
// with successive differences of the first modes shrinking about 4× per doubling of n.
TEST(Frequencies, SteppedLinkSpectrumConverges) {
    std::vector<Eigen::VectorXd> spectra;
    for (int n : {6, 12, 24, 48}) {
        ModelDefinition def;
        def.segments = test::paperSegments();
        def.n = n;
        def.variant = Variant::StaticLinear;
        const Eigen::VectorXd w = frequencies(Model(def), {0, 1, 2, 3, 4, 5});
        ASSERT_EQ(w.size(), 6 * n);
        EXPECT_GT(w[0], 0.0);
        spectra.push_back(w.head(4));
    }
    for (int i = 0; i < 4; ++i) {
        const double d1 = spectra[1][i] - spectra[2][i], d2 = spectra[2][i] - spectra[3][i];
        EXPECT_GT(std::abs(d1 / d2), 3.0) << "mode " << i + 1;
        EXPECT_LT(std::abs(d2 / spectra[3][i]), 2e-3) << "mode " << i + 1;
    }
    std::printf("stepped link, n = 48: first modes [rad/s] %.4f %.4f %.4f %.4f\n", spectra[3][0], spectra[3][1],
                spectra[3][2], spectra[3][3]);
}

}  // namespace
}  // namespace rfem
