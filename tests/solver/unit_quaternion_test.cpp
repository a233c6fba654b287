// The unit quaternions of the exact variant's output energies against Eigen's angle-axis
// rotations and difference quotients of the exponential map, and the exact energies they give
// against the same energies from rotation matrices (angle-axis, each SDE measure's own formula).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include <Eigen/Geometry>

#include "exact_sde.hpp"
#include "rfem/scene.hpp"
#include "test_support.hpp"
#include "unit_quaternion.hpp"

namespace rfem {
namespace {

using test::kAngles, test::randomUnit;


Eigen::Matrix3d angleAxis(const Eigen::Vector3d& phi) {
    const double angle = phi.norm();
    return angle == 0.0 ? Eigen::Matrix3d::Identity()
                        : Eigen::AngleAxisd(angle, phi / angle).toRotationMatrix();
}

Eigen::Matrix3d matrixOf(const UnitQuaternion& q) { return Eigen::Quaterniond(q.w, q.v[0], q.v[1], q.v[2]).toRotationMatrix(); }

TEST(UnitQuaternion, OfTheRotationVectorIsItsRotationAndItsRateTheBodyAngularVelocity) {
    std::mt19937 rng(1);
    for (double angle : kAngles) {
        const Eigen::Vector3d phi = angle * randomUnit(rng), phidot = randomUnit(rng);
        const QuaternionAndRate qr = quaternionAndRate(phi, phidot);
        EXPECT_NEAR(qr.q.w * qr.q.w + qr.q.v.squaredNorm(), 1.0, 1e-15) << angle;
        EXPECT_LT((matrixOf(qr.q) - angleAxis(phi)).cwiseAbs().maxCoeff(), 1e-15) << angle;
        // ω = vee(Rᵀ Ṙ), Ṙ by a central difference quotient along φ̇
        const double h = 1e-6;
        const Eigen::Matrix3d W =
            angleAxis(phi).transpose() * (angleAxis(phi + h * phidot) - angleAxis(phi - h * phidot)) / (2.0 * h);
        const Eigen::Vector3d omega(0.5 * (W(2, 1) - W(1, 2)), 0.5 * (W(0, 2) - W(2, 0)), 0.5 * (W(1, 0) - W(0, 1)));
        EXPECT_LT((qr.omega - omega).norm(), 1e-8) << angle;
    }
}

TEST(UnitQuaternion, RelativeRotationTurnAndBackRotationAreTheMatrices) {
    std::mt19937 rng(2);
    for (double angle : kAngles) {
        const Eigen::Vector3d phiL = angle * randomUnit(rng), phiP = 0.7 * randomUnit(rng), x = randomUnit(rng);
        const UnitQuaternion l = quaternionAndRate(phiL, Eigen::Vector3d::Zero()).q;
        const UnitQuaternion p = quaternionAndRate(phiP, Eigen::Vector3d::Zero()).q;
        const Eigen::Matrix3d RL = angleAxis(phiL), RP = angleAxis(phiP);
        EXPECT_LT((matrixOf(relativeQuaternion(l, p)) - RL.transpose() * RP).cwiseAbs().maxCoeff(), 1e-15) << angle;
        EXPECT_LT((turnTimes(l, x) - (RL - Eigen::Matrix3d::Identity()) * x).norm(), 1e-15) << angle;
        EXPECT_LT((rotateBack(l, x) - RL.transpose() * x).norm(), 1e-15) << angle;
    }
}

TEST(UnitQuaternion, VectorOfQuaternionInvertsItKeepingTheDigitsOfSmallRotations) {
    // q built from the angle and axis directly (independently of quaternionAndRate), either sign;
    // relative to |θ| across the asin series' switch at |v| = 0.05 (|θ| ≈ 0.1) and up to π
    std::mt19937 rng(3);
    for (double angle : {1e-9, 1e-5, 0.01, 0.0999, 0.1001, 0.5, 2.0, 3.1, M_PI - 1e-6}) {
        const Eigen::Vector3d axis = randomUnit(rng);
        const UnitQuaternion q{std::cos(0.5 * angle), std::sin(0.5 * angle) * axis};
        for (double sign : {1.0, -1.0}) {
            const Eigen::Vector3d theta = vectorOfQuaternion({sign * q.w, sign * q.v});
            EXPECT_LT((theta - angle * axis).norm(), 4e-16 * angle + 1e-15 * (angle > 1.0)) << angle << " " << sign;
        }
    }
}

// θ of the relative rotation Q = R_lᵀR_p by each measure, from the matrix alone: the angle-axis
// of Eigen, or X-Y-Z angles from Q's entries (Q = Rx(θ1)Ry(θ2)Rz(θ3): Q02 = sin θ2, row 0's
// others cos θ2 (cos θ3, −sin θ3), −Q12/Q22 = tan θ1, −Q01/Q00 = tan θ3 within |θ2| < π/2)
Eigen::Vector3d sdeRotationOfMatrix(const Eigen::Matrix3d& Q, SdeRotation measure) {
    if (measure == SdeRotation::EulerXyz)
        return {std::atan2(-Q(1, 2), Q(2, 2)), std::atan2(Q(0, 2), std::hypot(Q(0, 0), Q(0, 1))),
                std::atan2(-Q(0, 1), Q(0, 0))};
    const Eigen::AngleAxisd aa(Q);
    return aa.angle() * aa.axis();
}

class ExactEnergiesOfMatrices : public ::testing::TestWithParam<SdeRotation> {};

TEST_P(ExactEnergiesOfMatrices, AreThoseOfTheSamplesOnTheMovingBase) {
    // a random large state of WII's exact model while the base spins up (relative rotations of
    // neighbours up to ~1.5 rad): the kinetic energy of each RFE from angle-axis matrices and ω
    // by difference quotients, the strain energy from Q = R_lᵀR_p and the SDE points' places
    // x + Rη by the measure's own formula (neither unit quaternions nor exact_sde.hpp)
    Scene scene = loadScene(test::scenePath("spinup.toml"), {"model.variant=\"exact\""});
    scene.model.sdeRotation = GetParam();
    const Model model(scene.model);
    const LinkDivision& div = model.division();
    const int n = model.rfeCount();
    std::mt19937 rng(4);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Eigen::VectorXd y(model.stateSize());
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < 12; ++j) y[12 * i + j] = u(rng) * (j < 3 ? 0.01 : j < 6 ? 1.5 : 1.0);
    const double t = 7.0;
    const BasePose base = model.basePose(t);
    const Eigen::Matrix3d R0 = base.A0.topLeftCorner<3, 3>();
    const Eigen::Matrix3d W0 = R0.transpose() * base.A0dot.topLeftCorner<3, 3>();
    const Eigen::Vector3d Omega(W0(2, 1), W0(0, 2), W0(1, 0));
    const Eigen::Vector3d vO = R0.transpose() * base.A0dot.topRightCorner<3, 1>();
    ASSERT_GT(Omega.norm(), 0.1);
    double kinetic = 0.0, elastic = 0.0, largest = 0.0;
    Eigen::Matrix3d lastR = Eigen::Matrix3d::Identity();
    Eigen::Vector3d lastX(0.0, 0.0, div.elements[0].x3c);
    for (int i = 0; i <= n; ++i) {
        const RigidElement& el = div.elements[i];
        const Eigen::Vector3d inertia(el.h2 + el.h3, el.h1 + el.h3, el.h1 + el.h2);
        Eigen::Vector3d x(0.0, 0.0, el.x3c), v = Eigen::Vector3d::Zero(), w = Eigen::Vector3d::Zero();
        Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
        if (i > 0) {
            const double* q = y.data() + 12 * (i - 1);
            const Eigen::Vector3d phi(q[3], q[4], q[5]), phidot(q[9], q[10], q[11]);
            R = angleAxis(phi);
            const double h = 1e-6;
            const Eigen::Matrix3d W = R.transpose() * (angleAxis(phi + h * phidot) - angleAxis(phi - h * phidot)) / (2.0 * h);
            w = Eigen::Vector3d(W(2, 1), W(0, 2), W(1, 0));
            x += Eigen::Vector3d(q[0], q[1], q[2]);
            v = Eigen::Vector3d(q[6], q[7], q[8]);
            const SpringDampingElement& sde = div.springs[i - 1];
            const Eigen::Vector3d theta = sdeRotationOfMatrix(lastR.transpose() * R, GetParam());
            const Eigen::Vector3d etaL(sde.etaL[0], sde.etaL[1], sde.etaL[2]), etaP(sde.etaP[0], sde.etaP[1], sde.etaP[2]);
            const Eigen::Vector3d d = lastR.transpose() * ((x + R * etaP) - (lastX + lastR * etaL));
            for (int j = 0; j < 3; ++j) elastic += 0.5 * (sde.k[j] * theta[j] * theta[j] + sde.c[j] * d[j] * d[j]);
            largest = std::max(largest, theta.norm());
        }
        const Eigen::Vector3d a = R.transpose() * Omega + w;
        kinetic += 0.5 * el.m * (vO + Omega.cross(x) + v).squaredNorm() + 0.5 * a.dot(inertia.cwiseProduct(a));
        lastR = R;
        lastX = x;
    }
    ASSERT_GT(largest, 1.0);  // relative rotations far from the small-angle range
    const Energies e = model.energies(t, y.data());
    EXPECT_NEAR(e.kinetic, kinetic, 1e-9 * kinetic);
    EXPECT_NEAR(e.elastic, elastic, 1e-10 * elastic);
}

INSTANTIATE_TEST_SUITE_P(Measures, ExactEnergiesOfMatrices,
                         ::testing::Values(SdeRotation::RotationVector, SdeRotation::EulerXyz), test::measureName);

}  // namespace
}  // namespace rfem
