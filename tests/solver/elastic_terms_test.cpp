// Elastic terms (31)–(36): the SDE forces against an independent, component-by-component
// evaluation of (32)–(35) as printed, (35) against finite differences of the exact positions
// (30) (corrected, docs/model.md §4), the split into K q (symmetric) and Ω(q) (quadratic), and the
// analytic tangent against finite differences.
#include <gtest/gtest.h>

#include <cmath>

#include "rfem/link.hpp"
#include "rfem/model.hpp"
#include "test_support.hpp"

namespace rfem {
namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;

// x^e of (34), linearised, without the constant u + η (it cancels in Δx).
Eigen::Vector3d linearisedPoint(const double* q, const std::array<double, 3>& e) {
    const double x1 = q[0], x2 = q[1], x3 = q[2], f1 = q[3], f2 = q[4], f3 = q[5];
    return {x1 + e[2] * f2 - e[1] * f3, x2 - e[2] * f1 + e[0] * f3, x3 + e[1] * f1 - e[0] * f2};
}

// ∂x^e_k/∂φ_j as printed in (35): d[k][j].
Eigen::Matrix3d printedDerivatives(const double* q, const std::array<double, 3>& e) {
    const double f1 = q[3], f2 = q[4], f3 = q[5], e1 = e[0], e2 = e[1], e3 = e[2];
    Eigen::Matrix3d d;
    d(0, 0) = 0.0;                            // (35a)
    d(1, 0) = -e3 - f1 * e2 + f2 * e1;
    d(2, 0) = e2 - f1 * e3 + f3 * e1;
    d(0, 1) = e3 - f2 * e1;                   // (35b)
    d(1, 1) = f1 * e1;
    d(2, 1) = -e1 - f2 * e3 + f3 * e2;
    d(0, 2) = -e2 - f3 * e1;                  // (35c)
    d(1, 2) = e1 - f3 * e2;
    d(2, 2) = f1 * e1 + f2 * e2;
    return d;
}

// Exact position (30) with the corrections of docs/model.md §4, constant parts dropped.
Eigen::Vector3d exactPoint(const double* q, const std::array<double, 3>& e) {
    const double c1 = std::cos(q[3]), s1 = std::sin(q[3]), c2 = std::cos(q[4]), s2 = std::sin(q[4]);
    const double c3 = std::cos(q[5]), s3 = std::sin(q[5]);
    const double e1 = e[0], e2 = e[1], e3 = e[2];
    return {c2 * c3 * e1 - c2 * s3 * e2 + s2 * e3 + q[0],
            (s1 * s2 * c3 + c1 * s3) * e1 + (-s1 * s2 * s3 + c1 * c3) * e2 - s1 * c2 * e3 + q[1],
            (-c1 * s2 * c3 + s1 * s3) * e1 + (c1 * s2 * s3 + s1 * c3) * e2 + c1 * c2 * e3 + q[2]};
}

// (32)–(33) evaluated index by index with (34) and (35).
SdeForce paperForces(const SpringDampingElement& s, const double* qL, const double* qP, bool nonlinear) {
    const double zero[6] = {0, 0, 0, 0, 0, 0};
    if (!qL) qL = zero;
    const Eigen::Vector3d dx = linearisedPoint(qP, s.etaP) - linearisedPoint(qL, s.etaL);
    Eigen::Matrix3d dP = printedDerivatives(qP, s.etaP), dL = printedDerivatives(qL, s.etaL);
    if (!nonlinear) {  // K: the φ terms of (35) dropped
        const double none[6] = {0, 0, 0, 0, 0, 0};
        dP = printedDerivatives(none, s.etaP);
        dL = printedDerivatives(none, s.etaL);
    }
    SdeForce f;
    for (int j = 0; j < 3; ++j) {
        const double dphi = qP[3 + j] - qL[3 + j];
        f.onP[j] = s.c[j] * dx[j];   // (32a)
        f.onL[j] = -s.c[j] * dx[j];  // (33a)
        double sumP = 0.0, sumL = 0.0;
        for (int k = 0; k < 3; ++k) {
            sumP += s.c[k] * dx[k] * dP(k, j);
            sumL += s.c[k] * dx[k] * dL(k, j);
        }
        f.onP[3 + j] = s.k[j] * dphi + sumP;   // (32b)
        f.onL[3 + j] = -s.k[j] * dphi - sumL;  // (33b)
    }
    return f;
}

SpringDampingElement randomSde(std::mt19937& rng) {
    std::uniform_real_distribution<double> u(0.5, 2.0), e(-0.7, 0.7);
    SpringDampingElement s;
    s.etaL = {e(rng), e(rng), e(rng)};
    s.etaP = {e(rng), e(rng), e(rng)};
    for (int j = 0; j < 3; ++j) {
        s.c[j] = 1e3 * u(rng);
        s.k[j] = 1e2 * u(rng);
    }
    return s;
}

Vec6 randomCoordinates(std::mt19937& rng, double scale) {
    std::uniform_real_distribution<double> u(-scale, scale);
    Vec6 q;
    for (int j = 0; j < 6; ++j) q[j] = u(rng);
    return q;
}

// The solver's SDE forces equal (32)–(35) evaluated from the paper, for K q and for K q + Ω.
TEST(SdeForce, MatchesPaperEquationsComponentByComponent) {
    std::mt19937 rng(3);
    for (int trial = 0; trial < 50; ++trial) {
        const SpringDampingElement s = randomSde(rng);
        const Vec6 qL = randomCoordinates(rng, 0.1), qP = randomCoordinates(rng, 0.1);
        for (bool nonlinear : {false, true}) {
            const SdeForce got = sdeForce(s, s.c, s.k, qL.data(), qP.data(), nonlinear);
            const SdeForce want = paperForces(s, qL.data(), qP.data(), nonlinear);
            EXPECT_LT(test::relativeError(got.onL, want.onL), 1e-13);
            EXPECT_LT(test::relativeError(got.onP, want.onP), 1e-13);
        }
        // RFE 0 is clamped: no coordinates on the l side
        const SdeForce got = sdeForce(s, s.c, s.k, nullptr, qP.data(), true);
        EXPECT_LT(test::relativeError(got.onP, paperForces(s, nullptr, qP.data(), true).onP), 1e-13);
    }
}

// (35) is the first-order expansion of the derivatives of the exact positions (30): the error
// shrinks like φ² (halving φ divides it by 4).
TEST(SdeForce, PrintedDerivativesAreFirstOrderInAngles) {
    std::mt19937 rng(5);
    const std::array<double, 3> eta = {0.3, -0.2, 0.5};
    const Vec6 direction = randomCoordinates(rng, 1.0);
    double previous = 0.0;
    for (double scale : {0.04, 0.02, 0.01}) {
        const Vec6 q = scale * direction;
        Eigen::Matrix3d fd;
        for (int j = 0; j < 3; ++j) {
            Vec6 qp = q, qm = q;
            qp[3 + j] += 1e-6;
            qm[3 + j] -= 1e-6;
            fd.col(j) = (exactPoint(qp.data(), eta) - exactPoint(qm.data(), eta)) / 2e-6;
        }
        const double err = (printedDerivatives(q.data(), eta) - fd).cwiseAbs().maxCoeff();
        if (previous > 0.0) {
            EXPECT_NEAR(previous / err, 4.0, 0.3) << "scale " << scale;
        }
        previous = err;
    }
}

// The linear part is a symmetric K (the gradient of the quadratic strain energy), Ω is a pure
// quadratic form, and the linear part of the full force is K (Ω has no linear term).
TEST(SdeForce, SplitsIntoSymmetricStiffnessAndQuadraticOmega) {
    std::mt19937 rng(11);
    const SpringDampingElement s = randomSde(rng);
    Eigen::Matrix<double, 12, 12> K;
    for (int c = 0; c < 12; ++c) {
        Eigen::Matrix<double, 12, 1> unit = Eigen::Matrix<double, 12, 1>::Unit(c);
        const SdeForce f = sdeForce(s, s.c, s.k, unit.data(), unit.data() + 6, false);
        K.col(c) << f.onL, f.onP;
    }
    EXPECT_LT((K - K.transpose()).cwiseAbs().maxCoeff(), 1e-12 * K.cwiseAbs().maxCoeff());

    const Vec6 qL = randomCoordinates(rng, 0.1), qP = randomCoordinates(rng, 0.1);
    auto omega = [&](double scale) {
        const Vec6 l = scale * qL, p = scale * qP;
        const SdeForce full = sdeForce(s, s.c, s.k, l.data(), p.data(), true);
        const SdeForce lin = sdeForce(s, s.c, s.k, l.data(), p.data(), false);
        Eigen::Matrix<double, 12, 1> out;
        out << full.onL - lin.onL, full.onP - lin.onP;
        return out;
    };
    EXPECT_LT(test::relativeError(omega(2.0), 4.0 * omega(1.0)), 1e-12);
    EXPECT_GT(omega(1.0).norm(), 0.0);
    // the tangent of the full force at q = 0 is K
    const double zero[6] = {0, 0, 0, 0, 0, 0};
    EXPECT_LT(test::relativeError(sdeTangent(s, s.c, s.k, zero, zero, true), K), 1e-14);
}

// The analytic tangent of K q + Ω(q) equals finite differences (exact for a quadratic force up
// to rounding), and it is not symmetric: Ω is not the gradient of an energy.
TEST(SdeForce, TangentMatchesFiniteDifferencesAndIsNotSymmetric) {
    std::mt19937 rng(13);
    const SpringDampingElement s = randomSde(rng);
    Eigen::VectorXd x(12);
    x << randomCoordinates(rng, 0.2), randomCoordinates(rng, 0.2);
    auto force = [&](const Eigen::VectorXd& v) {
        const SdeForce f = sdeForce(s, s.c, s.k, v.data(), v.data() + 6, true);
        Eigen::VectorXd out(12);
        out << f.onL, f.onP;
        return out;
    };
    const Eigen::MatrixXd fd = test::finiteDifferenceJacobian(force, x, 1e-6);
    const Eigen::Matrix<double, 12, 12> T = sdeTangent(s, s.c, s.k, x.data(), x.data() + 6, true);
    EXPECT_LT(test::relativeError(T, fd), 1e-8);
    EXPECT_GT((T - T.transpose()).cwiseAbs().maxCoeff(), 1e-6 * T.cwiseAbs().maxCoeff());
}

// Assembled over the link: the 6n × 6n K of the model is symmetric and block tridiagonal.
TEST(ElasticForces, AssembledStiffnessIsSymmetricBlockTridiagonal) {
    ModelDefinition def;
    def.segments = test::paperSegments();
    def.n = 7;
    def.variant = Variant::Linear;
    const Model model(def);
    const int nd = model.dofs();
    Eigen::MatrixXd K(nd, nd);
    Eigen::VectorXd unit = Eigen::VectorXd::Zero(nd), col(nd);
    for (int c = 0; c < nd; ++c) {
        unit.setZero();
        unit[c] = 1.0;
        model.elasticForces(unit.data(), col.data());
        K.col(c) = col;
    }
    EXPECT_LT((K - K.transpose()).cwiseAbs().maxCoeff(), 1e-12 * K.cwiseAbs().maxCoeff());
    for (int r = 0; r < nd; ++r)
        for (int c = 0; c < nd; ++c)
            if (std::abs(r / 6 - c / 6) > 1) {
                EXPECT_EQ(K(r, c), 0.0);
            }
}

}  // namespace
}  // namespace rfem
