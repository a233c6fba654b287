// Shared helpers of the tests: the paper's link, random rigid motions, finite differences.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <stdexcept>
#include <string>

#include "rfem/analysis.hpp"
#include "rfem/integrators.hpp"
#include "rfem/model.hpp"
#include "rfem/scene.hpp"

namespace rfem::test {

inline constexpr double kPi = 3.14159265358979323846;

/// The peaks of |U2|, |U3|, |θ| and |U| over a run's samples [m, m, rad, m].
struct Peaks {
    double U2 = 0, U3 = 0, theta = 0, U = 0;
};
inline Peaks peaksOf(const RunResult& r) {
    Peaks p;
    for (const Sample& s : r.samples) {
        p.U2 = std::max(p.U2, std::abs(s.tip.U2)), p.U3 = std::max(p.U3, std::abs(s.tip.U3));
        p.theta = std::max(p.theta, std::abs(s.tip.theta)), p.U = std::max(p.U, std::abs(s.tip.U));
    }
    return p;
}

/// Rotation angles [rad] for the rotation-vector code: tiny, at and around its series switch
/// (0.05), large, beyond a half turn (a quaternion's w < 0).
inline constexpr double kAngles[] = {0.0, 1e-7, 0.01, 0.0499, 0.0501, 0.3, 1.5, 3.0, 3.14159, 4.5, 6.0};

/// A direction uniformly distributed on the unit sphere.
inline Eigen::Vector3d randomUnit(std::mt19937& rng) {
    std::normal_distribution<double> n(0.0, 1.0);
    return Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
}

/// The test names of a suite instantiated over the two SDE rotation measures.
inline std::string measureName(const ::testing::TestParamInfo<SdeRotation>& measure) {
    return measure.param == SdeRotation::EulerXyz ? "EulerXyz" : "RotationVector";
}

/// The method of a scene spelling ("rk4"); throws for an unknown one.
inline Method methodNamed(const std::string& name) {
    Method m;
    if (!parseMethod(name, m)) throw std::invalid_argument("no method '" + name + "'");
    return m;
}

inline std::string scenePath(const std::string& name) { return std::string(RFEM_SCENES_DIR) + "/" + name; }

/// The paper's two-segment link (docs/model.md §6).
inline std::vector<Segment> paperSegments() {
    Segment s1, s2;
    s1.length = 8.0 / 3.0;
    s1.F = 3.84e-4, s1.J1 = 1.5e-7, s1.J2 = 1.5e-7, s1.kappa = 2.2e-7, s1.a1 = 2.09, s1.a2 = 2.09, s1.e = 0.0;
    s2.length = 16.0 / 3.0;
    s2.F = 7.30e-5, s2.J1 = 8.2181e-9, s2.J2 = 4.8746e-9, s2.kappa = 2.433e-11, s2.a1 = 3.174, s2.a2 = 1.52,
    s2.e = 0.01875;
    return {s1, s2};
}

/// A uniform segment with the example's material and segment 2's section.
inline Segment uniformSegment(double length) {
    Segment s = paperSegments()[1];
    s.length = length;
    s.e = 0.0;
    return s;
}

/// Random rotation from a random unit quaternion.
inline Eigen::Matrix3d randomRotation(std::mt19937& rng) {
    std::normal_distribution<double> n(0.0, 1.0);
    Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
    return q.normalized().toRotationMatrix();
}

inline Eigen::Matrix3d skew(const Eigen::Vector3d& w) {
    Eigen::Matrix3d S;
    S << 0, -w[2], w[1], w[2], 0, -w[0], -w[1], w[0], 0;
    return S;
}

/// A random rigid pose with consistent random velocity and acceleration:
/// Ȧ = [[R ω̂, ṗ],[0,0]], Ä = [[R(α̂ + ω̂²), p̈],[0,0]] (body-fixed ω, α).
inline BasePose randomRigidMotion(std::mt19937& rng) {
    std::uniform_real_distribution<double> u(-2.0, 2.0);
    const Eigen::Matrix3d R = randomRotation(rng);
    const Eigen::Vector3d p(u(rng), u(rng), u(rng)), w(u(rng), u(rng), u(rng)), a(u(rng), u(rng), u(rng));
    const Eigen::Vector3d pd(u(rng), u(rng), u(rng)), pdd(u(rng), u(rng), u(rng));
    BasePose b;
    b.A0.setIdentity();
    b.A0.topLeftCorner<3, 3>() = R;
    b.A0.topRightCorner<3, 1>() = p;
    b.A0dot.setZero();
    b.A0dot.topLeftCorner<3, 3>() = R * skew(w);
    b.A0dot.topRightCorner<3, 1>() = pd;
    b.A0ddot.setZero();
    b.A0ddot.topLeftCorner<3, 3>() = R * (skew(a) + skew(w) * skew(w));
    b.A0ddot.topRightCorner<3, 1>() = pdd;
    return b;
}

/// Central finite-difference Jacobian of f: R^n → R^m at x.
inline Eigen::MatrixXd finiteDifferenceJacobian(const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& f,
                                                const Eigen::VectorXd& x, double h) {
    const Eigen::VectorXd f0 = f(x);
    Eigen::MatrixXd J(f0.size(), x.size());
    for (int j = 0; j < x.size(); ++j) {
        Eigen::VectorXd xp = x, xm = x;
        xp[j] += h;
        xm[j] -= h;
        J.col(j) = (f(xp) - f(xm)) / (2.0 * h);
    }
    return J;
}

/// max |a − b| / max(|b|) over all entries.
inline double relativeError(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
    return (a - b).cwiseAbs().maxCoeff() / std::max(b.cwiseAbs().maxCoeff(), 1e-300);
}

/// Diagonal of M (6n).
inline Eigen::VectorXd massVector(const Model& model) {
    Eigen::VectorXd M(model.dofs());
    for (int i = 0; i < model.rfeCount(); ++i) {
        const RigidElement& el = model.division().elements[i + 1];
        M.segment<6>(6 * i) << el.m, el.m, el.m, el.h2 + el.h3, el.h1 + el.h3, el.h1 + el.h2;
    }
    return M;
}

/// The equations linearised about a state y at time t: M δq̈ + damping δq̇ + stiffness δq = 0,
/// with stiffness = C + ∂(K q + Ω)/∂q and damping = B + L, read off the model's Jacobian.
/// A block-tridiagonal Jacobian (12 × 12 blocks) as one dense matrix.
inline Eigen::MatrixXd denseJacobian(const BlockJacobian& J) {
    const int blocks = static_cast<int>(J.diag.size());
    Eigen::MatrixXd D = Eigen::MatrixXd::Zero(12 * blocks, 12 * blocks);
    for (int i = 0; i < blocks; ++i) {
        D.block<12, 12>(12 * i, 12 * i) = J.diag[i];
        if (i > 0) D.block<12, 12>(12 * i, 12 * (i - 1)) = J.lower[i];
        if (i + 1 < blocks) D.block<12, 12>(12 * i, 12 * (i + 1)) = J.upper[i];
    }
    return D;
}

struct Linearisation {
    Eigen::VectorXd M;
    Eigen::MatrixXd stiffness, damping;
    Eigen::MatrixXd stateMatrix;  ///< ∂ẏ/∂y (12n × 12n), interleaved state order.
};

inline Linearisation linearise(const Model& model, double t, const Eigen::VectorXd& y) {
    BlockJacobian bj;
    model.stateJacobian(t, y.data(), bj);
    const int n = model.rfeCount();
    Linearisation lin;
    lin.M = massVector(model);
    lin.stateMatrix = denseJacobian(bj);
    lin.stiffness.resize(6 * n, 6 * n);
    lin.damping.resize(6 * n, 6 * n);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            for (int a = 0; a < 6; ++a)
                for (int b = 0; b < 6; ++b) {
                    const double m = lin.M[6 * i + a];
                    lin.stiffness(6 * i + a, 6 * j + b) = -m * lin.stateMatrix(12 * i + 6 + a, 12 * j + b);
                    lin.damping(6 * i + a, 6 * j + b) = -m * lin.stateMatrix(12 * i + 6 + a, 12 * j + 6 + b);
                }
    return lin;
}

/// K (6n × 6n), column by column from the elastic forces of unit displacements (Ω vanishes
/// to rounding at unit scale 1e-30 and is scaled out).
inline Eigen::MatrixXd probedStiffness(const Model& model) {
    const int nd = model.dofs();
    Eigen::MatrixXd K(nd, nd);
    Eigen::VectorXd unit = Eigen::VectorXd::Zero(nd), col(nd);
    const double scale = 1e-30;
    for (int c = 0; c < nd; ++c) {
        unit.setZero();
        unit[c] = scale;
        model.elasticForces(unit.data(), col.data());
        K.col(c) = col / scale;
    }
    return K;
}

/// Static solution of the static-linear variant: K q = Q(t).
inline Eigen::VectorXd staticDeflection(const Model& model, double t = 0.0) {
    const Eigen::MatrixXd K = probedStiffness(model);
    Eigen::VectorXd Q(model.dofs());
    model.externalLoads(t, Q.data());
    // K spans many decades (axial springs against bending of thin sections): refine the
    // solution iteratively so that round-off does not hide the exactness the tests check
    const Eigen::PartialPivLU<Eigen::MatrixXd> lu(K);
    Eigen::VectorXd q = lu.solve(Q);
    for (int it = 0; it < 3; ++it) q += lu.solve(Q - K * q);
    return q;
}

/// Interleaves q (6n) and q̇ (6n) into a state y (12n).
inline Eigen::VectorXd stateOf(const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
    Eigen::VectorXd y(2 * q.size());
    for (int i = 0; i < q.size() / 6; ++i) y.segment<12>(12 * i) << q.segment<6>(6 * i), v.segment<6>(6 * i);
    return y;
}

/// The paper's link (n = 6, static-linear, base at rest, no damping) and the state released
/// from its static deflection under a tip force and torque: every mode is excited.
struct ReleasedLink {
    Model model;
    std::vector<double> y0;
};

inline ReleasedLink releasedFromStaticDeflection() {
    ModelDefinition def;
    def.segments = paperSegments();
    def.n = 6;
    def.variant = Variant::StaticLinear;
    def.loads.push_back({8.0, {2.0, 1.0, 50.0}, {0.0, 0.0, 0.02}});
    const Eigen::VectorXd q0 = staticDeflection(Model(def));
    def.loads.clear();
    const Eigen::VectorXd y = stateOf(q0, Eigen::VectorXd::Zero(q0.size()));
    return {Model(def), std::vector<double>(y.data(), y.data() + y.size())};
}

}  // namespace rfem::test
