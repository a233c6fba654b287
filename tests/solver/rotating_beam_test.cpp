// A uniform cantilever spinning at a constant rate Ω about an axis through its root,
// perpendicular to it (hub radius 0), linearised about its steady deformed state:
// - the nonlinear variant reproduces the flapwise frequencies of Wright et al. / Hodges &
//   Rutkowski (docs/model.md §7), which rise with Ω through the centrifugal tension;
// - the linear variant lacks that stiffening: in the plane of rotation it softens and, once Ω
//   exceeds the first in-plane frequency, has a positive real eigenvalue (it diverges).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "test_support.hpp"

namespace rfem {
namespace {

constexpr double kBladeLength = 8.0;

// One rotary joint about z of {0} turning at the constant rate Ω; {r} has axis 3 (the beam)
// along x1 and axis 2 along −z1, the spin axis: flapwise is axis 2, in-plane is axis 1.
Model spinningBeam(double omega, Variant variant, int n) {
    ModelDefinition def;
    Segment s = test::uniformSegment(kBladeLength);
    s.J2 = s.J1;  // isotropic section
    def.segments = {s};
    def.n = n;
    def.variant = variant;
    DhJoint joint;
    joint.profile.kind = JointProfile::Kind::SpinUp;
    joint.profile.rate = omega;
    joint.profile.duration = 1.0;
    joint.profile.start = -10.0;  // the spin-up is long over: constant rate from t = 0
    def.base.joints = {joint};
    def.base.lastToBase << 0, 0, 1, 0, -1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 0, 1;
    return Model(def);
}

// Residual of the equations at rest in {r}: (C + K) q + F + Ω(q) − Q = −M q̈(q, q̇ = 0).
Eigen::VectorXd residual(const Model& model, const Eigen::VectorXd& q) {
    const Eigen::VectorXd y = test::stateOf(q, Eigen::VectorXd::Zero(q.size()));
    Eigen::VectorXd yd(y.size());
    model.stateDerivative(0.0, y.data(), yd.data());
    const Eigen::VectorXd M = test::massVector(model);
    Eigen::VectorXd r(q.size());
    for (int i = 0; i < q.size() / 6; ++i) r.segment<6>(6 * i) = -M.segment<6>(6 * i).cwiseProduct(yd.segment<6>(12 * i + 6));
    return r;
}

// Steady deformed state under constant spin, by Newton's method on the residual.
Eigen::VectorXd steadyState(const Model& model) {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(model.dofs());
    for (int it = 0; it < 30; ++it) {
        const Eigen::VectorXd r = residual(model, q);
        const test::Linearisation lin = test::linearise(model, 0.0, test::stateOf(q, Eigen::VectorXd::Zero(q.size())));
        const Eigen::VectorXd dq = lin.stiffness.partialPivLu().solve(r);
        q -= dq;
        if (dq.norm() <= 1e-14 * std::max(1e-12, q.norm())) break;
    }
    EXPECT_LT(residual(model, q).norm(), 1e-8);
    return q;
}

// Frequencies of a subset of DOFs per RFE, from its stiffness block (checked to be decoupled
// from the other DOFs in stiffness; the small gyroscopic coupling of the section's rotary
// inertia is checked against the full state-space eigenvalues instead).
Eigen::VectorXd subsetFrequencies(const Model& model, const Eigen::VectorXd& q, std::initializer_list<int> dofs) {
    const test::Linearisation lin = test::linearise(model, 0.0, test::stateOf(q, Eigen::VectorXd::Zero(q.size())));
    std::vector<int> in, out;
    for (int k = 0; k < model.dofs(); ++k)
        (std::find(dofs.begin(), dofs.end(), k % 6) != dofs.end() ? in : out).push_back(k);
    double coupling = 0.0, scale = lin.stiffness.cwiseAbs().maxCoeff();
    for (int r : in)
        for (int c : out)
            coupling = std::max({coupling, std::abs(lin.stiffness(r, c)), std::abs(lin.stiffness(c, r))});
    EXPECT_LT(coupling, 1e-10 * scale) << "the subset is coupled to the other DOFs";
    const int m = static_cast<int>(in.size());
    Eigen::MatrixXd A(m, m);
    for (int r = 0; r < m; ++r)
        for (int c = 0; c < m; ++c) A(r, c) = lin.stiffness(in[r], in[c]) / lin.M[in[r]];
    const Eigen::EigenSolver<Eigen::MatrixXd> es(A, false);
    std::vector<double> w;
    for (int k = 0; k < m; ++k) w.push_back(std::sqrt(std::max(0.0, es.eigenvalues()[k].real())));
    std::sort(w.begin(), w.end());
    // the full linearised system has an eigenvalue ±iω at the subset's lowest frequency
    const Eigen::EigenSolver<Eigen::MatrixXd> full(lin.stateMatrix, false);
    double nearest = INFINITY;
    for (int k = 0; k < full.eigenvalues().size(); ++k)
        nearest = std::min(nearest, std::abs(std::abs(full.eigenvalues()[k].imag()) - w[0]));
    EXPECT_LT(nearest, 1e-6 * w[0]) << "the subset mode is not a mode of the whole system";
    return Eigen::Map<Eigen::VectorXd>(w.data(), m);
}

double frequencyScale() {  // √(E J / (ρ F L⁴))
    const Segment s = test::uniformSegment(kBladeLength);
    return std::sqrt(s.E * s.J1 / (s.rho * s.F * std::pow(kBladeLength, 4)));
}

// ω̄(γ) of the first flapwise mode at n = 20 within 0.5% of the published table for γ ≤ 8.
TEST(RotatingBeam, NonlinearVariantReproducesFlapwiseStiffening) {
    const double gammas[] = {0, 2, 4, 6, 8};
    const double published[] = {3.5160, 4.1373, 5.5850, 7.3604, 9.2568};
    for (int k = 0; k < 5; ++k) {
        const Model model = spinningBeam(gammas[k] * frequencyScale(), Variant::Nonlinear, 20);
        const Eigen::VectorXd q = steadyState(model);
        const double w = subsetFrequencies(model, q, {1, 3})[0] / frequencyScale();
        EXPECT_NEAR(w, published[k], 0.005 * published[k]) << "γ = " << gammas[k];
        std::printf("γ = %g: ω̄ = %.4f (published %.4f, %+.2f%%)\n", gammas[k], w, published[k],
                    100.0 * (w / published[k] - 1.0));
    }
}

// Without Ω(q) the flapwise frequency does not rise with the spin.
TEST(RotatingBeam, LinearVariantDoesNotStiffen) {
    const double gamma = 4.0;
    const Model model = spinningBeam(gamma * frequencyScale(), Variant::Linear, 20);
    const Eigen::VectorXd q = steadyState(model);
    const double w = subsetFrequencies(model, q, {1, 3})[0] / frequencyScale();
    EXPECT_LT(w, 3.5160 * 1.005);
}

double largestRealPart(const Model& model, const Eigen::VectorXd& q, double* imagOfIt) {
    const test::Linearisation lin = test::linearise(model, 0.0, test::stateOf(q, Eigen::VectorXd::Zero(q.size())));
    const Eigen::EigenSolver<Eigen::MatrixXd> es(lin.stateMatrix, false);
    double best = -INFINITY;
    for (int k = 0; k < es.eigenvalues().size(); ++k)
        if (es.eigenvalues()[k].real() > best) best = es.eigenvalues()[k].real(), *imagOfIt = es.eigenvalues()[k].imag();
    return best;
}

// The linear variant is stable below the first in-plane frequency and has a positive real
// eigenvalue above it; the nonlinear variant stays stable there.
TEST(RotatingBeam, LinearVariantIsUnstableAboveFirstInPlaneFrequency) {
    const int n = 12;
    const double inPlane = subsetFrequencies(spinningBeam(0.0, Variant::Linear, n), Eigen::VectorXd::Zero(6 * n), {0, 4})[0];
    double imag = 0.0;
    {
        const Model below = spinningBeam(0.9 * inPlane, Variant::Linear, n);
        EXPECT_LT(largestRealPart(below, steadyState(below), &imag), 1e-6 * inPlane);
    }
    {
        const Model above = spinningBeam(1.1 * inPlane, Variant::Linear, n);
        const double re = largestRealPart(above, steadyState(above), &imag);
        EXPECT_GT(re, 0.05 * inPlane);
        EXPECT_LT(std::abs(imag), 1e-6 * inPlane) << "the unstable eigenvalue is real";
    }
    {
        const Model nonlinear = spinningBeam(1.1 * inPlane, Variant::Nonlinear, n);
        EXPECT_LT(largestRealPart(nonlinear, steadyState(nonlinear), &imag), 1e-6 * inPlane);
    }
}

}  // namespace
}  // namespace rfem

namespace rfem {
namespace {

// Centrifugal elongation of a uniform beam spinning about an axis through its root: the tip
// moves out by ρ Ω² L³ / (3E) as n grows (docs/model.md §7), here within 0.5% at n = 20 and closer
// at n = 40.
TEST(RotatingBeam, CentrifugalElongationApproachesBeamTheory) {
    const Segment s = test::uniformSegment(kBladeLength);
    const double omega = 6.0, exact = s.rho * omega * omega * std::pow(kBladeLength, 3) / (3.0 * s.E);
    double previous = INFINITY;
    for (int n : {10, 20, 40}) {
        const Model model = spinningBeam(omega, Variant::Nonlinear, n);
        const Eigen::VectorXd q = steadyState(model);
        const double err = std::abs(model.tipDisplacement(q.data()).U - exact) / exact;
        std::printf("n = %d: U = %.6e m, ρΩ²L³/(3E) = %.6e m, error %.2e\n", n, model.tipDisplacement(q.data()).U, exact, err);
        EXPECT_LT(err, previous);
        previous = err;
        if (n >= 20) {
            EXPECT_LT(err, 5e-3);
        }
    }
}

}  // namespace
}  // namespace rfem
