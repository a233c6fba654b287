// Shared helpers of the tests: the paper's link, random rigid motions, finite differences.
#pragma once

#include <Eigen/Dense>
#include <functional>
#include <random>
#include <string>

#include "rfem/model.hpp"
#include "rfem/scene.hpp"

namespace rfem::test {

inline std::string scenePath(const std::string& name) { return std::string(RFEM_SCENES_DIR) + "/" + name; }

/// The paper's two-segment link (MODEL.md §6).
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

}  // namespace rfem::test
