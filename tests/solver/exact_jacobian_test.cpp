// The exact variant's Jacobian (SDE terms exact, each RFE's rotational kinetic terms by its own
// difference quotients) against Richardson-extrapolated central difference quotients of the
// whole right-hand side, at random states with rotations of about 1 rad, a moving base, dampers,
// Rayleigh damping and a point load, for both measures of the SDE rotation.
#include <gtest/gtest.h>

#include <ostream>
#include <random>

#include "rfem/model.hpp"
#include "rfem/scene.hpp"
#include "rotation_vector.hpp"
#include "test_support.hpp"

namespace rfem {
namespace {

struct JacobianCase {
    SdeRotation measure;
    bool damped;
};
// (gtest would print the padding bytes into the test's name)
void PrintTo(const JacobianCase& c, std::ostream* os) {
    *os << (c.measure == SdeRotation::EulerXyz ? "euler-xyz" : "rotation-vector") << (c.damped ? ", damped" : "");
}

Model exactLink(const JacobianCase& c, int n) {
    ModelDefinition def;
    def.segments = test::paperSegments();
    if (c.damped)
        for (Segment& s : def.segments) s.retardation = 2e-3;
    def.n = n;
    def.variant = Variant::Exact;
    def.sdeRotation = c.measure;
    def.base = loadScene(test::scenePath("spinup.toml")).model.base;
    def.gravity = {0.0, 0.0, -9.81};
    if (c.damped) {
        def.rayleigh.alpha = 0.7;
        PointLoad load;
        load.x3 = 0.6 * test::paperSegments().back().length;
        load.force = {3.0, -2.0, 1.0};
        load.moment = {0.4, 0.2, -0.3};
        def.loads.push_back(load);
    }
    return Model(def);
}

// column j of ∂ẏ/∂y by central differences at h and h/2, extrapolated: error O(h⁴)
Eigen::MatrixXd differenceQuotients(const Model& model, double t, const Eigen::VectorXd& y) {
    const int N = model.stateSize();
    Eigen::MatrixXd D(N, N);
    Eigen::VectorXd yp = y, fp(N), fm(N);
    auto central = [&](int j, double h) {
        yp[j] = y[j] + h;
        model.stateDerivative(t, yp.data(), fp.data());
        yp[j] = y[j] - h;
        model.stateDerivative(t, yp.data(), fm.data());
        yp[j] = y[j];
        return Eigen::VectorXd((fp - fm) / (2.0 * h));
    };
    for (int j = 0; j < N; ++j) {
        const double h = 1e-4 * std::max(1.0, std::abs(y[j]));
        D.col(j) = (4.0 * central(j, 0.5 * h) - central(j, h)) / 3.0;
    }
    return D;
}

// rotations of 0.3 … 1.3 rad in random directions, centres following them (every SDE's d of
// order `stretch`), rates of order 1
Eigen::VectorXd randomLargeRotationState(const Model& model, std::mt19937& rng, double stretch) {
    std::uniform_real_distribution<double> u(-1.0, 1.0), angle(0.3, 1.3);
    const LinkDivision& div = model.division();
    Eigen::VectorXd y(model.stateSize());
    Eigen::Vector3d uPrev = Eigen::Vector3d::Zero();
    Eigen::Matrix3d turnPrev = Eigen::Matrix3d::Zero();
    for (int i = 1; i <= div.n; ++i) {
        const SpringDampingElement& s = div.springs[i - 1];
        const Eigen::Vector3d etaL(s.etaL[0], s.etaL[1], s.etaL[2]), etaP(s.etaP[0], s.etaP[1], s.etaP[2]);
        const Eigen::Vector3d phi = angle(rng) * Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
        const Eigen::Matrix3d turn = turnOfVector(phi);
        const Eigen::Vector3d ui =
            uPrev + turnPrev * etaL - turn * etaP + stretch * Eigen::Vector3d(u(rng), u(rng), u(rng));
        y.segment<3>(12 * (i - 1)) = ui;
        y.segment<3>(12 * (i - 1) + 3) = phi;
        for (int j = 6; j < 12; ++j) y[12 * (i - 1) + j] = u(rng);
        uPrev = ui;
        turnPrev = turn;
    }
    return y;
}

class ExactJacobian : public ::testing::TestWithParam<JacobianCase> {};

TEST_P(ExactJacobian, MatchesDifferenceQuotientsAtLargeRotations) {
    const int n = 5;
    const Model model = exactLink(GetParam(), n);
    std::mt19937 rng(GetParam().damped ? 17 : 4);
    const int N = model.stateSize();
    for (int trial = 0; trial < 4; ++trial) {
        // the relative rotations of neighbours reach ~2 rad; Euler-xyz stays off gimbal lock
        const Eigen::VectorXd y = randomLargeRotationState(model, rng, trial % 2 == 0 ? 1e-4 : 1e-2);
        const double t = 0.3 + 0.4 * trial;  // the base turning and accelerating
        BlockJacobian J;
        J.diag.assign(n, Eigen::Matrix<double, 12, 12>::Constant(7.0));  // garbage: must be overwritten
        J.lower = J.diag;
        J.upper = J.diag;
        model.stateJacobian(t, y.data(), J);
        const Eigen::MatrixXd A = test::denseJacobian(J), D = differenceQuotients(model, t, y);
        for (int r = 0; r < N; ++r) {
            const double scale = D.row(r).cwiseAbs().maxCoeff();
            ASSERT_GT(scale, 0.0) << "row " << r;
            const double err = (A.row(r) - D.row(r)).cwiseAbs().maxCoeff();
            EXPECT_LE(err, 1e-7 * scale) << "trial " << trial << ", RFE " << r / 12 + 1 << ", row " << r % 12
                                          << ": error " << err << " of " << scale;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Cases, ExactJacobian,
                         ::testing::Values(JacobianCase{SdeRotation::RotationVector, false},
                                           JacobianCase{SdeRotation::RotationVector, true},
                                           JacobianCase{SdeRotation::EulerXyz, false},
                                           JacobianCase{SdeRotation::EulerXyz, true}),
                         [](const ::testing::TestParamInfo<JacobianCase>& param) {
                             return std::string(param.param.measure == SdeRotation::EulerXyz ? "EulerXyz"
                                                                                            : "RotationVector") +
                                    (param.param.damped ? "Damped" : "Undamped");
                         });

}  // namespace
}  // namespace rfem
