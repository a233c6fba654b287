// Unit quaternions of the exact variant's rotation vectors: what the output samples' energies
// need of an element's rotation (R applied to a vector, the relative rotation of two elements
// and its rotation vector) from one sincos of |φ|/2, without forming 3 × 3 matrices.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

namespace rfem {

/// q = (w, v) = (cos(|φ|/2), sin(|φ|/2) φ/|φ|) of rotation vector φ [rad]; R(q) = exp([φ]×).
struct UnitQuaternion {
    double w = 1.0;
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
};

/// q of φ and the body angular velocity ω = J(φ)φ̇ [rad/s] (turnAndRate's ω, within rounding).
struct QuaternionAndRate {
    UnitQuaternion q;
    Eigen::Vector3d omega;
};
QuaternionAndRate quaternionAndRate(const Eigen::Vector3d& phi, const Eigen::Vector3d& phidot);  // below

/// R(l)ᵀ R(p) as a quaternion: conj(l) ⊗ p.
inline UnitQuaternion relativeQuaternion(const UnitQuaternion& l, const UnitQuaternion& p) {
    return {l.w * p.w + l.v.dot(p.v), l.w * p.v - p.w * l.v - l.v.cross(p.v)};
}

/// (R − I) x of R = R(q), without the identity (small rotations keep their digits).
inline Eigen::Vector3d turnTimes(const UnitQuaternion& q, const Eigen::Vector3d& x) {
    // R x = x + 2w (v × x) + 2 v × (v × x)
    const Eigen::Vector3d c = q.v.cross(x);
    return 2.0 * (q.w * c + q.v.cross(c));
}

/// (Rᵀ − I) x of R = R(q), without the identity.
inline Eigen::Vector3d turnBackTimes(const UnitQuaternion& q, const Eigen::Vector3d& x) {
    // Rᵀ = R(conj q)
    const Eigen::Vector3d c = q.v.cross(x);
    return 2.0 * (q.v.cross(c) - q.w * c);
}

/// Rᵀ x of R = R(q).
inline Eigen::Vector3d rotateBack(const UnitQuaternion& q, const Eigen::Vector3d& x) { return x + turnBackTimes(q, x); }

/// R(q) as a matrix, I + 2w[v]× + 2[v]×²: its small off-diagonal entries keep their digits.
inline Eigen::Matrix3d rotationOf(const UnitQuaternion& q) {
    const Eigen::Vector3d& v = q.v;
    const Eigen::Vector3d wv = q.w * v;
    Eigen::Matrix3d R;
    R << 1.0 - 2.0 * (v[1] * v[1] + v[2] * v[2]), 2.0 * (v[0] * v[1] - wv[2]), 2.0 * (v[0] * v[2] + wv[1]),
        2.0 * (v[0] * v[1] + wv[2]), 1.0 - 2.0 * (v[0] * v[0] + v[2] * v[2]), 2.0 * (v[1] * v[2] - wv[0]),
        2.0 * (v[0] * v[2] - wv[1]), 2.0 * (v[1] * v[2] + wv[0]), 1.0 - 2.0 * (v[0] * v[0] + v[1] * v[1]);
    return R;
}

/// The rotation vector θ of q, |θ| ≤ π (q and −q are the same rotation); below |θ| ≈ 0.1 by the
/// series of asin(x)/x in x = |v| (no atan2), keeping a small relative rotation's digits.
Eigen::Vector3d vectorOfQuaternion(const UnitQuaternion& q);  // below

namespace unit_quaternion_detail {
constexpr double kSeriesBelow = 0.05;  // as rotation_vector.cpp: |φ| for the maps, |v| for the log
constexpr double kSeriesBelow2 = kSeriesBelow * kSeriesBelow;  // compared with the squares: no square root
}  // namespace unit_quaternion_detail

// inline: per RFE and output sample, a few products each
inline QuaternionAndRate quaternionAndRate(const Eigen::Vector3d& phi, const Eigen::Vector3d& phidot) {
    // sin(θ/2)/θ, cos(θ/2) and J's a = (1 − cos θ)/θ², b = (θ − sin θ)/θ³ of θ = |φ|; their series
    // below 0.05 (truncation below 1e-16 there)
    const double t2 = phi.squaredNorm();
    double halfSinc, ch, a, b;
    if (t2 < unit_quaternion_detail::kSeriesBelow2) {  // by Horner's rule, the coefficients folded at compile time
        halfSinc = 0.5 + t2 * (-1.0 / 48.0 + t2 * (1.0 / 3840.0 + t2 * (-1.0 / 645120.0)));
        ch = 1.0 + t2 * (-1.0 / 8.0 + t2 * (1.0 / 384.0 + t2 * (-1.0 / 46080.0)));
        a = 0.5 + t2 * (-1.0 / 24.0 + t2 * (1.0 / 720.0 + t2 * (-1.0 / 40320.0)));
        b = 1.0 / 6.0 + t2 * (-1.0 / 120.0 + t2 * (1.0 / 5040.0 + t2 * (-1.0 / 362880.0)));
    } else {  // one division
        const double theta = std::sqrt(t2), sh = std::sin(0.5 * theta), inv = 1.0 / theta, inv2 = inv * inv;
        ch = std::cos(0.5 * theta);
        halfSinc = sh * inv;
        a = 2.0 * sh * sh * inv2;
        b = (theta - 2.0 * sh * ch) * inv2 * inv;
    }
    const Eigen::Vector3d c = phi.cross(phidot);
    return {{ch, halfSinc * phi}, phidot - a * c + b * phi.cross(c)};
}

inline Eigen::Vector3d vectorOfQuaternion(const UnitQuaternion& q) {
    // |v| = sin(|θ|/2), w = cos(|θ|/2) for w ≥ 0; θ = 2 asin|v| v/|v|
    const double sign = q.w < 0.0 ? -1.0 : 1.0, w = sign * q.w;
    const double x2 = q.v.squaredNorm();
    double factor;
    if (x2 < unit_quaternion_detail::kSeriesBelow2 && w > 0.0)
        factor = 2.0 * (1.0 + x2 * (1.0 / 6.0 + x2 * (3.0 / 40.0 + x2 * (5.0 / 112.0 + x2 * (35.0 / 1152.0 + x2 * (63.0 / 2816.0))))));
    else {
        const double x = std::sqrt(x2);
        factor = 2.0 * std::atan2(x, w) / x;
    }
    return (sign * factor) * q.v;
}

}  // namespace rfem
