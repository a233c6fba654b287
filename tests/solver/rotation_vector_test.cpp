// The rotation-vector kinematics of the exact variant against finite differences of the
// exponential map, across the series/closed-form switch and up to |φ| near 2π.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "rotation_vector.hpp"
#include "test_support.hpp"

namespace rfem {
namespace {

// Rotation vectors of several sizes (kAngles), in random directions
using test::kAngles, test::randomUnit;


TEST(RotationVector, ExpMapIsRodriguesAngleAxis) {
    std::mt19937 rng(1);
    for (double angle : kAngles) {
        const Eigen::Vector3d axis = randomUnit(rng);
        const Eigen::Matrix3d expected = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
        EXPECT_LT((rotationOfVector(angle * axis) - expected).cwiseAbs().maxCoeff(), 1e-15) << angle;
    }
}

TEST(RotationVector, VectorOfRotationInvertsTheExpMapUpToPi) {
    std::mt19937 rng(2);
    for (double angle : kAngles) {
        if (angle > 3.1) continue;
        const Eigen::Vector3d phi = angle * randomUnit(rng);
        EXPECT_LT((vectorOfRotation(rotationOfVector(phi)) - phi).norm(), 1e-12) << angle;
    }
}

TEST(RotationVector, VectorOfTurnInvertsTheTurnKeepingTheDigitsOfSmallRotations) {
    // from the turn R − I (Rodrigues, angle-axis built independently) back to φ, to round-off
    // relative to |φ| however small, through the series switches (|φ| = 0.05 and sin|φ| = 0.05,
    // |φ| = 0.0500209) and beyond a half turn's 2/3
    std::mt19937 rng(8);
    for (double angle : {1e-12, 1e-7, 0.01, 0.0499, 0.0501, 0.050020, 0.050022, 0.07, 0.3, 1.5, 2.0, 2.2, 3.0, 3.14159}) {
        const Eigen::Vector3d phi = angle * randomUnit(rng);
        const Eigen::Vector3d n = phi.normalized();
        const Eigen::Matrix3d S = crossMatrix(n);
        const Eigen::Matrix3d turn = std::sin(angle) * S + (1.0 - std::cos(angle)) * S * S;
        EXPECT_LT((vectorOfTurn(turn) - phi).norm(), 1e-14 * angle + (angle > 3.0 ? 1e-9 : 0.0)) << angle;
    }
}

TEST(RotationVector, VectorOfTurnOfASmallRotationIsRightToRounding) {
    // the series of |φ|/sin|φ| in sin|φ| (below sin|φ| = 0.05) against the closed form in long
    // double: within a few roundings (a series cut one term short is off by 2e-15 at 0.05)
    std::mt19937 rng(9);
    for (double angle : {0.01, 0.03, 0.045, 0.0499, 0.05, 0.050020, 0.0500208}) {
        for (int k = 0; k < 20; ++k) {
            const Eigen::Vector3d n = randomUnit(rng);
            const long double sl = std::sin(static_cast<long double>(angle));
            const long double cl = std::cos(static_cast<long double>(angle));
            Eigen::Matrix3d turn;
            const Eigen::Matrix3d S = crossMatrix(n);
            const Eigen::Matrix3d S2 = S * S;
            for (int r = 0; r < 3; ++r)
                for (int c = 0; c < 3; ++c)
                    turn(r, c) = static_cast<double>(sl * S(r, c) + (1.0L - cl) * S2(r, c));
            const Eigen::Vector3d phi = angle * n;
            EXPECT_LT((vectorOfTurn(turn) - phi).norm(), 6e-16 * angle) << angle;
        }
    }
}

TEST(RotationVector, RightJacobianGivesTheBodyAngularVelocity) {
    // Rᵀ Ṙ = [J φ̇]×, with Ṙ by central differences along φ + h φ̇
    std::mt19937 rng(3);
    for (double angle : kAngles) {
        const Eigen::Vector3d phi = angle * randomUnit(rng), phidot = randomUnit(rng);
        const double h = 1e-6;
        const Eigen::Matrix3d Rdot = (rotationOfVector(phi + h * phidot) - rotationOfVector(phi - h * phidot)) / (2 * h);
        const Eigen::Matrix3d W = rotationOfVector(phi).transpose() * Rdot;
        const Eigen::Vector3d w(W(2, 1), W(0, 2), W(1, 0));
        EXPECT_LT((rightJacobian(phi) * phidot - w).norm(), 1e-9) << angle;
    }
}

TEST(RotationVector, InverseJacobianInvertsItAwayFromTwoPi) {
    std::mt19937 rng(4);
    for (double angle : kAngles) {
        const Eigen::Vector3d phi = angle * randomUnit(rng);
        const double expected = angle < 5.0 ? 1e-13 : 1e-11;  // J⁻¹ grows like 1/(2π − |φ|)
        EXPECT_LT((rightJacobianInverse(phi) * rightJacobian(phi) - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(),
                  expected)
            << angle;
    }
}

TEST(RotationVector, JacobianRateIsTheDerivativeAlongTheMotion) {
    std::mt19937 rng(5);
    for (double angle : kAngles) {
        const Eigen::Vector3d phi = angle * randomUnit(rng), phidot = 0.7 * randomUnit(rng);
        const double h = 1e-5;
        const Eigen::Vector3d expected =
            (rightJacobian(phi + h * phidot) - rightJacobian(phi - h * phidot)) / (2 * h) * phidot;
        EXPECT_LT((rightJacobianRate(phi, phidot) - expected).norm(), 1e-9) << angle;
    }
}

TEST(RotationVector, MapsAtOnceAreTheSeparateFunctionsBitForBit) {
    // small (series), moderate, near a half turn and near the singularity at 2π: the exact
    // variant's right-hand side uses the maps, and its results must not move by a bit
    std::mt19937 rng(31);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (double angle : {0.0, 1e-9, 0.01, 0.0499, 0.0501, 0.3, 1.0, 3.0, M_PI, 3.3, 5.5}) {
        for (int k = 0; k < 5; ++k) {
            const Eigen::Vector3d phi = angle * Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
            const Eigen::Vector3d phidot(u(rng), u(rng), u(rng));
            const RotationVectorMaps m = rotationVectorMaps(phi);
            EXPECT_TRUE(m.turn == turnOfVector(phi)) << angle;
            EXPECT_TRUE(m.J == rightJacobian(phi)) << angle;
            EXPECT_TRUE(m.Jinv == rightJacobianInverse(phi)) << angle;
            EXPECT_TRUE(rightJacobianRate(m, phi, phidot) == rightJacobianRate(phi, phidot)) << angle;
        }
    }
}

TEST(RotationVector, TurnsActionsAreTheMapsMatricesApplied) {
    // the right-hand side's RotationVectorTurn against the maps (each checked against its
    // definition above): the same turn bit for bit, J v, J⁻¹ v and J̇ φ̇ to rounding, on both
    // sides of the series switch and up to near 2π (where J⁻¹ grows like 1/(2π − |φ|))
    std::mt19937 rng(42);
    for (double angle : {0.0, 1e-9, 0.01, 0.0499, 0.0501, 0.3, 1.0, 3.0, 5.5}) {
        for (int k = 0; k < 5; ++k) {
            const Eigen::Vector3d phi = angle * randomUnit(rng), phidot = 2.0 * randomUnit(rng), v = randomUnit(rng);
            const RotationVectorMaps m = rotationVectorMaps(phi);
            const RotationVectorTurn t = rotationVectorTurn(phi);
            EXPECT_EQ(t.turn, m.turn) << angle;
            EXPECT_LT((t.jacobianTimes(v) - m.J * v).norm(), 1e-14) << angle;
            EXPECT_LT((t.jacobianInverseTimes(v) - m.Jinv * v).norm(), (angle > 5.0 ? 1e-13 : 1e-14) * m.Jinv.norm()) << angle;
            // both rates at once (the right-hand side's): w is J v's value to the bit
            Eigen::Vector3d w, jacobianRate;
            t.rates(phi, phidot, w, jacobianRate);
            EXPECT_EQ(w, t.jacobianTimes(phidot)) << angle;
            EXPECT_LT((jacobianRate - rightJacobianRate(m, phi, phidot)).norm(), 1e-14) << angle;
        }
    }
}

TEST(RotationVector, InverseJacobianActionIsTheMatrixAndItsTransposeApplied) {
    // an SDE's E⁻¹ by its action against the matrix (itself checked above), to rounding, on both
    // sides of the series switch and up to near 2π, where J⁻¹ grows like 1/(2π − |φ|)
    std::mt19937 rng(43);
    for (double angle : kAngles) {
        for (int k = 0; k < 5; ++k) {
            const Eigen::Vector3d phi = angle * randomUnit(rng), v = 3.0 * randomUnit(rng);
            const Eigen::Matrix3d Jinv = rightJacobianInverse(phi);
            const RightJacobianInverseAction action(phi);
            const double tolerance = 1e-14 * 3.0 * Jinv.norm();
            EXPECT_LT((action.times(v) - Jinv * v).norm(), tolerance) << angle;
            EXPECT_LT((action.transposeTimes(v) - Jinv.transpose() * v).norm(), tolerance) << angle;
            // and J⁻ᵀ is not J⁻¹ off φ = 0: the two differ by φ × v
            if (angle > 0.01) {
                EXPECT_GT((action.times(v) - action.transposeTimes(v)).norm(), 1e-3) << angle;
            }
        }
    }
}

TEST(RotationVector, EulerXyzAnglesRoundTrip) {
    std::mt19937 rng(6);
    std::uniform_real_distribution<double> a(-3.1, 3.1), b(-1.5, 1.5);
    for (int k = 0; k < 50; ++k) {
        const Eigen::Vector3d theta(a(rng), b(rng), a(rng));
        const Eigen::Matrix3d R = (Eigen::AngleAxisd(theta[0], Eigen::Vector3d::UnitX()) *
                                   Eigen::AngleAxisd(theta[1], Eigen::Vector3d::UnitY()) *
                                   Eigen::AngleAxisd(theta[2], Eigen::Vector3d::UnitZ()))
                                      .toRotationMatrix();
        EXPECT_LT((eulerXyzAngles(R) - theta).norm(), 1e-12);
    }
}

TEST(RotationVector, EulerRateMatrixMapsBodyAngularVelocityToAngleRates) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> a(-3.0, 3.0), b(-1.4, 1.4);
    for (int k = 0; k < 20; ++k) {
        const Eigen::Vector3d theta(a(rng), b(rng), a(rng)), w = randomUnit(rng);
        // angles of R exp(±h[w]×): their central difference is θ̇ = E⁻¹ w
        const auto rot = [](const Eigen::Vector3d& t) {
            return (Eigen::AngleAxisd(t[0], Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(t[1], Eigen::Vector3d::UnitY()) *
                    Eigen::AngleAxisd(t[2], Eigen::Vector3d::UnitZ()))
                .toRotationMatrix();
        };
        const double h = 1e-6;
        const Eigen::Vector3d rate = (eulerXyzAngles(rot(theta) * rotationOfVector(h * w)) -
                                      eulerXyzAngles(rot(theta) * rotationOfVector(-h * w))) /
                                     (2 * h);
        EXPECT_LT((eulerXyzRateMatrix(theta) * w - rate).norm(), 1e-8);
    }
}

}  // namespace
}  // namespace rfem
